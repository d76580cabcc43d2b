#include "calibration/camera_difference.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vision/core/error.h"

namespace sv::calibration {

std::vector<cv::Point2f> ConvexRegion(const std::vector<cv::Point2f>& points) {
  std::vector<cv::Point2f> hull;
  if (points.size() >= 3) cv::convexHull(points, hull);
  return hull;
}

CameraDifference CompareCameras(const vision::CameraModel& reference, const vision::CameraModel& other, int step_px,
                                const std::vector<cv::Point2f>& region) {
  SV_REQUIRE(step_px >= 1, "step_px must be >= 1");
  SV_REQUIRE(reference.image_size() == other.image_size(), "cameras of different image sizes");
  auto axis = [&](int n) {
    std::vector<int> a;
    for (int i = 0; i < n - 1; i += step_px) a.push_back(i);
    a.push_back(n - 1);
    return a;
  };
  CameraDifference d;
  double sum = 0.0, sum2 = 0.0;
  for (const int v : axis(reference.height()))
    for (const int u : axis(reference.width())) {
      const Eigen::Vector2d pixel(u, v);
      if (!region.empty() &&
          cv::pointPolygonTest(region, cv::Point2f(static_cast<float>(u), static_cast<float>(v)), false) < 0)
        continue;
      const vision::UndistortResult n = reference.Undistort(pixel);
      if (!n.ok() || !other.IsInvertible(n.normalized)) {
        ++d.skipped;
        continue;
      }
      const double e = (other.Distort(n.normalized) - pixel).norm();
      ++d.points;
      sum += e;
      sum2 += e * e;
      if (e > d.max_px) {
        d.max_px = e;
        d.worst_pixel = pixel;
      }
    }
  d.mean_px = d.points ? sum / d.points : 0.0;
  d.rms_px = d.points ? std::sqrt(sum2 / d.points) : 0.0;
  return d;
}

}  // namespace sv::calibration
