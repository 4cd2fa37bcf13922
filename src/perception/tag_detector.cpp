#include "artiplan/perception/tag_detector.hpp"

#include <algorithm>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>
}

namespace artiplan::perception {
namespace {

struct FamilyFactory {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

const FamilyFactory kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
};

const FamilyFactory& factory(const std::string& family) {
  for (const FamilyFactory& f : kFamilies)
    if (family == f.name) return f;
  std::string known;
  for (const FamilyFactory& f : kFamilies) known += std::string(known.empty() ? "" : ", ") + f.name;
  throw std::invalid_argument("unsupported tag family '" + family + "' (supported: " + known + ")");
}

// Owns one family instance (the library wants one per detector).
struct FamilyHandle {
  explicit FamilyHandle(const std::string& name) : maker(factory(name)), family(maker.create()) {}
  ~FamilyHandle() { maker.destroy(family); }
  FamilyHandle(const FamilyHandle&) = delete;
  FamilyHandle& operator=(const FamilyHandle&) = delete;
  const FamilyFactory& maker;
  apriltag_family_t* family;
};

// The library reports pixel centres at +0.5 relative to OpenCV's convention.
constexpr double kAprilTagPixelOffset = 0.5;

}  // namespace

const std::vector<std::string>& supported_tag_families() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> result;
    for (const FamilyFactory& f : kFamilies) result.emplace_back(f.name);
    return result;
  }();
  return names;
}

TagFamilyInfo tag_family_info(const std::string& family) {
  const FamilyHandle handle(family);
  return {family, handle.family->total_width, handle.family->width_at_border, static_cast<int>(handle.family->ncodes)};
}

cv::Mat tag_image(const std::string& family, int id) {
  const FamilyHandle handle(family);
  if (id < 0 || static_cast<std::uint32_t>(id) >= handle.family->ncodes)
    throw std::invalid_argument("tag id " + std::to_string(id) + " is not in family " + family + " (ids 0.." +
                                std::to_string(handle.family->ncodes - 1) + ")");
  image_u8_t* rendered = apriltag_to_image(handle.family, id);
  cv::Mat result(rendered->height, rendered->width, CV_8UC1);
  for (int y = 0; y < rendered->height; ++y)
    std::copy_n(rendered->buf + y * rendered->stride, rendered->width, result.ptr<std::uint8_t>(y));
  // image_u8_destroy lives in libapriltag-utils; it is exactly these two frees.
  std::free(rendered->buf);
  std::free(rendered);
  return result;
}

struct TagDetector::Impl {
  explicit Impl(const std::string& name) : family(name), detector(apriltag_detector_create()) {}
  ~Impl() {
    apriltag_detector_destroy(detector);  // before the family: it uninitialises the family's decode table
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  FamilyHandle family;
  apriltag_detector_t* detector;
};

TagDetector::TagDetector(const std::string& family, const DetectorOptions& options)
    : family_(family), impl_(std::make_unique<Impl>(family)) {
  apriltag_detector_add_family_bits(impl_->detector, impl_->family.family, 2);
  impl_->detector->quad_decimate = static_cast<float>(std::max(1.0, options.quad_decimate));
  impl_->detector->quad_sigma = static_cast<float>(std::max(0.0, options.quad_sigma));
  impl_->detector->refine_edges = options.refine_edges;
  impl_->detector->nthreads = std::max(1, options.threads);
}

TagDetector::~TagDetector() = default;

std::vector<TagDetection> TagDetector::detect(const cv::Mat& image) const {
  cv::Mat gray;
  if (image.type() == CV_8UC1) {
    gray = image.isContinuous() ? image : image.clone();
  } else if (image.type() == CV_8UC3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  } else {
    throw std::invalid_argument("the image must be 8-bit grayscale or colour");
  }
  image_u8_t view{gray.cols, gray.rows, static_cast<int32_t>(gray.step[0]), gray.data};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &view);
  std::vector<TagDetection> result;
  result.reserve(static_cast<std::size_t>(zarray_size(found)));
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* raw = nullptr;
    zarray_get(found, i, &raw);
    TagDetection detection;
    detection.id = raw->id;
    detection.hamming = raw->hamming;
    detection.decision_margin = raw->decision_margin;
    for (int k = 0; k < 4; ++k)
      detection.corners[k] = {raw->p[k][0] - kAprilTagPixelOffset, raw->p[k][1] - kAprilTagPixelOffset};
    detection.centre = {raw->c[0] - kAprilTagPixelOffset, raw->c[1] - kAprilTagPixelOffset};
    result.push_back(detection);
  }
  apriltag_detections_destroy(found);
  std::sort(result.begin(), result.end(), [](const TagDetection& a, const TagDetection& b) {
    return a.id != b.id ? a.id < b.id : a.centre.x < b.centre.x;
  });
  return result;
}

}  // namespace artiplan::perception
