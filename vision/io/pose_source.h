#pragma once
// Where the camera is when a frame is taken. A live robot would feed joint and IMU readings; files
// recorded by this tool carry their own poses (see recording metadata); a camera on a tripod or an
// unlabelled folder uses a fixed pose from the robot description and fixed head angles.
#include <memory>

#include "vision/geometry/kinematics.h"

namespace sv::vision {

struct FramePose {
  Eigen::Isometry3d ego_from_camera = Eigen::Isometry3d::Identity();
  std::optional<KinematicState> kinematics;
};

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  virtual FramePose PoseAt(double stamp_s, int64_t index) const = 0;
};

// The same pose for every frame.
class FixedPoseSource final : public PoseSource {
 public:
  FixedPoseSource(const RobotDescription& robot, const KinematicState& state, const KinematicOffset& offset = {})
      : pose_{EgoFromCamera(robot, state, offset), state} {}
  explicit FixedPoseSource(const Eigen::Isometry3d& ego_from_camera) : pose_{ego_from_camera, std::nullopt} {}
  FramePose PoseAt(double, int64_t) const override { return pose_; }

 private:
  FramePose pose_;
};

}  // namespace sv::vision
