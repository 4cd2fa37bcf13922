#include "artiplan/perception/tag_pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <stdexcept>
#include <vector>

namespace artiplan::perception {
namespace {

// The tag-frame corners in the order the detector reports them.
std::array<cv::Point3d, 4> tag_object_corners(double size) {
  const double h = size / 2;
  return {cv::Point3d{-h, h, 0}, cv::Point3d{h, h, 0}, cv::Point3d{h, -h, 0}, cv::Point3d{-h, -h, 0}};
}

// The homography taking the tag plane (metres) to normalised image coordinates, from four correspondences.
cv::Matx33d plane_homography(const std::array<cv::Point3d, 4>& object, const std::array<cv::Point2d, 4>& normalised) {
  cv::Matx<double, 8, 8> a;
  cv::Matx<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const double x = object[i].x, y = object[i].y, u = normalised[i].x, v = normalised[i].y;
    const double row_u[8] = {x, y, 1, 0, 0, 0, -u * x, -u * y};
    const double row_v[8] = {0, 0, 0, x, y, 1, -v * x, -v * y};
    for (int k = 0; k < 8; ++k) {
      a(2 * i, k) = row_u[k];
      a(2 * i + 1, k) = row_v[k];
    }
    b(2 * i) = u;
    b(2 * i + 1) = v;
  }
  cv::Matx<double, 8, 1> h;
  if (!cv::solve(a, b, h, cv::DECOMP_LU)) throw std::invalid_argument("degenerate tag corners");
  return {h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0};
}

// H ∝ [r1 r2 t] for a plane z = 0: recover the rotation (made orthonormal) and translation.
TagPose3 decompose(const cv::Matx33d& h) {
  const cv::Vec3d h1(h(0, 0), h(1, 0), h(2, 0)), h2(h(0, 1), h(1, 1), h(2, 1)), h3(h(0, 2), h(1, 2), h(2, 2));
  double scale = 2.0 / (cv::norm(h1) + cv::norm(h2));
  if (h3[2] * scale < 0) scale = -scale;  // the tag is in front of the camera
  const cv::Vec3d r1 = scale * h1, r2 = scale * h2, r3 = r1.cross(r2);
  const cv::Matx33d approx(r1[0], r2[0], r3[0], r1[1], r2[1], r3[1], r1[2], r2[2], r3[2]);
  cv::Mat w, u, vt;
  cv::SVD::compute(cv::Mat(approx), w, u, vt);
  cv::Mat rotation = u * vt;
  if (cv::determinant(rotation) < 0) rotation = -rotation;
  TagPose3 pose;
  pose.rotation = cv::Matx33d(rotation);
  pose.translation = scale * h3;
  return pose;
}

double rms_reprojection(const std::array<cv::Point3d, 4>& object, const std::array<cv::Point2d, 4>& image,
                        const cv::Matx33d& rotation, const cv::Vec3d& translation, const CameraDescription& camera) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const cv::Vec3d p = rotation * cv::Vec3d(object[i].x, object[i].y, object[i].z) + translation;
    const double u = camera.fx * p[0] / p[2] + camera.cx, v = camera.fy * p[1] / p[2] + camera.cy;
    sum += (u - image[i].x) * (u - image[i].x) + (v - image[i].y) * (v - image[i].y);
  }
  return std::sqrt(sum / 4);
}

}  // namespace

std::array<cv::Point2d, 4> undistorted_corners(const TagDetection& detection, const CameraDescription& camera) {
  if (!camera.has_distortion()) return detection.corners;
  std::vector<cv::Point2d> in(detection.corners.begin(), detection.corners.end()), out;
  const cv::Mat k(camera.camera_matrix());
  // OpenCV's default of 5 fixed-point iterations leaves pixels of error near the image corners at k1 = 0.3.
  cv::undistortPoints(in, out, k, cv::Mat(1, 5, CV_64F, const_cast<double*>(camera.distortion.data())), cv::noArray(),
                      k, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-10));
  return {out[0], out[1], out[2], out[3]};
}

TagPose3 estimate_tag_pose3(const TagDetection& detection, const CameraDescription& camera, double tag_size_m) {
  const auto object = tag_object_corners(tag_size_m);
  const auto image = undistorted_corners(detection, camera);
  std::array<cv::Point2d, 4> normalised;
  for (int i = 0; i < 4; ++i)
    normalised[i] = {(image[i].x - camera.cx) / camera.fx, (image[i].y - camera.cy) / camera.fy};
  TagPose3 pose = decompose(plane_homography(object, normalised));

  // Refine on the pixel reprojection error, starting from the homography's answer.
  cv::Mat rvec, tvec(pose.translation);
  cv::Rodrigues(cv::Mat(pose.rotation), rvec);
  const std::vector<cv::Point3d> object_points(object.begin(), object.end());
  const std::vector<cv::Point2d> image_points(image.begin(), image.end());
  if (cv::solvePnP(object_points, image_points, cv::Mat(camera.camera_matrix()), cv::noArray(), rvec, tvec, true,
                   cv::SOLVEPNP_ITERATIVE)) {
    cv::Mat rotation;
    cv::Rodrigues(rvec, rotation);
    const cv::Vec3d translation(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
    if (translation[2] > 0) {
      pose.rotation = cv::Matx33d(rotation);
      pose.translation = translation;
    }
  }
  pose.reprojection_px = rms_reprojection(object, image, pose.rotation, pose.translation, camera);
  return pose;
}

std::vector<TagPose3> tag_pose_solutions(const TagDetection& detection, const CameraDescription& camera,
                                         double tag_size_m) {
  const auto object = tag_object_corners(tag_size_m);
  const auto image = undistorted_corners(detection, camera);
  const std::vector<cv::Point3d> object_points(object.begin(), object.end());
  const std::vector<cv::Point2d> image_points(image.begin(), image.end());
  std::vector<cv::Mat> rvecs, tvecs;
  std::vector<TagPose3> solutions;
  try {
    cv::solvePnPGeneric(object_points, image_points, cv::Mat(camera.camera_matrix()), cv::noArray(), rvecs, tvecs,
                        false, cv::SOLVEPNP_IPPE_SQUARE);
  } catch (const cv::Exception&) {
    return solutions;  // degenerate corners
  }
  for (std::size_t i = 0; i < rvecs.size(); ++i) {
    cv::Mat rotation;
    cv::Rodrigues(rvecs[i], rotation);
    TagPose3 pose;
    pose.rotation = cv::Matx33d(rotation);
    pose.translation = cv::Vec3d(tvecs[i].at<double>(0), tvecs[i].at<double>(1), tvecs[i].at<double>(2));
    if (!(pose.translation[2] > 0)) continue;
    pose.reprojection_px = rms_reprojection(object, image, pose.rotation, pose.translation, camera);
    solutions.push_back(pose);
  }
  std::sort(solutions.begin(), solutions.end(),
            [](const TagPose3& a, const TagPose3& b) { return a.reprojection_px < b.reprojection_px; });
  return solutions;
}

cv::Vec3d table_normal_in_camera(const TagPose3& pose) {
  return -cv::Vec3d(pose.rotation(0, 2), pose.rotation(1, 2), pose.rotation(2, 2));
}

CameraPose camera_pose_from_placed_tag(const TagPose3& seen, const PlacedTag& placed) {
  const double t = placed.theta_deg * std::numbers::pi / 180, c = std::cos(t), s = std::sin(t);
  const cv::Matx33d table_from_tag(c, s, 0, s, -c, 0, 0, 0, -1);  // columns: tag x, tag y (drawn down), tag z
  CameraPose pose;
  pose.rotation = seen.rotation * table_from_tag.t();
  pose.translation = seen.translation - pose.rotation * cv::Vec3d(placed.x_m, placed.y_m, 0);
  return pose;
}

std::array<cv::Point3d, 4> placed_tag_corners(const PlacedTag& tag) {
  const double t = tag.theta_deg * std::numbers::pi / 180, c = std::cos(t), s = std::sin(t), h = tag.size_m / 2;
  const double local[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  std::array<cv::Point3d, 4> corners;
  for (int i = 0; i < 4; ++i)
    corners[i] = {tag.x_m + c * local[i][0] - s * local[i][1], tag.y_m + s * local[i][0] + c * local[i][1], 0};
  return corners;
}

CameraPose camera_pose_from_reference_tag(const TagPose3& reference) {
  // table axes in tag axes: x = x, y = -y, z = -z
  const cv::Matx33d flip(1, 0, 0, 0, -1, 0, 0, 0, -1);
  CameraPose pose;
  pose.rotation = reference.rotation * flip;
  pose.translation = reference.translation;
  return pose;
}

TablePlaneTag locate_on_table(const TagDetection& detection, const CameraDescription& camera, const CameraPose& pose,
                              double tag_size_m) {
  const auto image = undistorted_corners(detection, camera);
  const cv::Vec3d centre = pose.centre_in_table();
  const cv::Matx33d to_table = pose.rotation.t();
  std::array<cv::Vec2d, 4> q;
  for (int i = 0; i < 4; ++i) {
    const cv::Vec3d ray =
        to_table * cv::Vec3d((image[i].x - camera.cx) / camera.fx, (image[i].y - camera.cy) / camera.fy, 1.0);
    const double s = ray[2] != 0 ? -centre[2] / ray[2] : -1;
    if (!(s > 0))
      throw std::invalid_argument("tag " + std::to_string(detection.id) + ": its corner's ray does not meet the table");
    q[i] = {centre[0] + s * ray[0], centre[1] + s * ray[1]};
  }
  // Corners: 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left (counter-clockwise seen from above).
  const cv::Vec2d along = (q[1] - q[0]) + (q[2] - q[3]);
  const cv::Vec2d across = (q[3] - q[0]) + (q[2] - q[1]);
  const cv::Vec2d heading = along + cv::Vec2d(across[1], -across[0]);

  TablePlaneTag result;
  result.pose.x = (q[0][0] + q[1][0] + q[2][0] + q[3][0]) / 4;
  result.pose.y = (q[0][1] + q[1][1] + q[2][1] + q[3][1]) / 4;
  result.pose.theta_deg = articulated::normalize_degrees(std::atan2(heading[1], heading[0]) * 180.0 / std::numbers::pi);
  result.edge_m = (cv::norm(q[1] - q[0]) + cv::norm(q[2] - q[1]) + cv::norm(q[3] - q[2]) + cv::norm(q[0] - q[3])) / 4;

  // The ideal square of the nominal size at that pose, seen by the camera.
  const double c = std::cos(result.pose.theta_deg * std::numbers::pi / 180),
               s = std::sin(result.pose.theta_deg * std::numbers::pi / 180);
  const double h = tag_size_m / 2;
  const double local[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  std::array<cv::Point3d, 4> on_table;
  for (int i = 0; i < 4; ++i)
    on_table[i] = {result.pose.x + c * local[i][0] - s * local[i][1], result.pose.y + s * local[i][0] + c * local[i][1],
                   0};
  result.reprojection_px = rms_reprojection(on_table, image, pose.rotation, pose.translation, camera);

  // Out of the plane: a flat tag back-projects to the square it is; a tilted one to a foreshortened quadrilateral,
  // a raised one to a larger square. The least-squares affine map from the ideal square onto the back-projected
  // corners tells both: its singular values are cos(tilt)-related in ratio, and the scale grows with the height.
  cv::Matx22d spread = cv::Matx22d::zeros();
  for (int i = 0; i < 4; ++i) {
    const cv::Vec2d offset(q[i][0] - result.pose.x, q[i][1] - result.pose.y);
    const cv::Vec2d ideal(local[i][0] * c - local[i][1] * s, local[i][0] * s + local[i][1] * c);
    spread += cv::Matx22d(offset[0] * ideal[0], offset[0] * ideal[1], offset[1] * ideal[0], offset[1] * ideal[1]);
  }
  const cv::Matx22d affine = spread * (1.0 / (4 * h * h));
  cv::Mat singular;
  cv::SVD::compute(cv::Mat(affine), singular, cv::SVD::NO_UV);
  const double large = singular.at<double>(0), small = singular.at<double>(1);
  result.tilt_deg = large > 0 ? std::acos(std::clamp(small / large, 0.0, 1.0)) * 180.0 / std::numbers::pi : 90.0;
  const double scale = std::sqrt(std::max(0.0, large * small));
  const double range = cv::norm(cv::Vec3d(result.pose.x, result.pose.y, 0) - centre);
  result.height_m = scale > 0 ? range * (1.0 - 1.0 / scale) : 0.0;
  return result;
}

}  // namespace artiplan::perception
