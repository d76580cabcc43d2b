#pragma once
// Hand-made scenes for detector tests: axis-aligned boxes over a flat ground, ray cast through the
// real camera model (one ray per pixel), so that what a detector sees follows the projection.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vision/geometry/projection.h"
#include "vision/percepts/frame_context.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::test {

struct SceneBox {
  Eigen::Vector3d lo, hi;  // ego frame, m
  cv::Vec3b bgr;
};

// The ground's colour at (x, y) in the ego frame; nullopt: no field there (the background shows).
using GroundColour = std::function<std::optional<cv::Vec3b>(const Eigen::Vector2d&)>;

// T_ego_camera of the default robot (RobotDescription{}) with these head angles.
Eigen::Isometry3d HeadPose(double pitch_rad, double yaw_rad = 0.0);

// 255 where the pixel's ray meets the ground where `ground` has a colour: the field as the scene
// defines it, for detectors that need ctx.field_mask without the field boundary stage.
cv::Mat GroundMask(const vision::Projection& proj, cv::Size size, const GroundColour& ground);

// Nearest hit (ray parameter) of o + t d with the box; negative when none.
double RayHitsBox(const SceneBox& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d);

// Renders the boxes over the ground z = 0, whose colour at (x, y) `ground` gives (nullopt: no
// ground there, the background shows). Pixels whose ray hits nothing are `background`.
cv::Mat RayCastScene(const vision::Projection& proj, cv::Size size, const std::vector<SceneBox>& boxes,
                     const GroundColour& ground, cv::Vec3b background);

// A rendered scene as one posed frame with the pipeline's colour masks, ready for a detector (the
// context refers to the frame and projection held here).
struct WithoutPose {};

class SceneFrame {
 public:
  SceneFrame(const cv::Mat& bgr, const vision::Projection& proj, const vision::PipelineConfig& config = {});
  // A foreign image instead: the frame has no pose, and the field boundary (field mask and polygon)
  // is prepared too, as the pipeline does before its detectors.
  SceneFrame(const cv::Mat& bgr, const vision::Projection& proj, const vision::PipelineConfig& config, WithoutPose);
  SceneFrame(const SceneFrame&) = delete;
  SceneFrame& operator=(const SceneFrame&) = delete;
  vision::FrameContext& ctx() { return *ctx_; }

 private:
  vision::Frame frame_;
  std::unique_ptr<vision::FrameContext> ctx_;
};

}  // namespace sv::test
