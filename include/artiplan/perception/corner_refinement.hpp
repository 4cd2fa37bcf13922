#pragma once
// Sub-pixel tag corners from the whole tag, not its border alone: the tag's known pattern of cells (the black
// square and its code bits), blurred, is fitted to the raw image pixels over the tag through the camera's lens
// model. A 25 px tag's border gives its in-plane angle to about 0.1 deg; the code bits' edges add to that evidence.

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/tag_detector.hpp"

namespace artiplan::perception {

struct CornerRefinementOptions {
  /// A fit that moves a corner further than this from the detector's is not trusted: the detector's corners stay.
  double max_shift_px = 1.5;
  int max_iterations = 30;
};

/// What the fit found for one tag.
struct CornerFit {
  bool refined = false;  ///< false: the detector's corners were kept (tag at the image border, fit not trusted)
  double shift_px = 0;   ///< largest corner move from the detector's
  double blur_px = 0;    ///< fitted blur (Gaussian sigma, pixels near the tag), pixel footprint included
  double rms_grey = 0;   ///< RMS residual of the fit, grey levels
  double contrast = 0;   ///< fitted white minus black, grey levels
};

/// Refines every detection's corners and centre in place, in raw (distorted) pixel coordinates as detected.
/// `image` is the one the detections come from (8-bit grey or BGR); `family` the tags' family.
/// The model: image grey = black + contrast · (the tag's cells, white outside them, blurred by a Gaussian), the
/// tag's plane mapped to the undistorted image by a homography; black, contrast, blur and the homography are
/// fitted by Levenberg–Marquardt from the detector's corners. Returns one CornerFit per detection.
std::vector<CornerFit> refine_tag_corners(const cv::Mat& image, const std::string& family,
                                          const CameraDescription& camera, std::vector<TagDetection>& detections,
                                          const CornerRefinementOptions& options = {});

}  // namespace artiplan::perception
