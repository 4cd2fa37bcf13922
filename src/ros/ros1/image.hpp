#pragma once
// (C++17: includes ROS headers.) sensor_msgs/Image ↔ cv::Mat for the 8-bit encodings cameras send (no cv_bridge: one
// small conversion).

#include <sensor_msgs/Image.h>

#include <opencv2/core.hpp>

namespace artiplan::ros {

/// A BGR (or single-channel) copy of the image. Throws std::invalid_argument for other encodings or a bad size.
cv::Mat to_mat(const sensor_msgs::Image& image);
/// A bgr8 (CV_8UC3) or mono8 (CV_8UC1) message of `mat`.
sensor_msgs::Image to_message(const cv::Mat& mat);

}  // namespace artiplan::ros
