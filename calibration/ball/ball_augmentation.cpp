#include "calibration/ball/ball_augmentation.h"

#include <opencv2/imgproc.hpp>

#include "vision/core/error.h"

namespace sv::calibration {
namespace {

std::string Name(double angle_deg, bool mirrored) {
  std::string s;
  if (angle_deg == 0) s = mirrored ? "mirror" : "original";
  else s = std::string("rot") + (angle_deg > 0 ? "+" : "-") + std::to_string(static_cast<int>(std::abs(angle_deg)));
  if (angle_deg != 0 && mirrored) s += " mirror";
  return s;
}

}  // namespace

std::vector<AugmentedCrop> AugmentBall(const cv::Mat& crop) {
  SV_REQUIRE(!crop.empty() && crop.depth() == CV_8U, "AugmentBall: expected a non-empty 8-bit image");
  std::vector<AugmentedCrop> out;
  const cv::Point2f centre((crop.cols - 1) / 2.0f, (crop.rows - 1) / 2.0f);
  for (const double angle : {0.0, 10.0, -10.0, 20.0, -20.0}) {
    cv::Mat rotated;
    if (angle == 0) {
      rotated = crop.clone();
    } else {
      // OpenCV's positive angle turns the content counter-clockwise as the image is shown.
      cv::warpAffine(crop, rotated, cv::getRotationMatrix2D(centre, angle, 1.0), crop.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
    }
    cv::Mat mirror;
    cv::flip(rotated, mirror, 1);
    out.push_back({rotated, angle, false, Name(angle, false)});
    out.push_back({mirror, angle, true, Name(angle, true)});
  }
  return out;
}

}  // namespace sv::calibration
