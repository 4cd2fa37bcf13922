#include "artiplan/perception/render.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <stdexcept>

#include "artiplan/perception/table_frame.hpp"
#include "artiplan/perception/tag_detector.hpp"
#include "lens.hpp"

namespace artiplan::perception {
namespace {

// A tag as a textured square in 3-D: centre, in-plane axes (metres), and its cells including one white cell of
// paper margin all round (so every family sits on white).
struct TexturedSquare {
  cv::Vec3d centre, axis_x, axis_up, normal;
  double half_extent = 0;
  double cell = 0;
  int cells = 0;
  std::vector<std::uint8_t> texels;  ///< cells × cells, row 0 at the top (towards axis_up)
};

struct FlatBar {
  double x0, y0, ux, uy, length, half_width;
};

TexturedSquare textured(const SceneTag& tag, const std::string& family, const TagFamilyInfo& info) {
  const cv::Mat bits = tag_image(family, tag.id);
  TexturedSquare square;
  square.cell = tag.size_m / info.width_at_border;
  square.cells = info.total_width + 2;
  square.half_extent = square.cell * square.cells / 2;
  square.texels.assign(static_cast<std::size_t>(square.cells * square.cells), 255);
  for (int r = 0; r < info.total_width; ++r)
    for (int c = 0; c < info.total_width; ++c)
      square.texels[static_cast<std::size_t>((r + 1) * square.cells + c + 1)] = bits.at<std::uint8_t>(r, c);
  const double h = tag.pose.theta_deg * std::numbers::pi / 180, t = tag.tilt_deg * std::numbers::pi / 180;
  square.centre = {tag.pose.x, tag.pose.y, tag.height_m};
  square.axis_x = {std::cos(h), std::sin(h), 0};
  square.axis_up = std::cos(t) * cv::Vec3d(-std::sin(h), std::cos(h), 0) + std::sin(t) * cv::Vec3d(0, 0, 1);
  square.normal = square.axis_x.cross(square.axis_up);
  return square;
}

// Ray directions (camera frame, z = 1) for each sample of one image row; NaN where no ray reaches the sample.
void row_rays(const CameraDescription& camera, int row, int samples, std::vector<cv::Point2d>& rays) {
  rays.clear();
  const bool distorted = camera.has_distortion();
  for (int sy = 0; sy < samples; ++sy)
    for (int x = 0; x < camera.width; ++x)
      for (int sx = 0; sx < samples; ++sx) {
        const double u = x + (sx + 0.5) / samples - 0.5, v = row + (sy + 0.5) / samples - 0.5;
        const cv::Vec2d normalised((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy);
        if (!distorted) {
          rays.emplace_back(normalised[0], normalised[1]);
          continue;
        }
        const auto ideal = undistort_exactly(camera.distortion, normalised);
        rays.emplace_back(ideal ? (*ideal)[0] : std::nan(""), ideal ? (*ideal)[1] : std::nan(""));
      }
}

class Shader {
 public:
  Shader(const Scene& scene, const RenderOptions& options) : options_(options) {
    const TagFamilyInfo info = tag_family_info(scene.tag_family);
    for (const SceneTag& tag : scene.tags) squares_.push_back(textured(tag, scene.tag_family, info));
    for (const SceneBar& bar : scene.bars) {
      const double h = bar.heading_deg * std::numbers::pi / 180;
      bars_.push_back({bar.start.x, bar.start.y, std::cos(h), std::sin(h), bar.length_m, bar.width_m / 2});
    }
  }

  // Grey level seen along the ray origin + s·direction (table frame).
  [[nodiscard]] double shade(const cv::Vec3d& origin, const cv::Vec3d& direction) const {
    double nearest = std::numeric_limits<double>::infinity();
    double value = -1;
    for (const TexturedSquare& q : squares_) {
      const double facing = q.normal.dot(direction);
      if (std::abs(facing) < 1e-12) continue;
      const double s = q.normal.dot(q.centre - origin) / facing;
      if (!(s > 0) || s > nearest + 1e-9) continue;
      const cv::Vec3d offset = origin + s * direction - q.centre;
      const double a = offset.dot(q.axis_x), b = offset.dot(q.axis_up);
      if (std::abs(a) > q.half_extent || std::abs(b) > q.half_extent) continue;
      const int column = std::min(q.cells - 1, static_cast<int>((a + q.half_extent) / q.cell));
      const int row = std::min(q.cells - 1, static_cast<int>((q.half_extent - b) / q.cell));
      nearest = s;
      value = q.texels[static_cast<std::size_t>(row * q.cells + column)];
    }
    if (value >= 0) return value;
    if (direction[2] >= 0) return options_.floor_grey;
    const double s = -origin[2] / direction[2];
    const double x = origin[0] + s * direction[0], y = origin[1] + s * direction[1];
    for (const FlatBar& bar : bars_) {
      const double dx = x - bar.x0, dy = y - bar.y0;
      const double u = dx * bar.ux + dy * bar.uy, v = -dx * bar.uy + dy * bar.ux;
      const bool in_bar = u >= 0 && u <= bar.length && std::abs(v) <= bar.half_width;
      const bool in_joint = dx * dx + dy * dy <= bar.half_width * bar.half_width;
      if (in_bar || in_joint) return options_.bar_grey;
    }
    const double e = options_.table_half_extent_m;
    return std::abs(x) <= e && std::abs(y) <= e ? options_.table_grey : options_.floor_grey;
  }

 private:
  const RenderOptions& options_;
  std::vector<TexturedSquare> squares_;
  std::vector<FlatBar> bars_;
};

// Box–Muller on mt19937_64, whose output the standard fixes: the same noise on every platform for a seed.
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) / 9007199254740993.0;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) / 9007199254740992.0;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace

Scene make_scene(const articulated::ObjectDescription& object, const std::vector<double>& absolute_deg,
                 double reference_tag_size_m) {
  const std::size_t n = object.object.num_links();
  if (absolute_deg.size() != n)
    throw std::invalid_argument("the object '" + object.name + "' has " + std::to_string(n) + " links but " +
                                std::to_string(absolute_deg.size()) + " angles were given");
  if (object.tags.size() != n) throw std::invalid_argument("the object '" + object.name + "' needs one tag per link");
  Scene scene;
  scene.tag_family = object.tag_family;
  const TagFamilyInfo info = tag_family_info(object.tag_family);
  const double paper = object.tag_size_m * (info.total_width + 2) / info.width_at_border;
  std::vector<double> headings;
  for (double a : absolute_deg) headings.push_back(a + object.object.base.theta_deg);
  const std::vector<articulated::Point2> joints = articulated::chain_points(object.object, absolute_deg);
  for (std::size_t i = 0; i < n; ++i) {
    scene.bars.push_back({joints[i], headings[i], object.object.link_lengths[i], paper * 1.25});
    const double h = headings[i] * std::numbers::pi / 180, offset = object.tags[i].offset_m;
    SceneTag tag;
    tag.id = object.tags[i].tag_id;
    tag.size_m = object.tag_size_m;
    tag.pose = {joints[i].x + offset * std::cos(h), joints[i].y + offset * std::sin(h), headings[i]};
    scene.tags.push_back(tag);
  }
  if (object.reference_tag_id >= 0) {
    SceneTag reference;
    reference.id = object.reference_tag_id;
    reference.size_m = reference_tag_size_m > 0 ? reference_tag_size_m : object.tag_size_m;
    scene.tags.insert(scene.tags.begin(), reference);
  }
  return scene;
}

void add_placed_tags(Scene& scene, const std::vector<PlacedTag>& tags, const articulated::Pose2& where) {
  const double h = where.theta_deg * std::numbers::pi / 180, c = std::cos(h), s = std::sin(h);
  for (const PlacedTag& placed : tags) {
    SceneTag tag;
    tag.id = placed.id;
    tag.size_m = placed.size_m;
    tag.pose = {where.x + c * placed.x_m - s * placed.y_m, where.y + s * placed.x_m + c * placed.y_m,
                where.theta_deg + placed.theta_deg};
    scene.tags.insert(scene.tags.begin(), tag);
  }
}

Scene make_scene(const articulated::ObjectDescription& object, const std::vector<double>& absolute_deg,
                 const CameraDescription& camera) {
  articulated::ObjectDescription without_reference = object;
  without_reference.reference_tag_id = -1;
  Scene scene = make_scene(without_reference, absolute_deg);
  add_placed_tags(scene, reference_layout(camera, object.reference_tag_id, object.tag_size_m));
  return scene;
}

Scene board_scene(const TagBoard& board, const articulated::Pose2& where) {
  Scene scene;
  scene.tag_family = board.tag_family;
  add_placed_tags(scene, board.tags, where);
  return scene;
}

cv::Mat render_scene(const Scene& scene, const CameraDescription& camera, const RenderOptions& options) {
  if (!camera.pose) throw std::invalid_argument("the camera '" + camera.name + "' has no pose to render from");
  if (camera.width <= 0 || camera.height <= 0) throw std::invalid_argument("the camera has no image size");
  const CameraPose pose = options.tilt_deg >= 0 ? with_tilt(*camera.pose, options.tilt_deg) : *camera.pose;
  const int samples = std::clamp(options.supersampling, 1, 8);
  const Shader shader(scene, options);
  const cv::Vec3d origin = pose.centre_in_table();
  const cv::Matx33d to_table = pose.rotation.t();

  cv::Mat radiance(camera.height, camera.width, CV_64FC1);
  std::vector<cv::Point2d> rays;
  const double weight = 1.0 / (samples * samples);
  for (int y = 0; y < camera.height; ++y) {
    row_rays(camera, y, samples, rays);
    double* out = radiance.ptr<double>(y);
    std::fill(out, out + camera.width, 0.0);
    std::size_t k = 0;
    for (int sy = 0; sy < samples; ++sy)
      for (int x = 0; x < camera.width; ++x)
        for (int sx = 0; sx < samples; ++sx, ++k)
          out[x] +=
              weight * (std::isnan(rays[k].x) ? options.floor_grey
                                              : shader.shade(origin, to_table * cv::Vec3d(rays[k].x, rays[k].y, 1.0)));
  }
  if (options.contrast != 1.0) radiance = 128.0 + options.contrast * (radiance - 128.0);
  radiance *= options.brightness;
  if (options.blur_sigma_px > 0) cv::GaussianBlur(radiance, radiance, cv::Size(0, 0), options.blur_sigma_px);
  if (options.noise_sigma > 0) {
    GaussianNoise noise(options.seed);
    for (int y = 0; y < radiance.rows; ++y) {
      double* row = radiance.ptr<double>(y);
      for (int x = 0; x < radiance.cols; ++x) row[x] += options.noise_sigma * noise.next();
    }
  }
  cv::Mat image;
  radiance.convertTo(image, CV_8UC1);  // rounds and saturates to [0, 255]
  return image;
}

void write_png(const std::string& path, const cv::Mat& image) {
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  if (!written) throw std::runtime_error("cannot write " + path);
}

}  // namespace artiplan::perception
