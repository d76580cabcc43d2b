#include "calibration/camera_difference.h"

#include <cmath>
#include <vector>

#include "vision/core/error.h"

namespace sv::calibration {

CameraDifference CompareCameras(const vision::CameraModel& reference, const vision::CameraModel& other, int step_px) {
  SV_REQUIRE(step_px >= 1, "step_px must be >= 1");
  SV_REQUIRE(reference.image_size() == other.image_size(), "cameras of different image sizes");
  auto axis = [&](int n) {
    std::vector<int> a;
    for (int i = 0; i < n - 1; i += step_px) a.push_back(i);
    a.push_back(n - 1);
    return a;
  };
  CameraDifference d;
  double sum2 = 0.0;
  for (const int v : axis(reference.height()))
    for (const int u : axis(reference.width())) {
      const Eigen::Vector2d pixel(u, v);
      const vision::UndistortResult n = reference.Undistort(pixel);
      if (!n.ok() || !other.IsInvertible(n.normalized)) {
        ++d.skipped;
        continue;
      }
      const double e = (other.Distort(n.normalized) - pixel).norm();
      ++d.points;
      sum2 += e * e;
      if (e > d.max_px) {
        d.max_px = e;
        d.worst_pixel = pixel;
      }
    }
  d.rms_px = d.points ? std::sqrt(sum2 / d.points) : 0.0;
  return d;
}

}  // namespace sv::calibration
