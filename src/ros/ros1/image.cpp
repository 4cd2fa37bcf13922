#include "ros1/image.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace artiplan::ros {

cv::Mat to_mat(const sensor_msgs::Image& image) {
  int type = 0, code = -1;
  if (image.encoding == "bgr8") {
    type = CV_8UC3;
  } else if (image.encoding == "rgb8") {
    type = CV_8UC3, code = cv::COLOR_RGB2BGR;
  } else if (image.encoding == "bgra8") {
    type = CV_8UC4, code = cv::COLOR_BGRA2BGR;
  } else if (image.encoding == "rgba8") {
    type = CV_8UC4, code = cv::COLOR_RGBA2BGR;
  } else if (image.encoding == "mono8") {
    type = CV_8UC1;
  } else {
    throw std::invalid_argument("unsupported image encoding '" + image.encoding +
                                "' (bgr8, rgb8, bgra8, rgba8 or mono8)");
  }
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(CV_ELEM_SIZE(type));
  if (image.width == 0 || image.height == 0 || image.step < row_bytes ||
      image.data.size() < static_cast<std::size_t>(image.step) * image.height)
    throw std::invalid_argument("an image message whose size does not match its data (" + std::to_string(image.width) +
                                "x" + std::to_string(image.height) + ")");
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width), type,
                     const_cast<unsigned char*>(image.data.data()), image.step);
  cv::Mat out;
  if (code >= 0)
    cv::cvtColor(view, out, code);
  else
    out = view.clone();
  return out;
}

sensor_msgs::Image to_message(const cv::Mat& mat) {
  if (mat.type() != CV_8UC3 && mat.type() != CV_8UC1)
    throw std::invalid_argument("to_message: only 8-bit BGR or grey images");
  sensor_msgs::Image image;
  image.width = static_cast<unsigned>(mat.cols);
  image.height = static_cast<unsigned>(mat.rows);
  image.encoding = mat.type() == CV_8UC3 ? "bgr8" : "mono8";
  image.step = static_cast<unsigned>(mat.cols * mat.elemSize());
  image.data.resize(static_cast<std::size_t>(image.step) * image.height);
  for (int r = 0; r < mat.rows; ++r)
    std::copy(mat.ptr<unsigned char>(r), mat.ptr<unsigned char>(r) + image.step,
              image.data.begin() + static_cast<std::ptrdiff_t>(r) * image.step);
  return image;
}

}  // namespace artiplan::ros
