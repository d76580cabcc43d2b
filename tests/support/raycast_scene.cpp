#include "tests/support/raycast_scene.h"

#include <algorithm>
#include <cmath>

#include "vision/geometry/kinematics.h"
#include "vision/pipeline/pipeline.h"

namespace sv::test {

double RayHitsBox(const SceneBox& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0, t1 = 1e9;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < b.lo[k] || o[k] > b.hi[k]) return -1;
      continue;
    }
    double a = (b.lo[k] - o[k]) / d[k], c = (b.hi[k] - o[k]) / d[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return -1;
  }
  return t0;
}

Eigen::Isometry3d HeadPose(double pitch_rad, double yaw_rad) {
  vision::KinematicState s;
  s.head_pitch_rad = pitch_rad;
  s.head_yaw_rad = yaw_rad;
  return vision::EgoFromCamera(vision::RobotDescription{}, s);
}

cv::Mat GroundMask(const vision::Projection& proj, cv::Size size, const GroundColour& ground) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u)
      if (const auto g = proj.PixelToGround({u, v}); g && ground(*g)) mask.at<uint8_t>(v, u) = 255;
  return mask;
}

cv::Mat RayCastScene(const vision::Projection& proj, cv::Size size, const std::vector<SceneBox>& boxes,
                     const GroundColour& ground, cv::Vec3b background) {
  cv::Mat bgr(size, CV_8UC3, cv::Scalar(background[0], background[1], background[2]));
  const Eigen::Vector3d o = proj.camera_position_in_ego();
  for (int v = 0; v < bgr.rows; ++v)
    for (int u = 0; u < bgr.cols; ++u) {
      const auto d = proj.PixelToRay({u, v});
      if (!d) continue;
      double best = 1e9;
      cv::Vec3b colour = background;
      if (d->z() < 0) {
        const double t = -o.z() / d->z();
        const Eigen::Vector3d g = o + t * *d;
        if (const auto c = ground(g.head<2>())) {
          best = t;
          colour = *c;
        }
      }
      for (const SceneBox& b : boxes)
        if (const double t = RayHitsBox(b, o, *d); t > 0 && t < best) {
          best = t;
          colour = b.bgr;
        }
      bgr.at<cv::Vec3b>(v, u) = colour;
    }
  return bgr;
}

SceneFrame::SceneFrame(const cv::Mat& bgr, const vision::Projection& proj, const vision::PipelineConfig& config) {
  frame_.bgr = bgr;
  frame_.has_pose = true;
  frame_.ego_from_camera = proj.ego_from_camera();
  ctx_ = std::make_unique<vision::FrameContext>(frame_, proj);
  vision::PrepareColours(*ctx_, config);
}

SceneFrame::SceneFrame(const cv::Mat& bgr, const vision::Projection& proj, const vision::PipelineConfig& config, WithoutPose) {
  frame_.bgr = bgr;
  frame_.has_pose = false;
  ctx_ = std::make_unique<vision::FrameContext>(frame_, proj);
  vision::PrepareColours(*ctx_, config);
  vision::PrepareField(*ctx_, config);
}

}  // namespace sv::test
