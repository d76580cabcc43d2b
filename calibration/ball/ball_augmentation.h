#pragma once
// Augmentation of ball samples as in the paper ("Ball Detection", Fig. 5): HOG is not rotation
// invariant, so each positive the user gives becomes ten: the original and its mirror image, and
// rotations by +-10 and +-20 degrees, each with and without mirroring. Nothing larger, so that the
// shadow under the ball stays under it and the cascade can learn it.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace sv::calibration {

inline constexpr int kAugmentedCount = 10;

struct AugmentedCrop {
  cv::Mat crop;           // the crop's size and type
  double angle_deg = 0;   // rotation about the crop's centre, counter-clockwise as the image is shown
  bool mirrored = false;  // then the mirror image (left-right) of the rotated crop
  std::string transform;  // "original", "mirror", "rot+10", "rot+10 mirror", ..., "rot-20 mirror"
};

// The ten versions of `crop` (any non-empty 8-bit image), the original first, then "mirror",
// then +10, -10, +20, -20 degrees each without and with mirroring. Rotated pixels that come from
// outside the crop reflect its border (a sample set's crop holds the ball in its middle 2/3, whose
// rotations stay inside it: sample_set.h).
std::vector<AugmentedCrop> AugmentBall(const cv::Mat& crop);

}  // namespace sv::calibration
