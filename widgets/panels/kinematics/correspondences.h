#pragma once
// The Kinematics panel's clicked correspondences as a Qt-free value (the table model and the undo
// commands work on it). One correspondence: a pixel clicked in one frame and the point of the field
// it shows, clicked on the diagram (snapped to a named feature, or a free point), with what the
// frame says about the robot at that instant (T_ego_torso, the head angles) and where the robot
// stood on the field. Correspondences from many frames and head poses combine into one problem.
//
// In the correspondence file (docs/formats.md, "Correspondence file") a sample's field point is in
// the ego frame; here the field-frame point and the robot's pose are kept (the diagram shows the
// first), and the ego point follows from them. The file's names carry the frame ("frame 12:
// penalty mark own"), so an exported set comes back with its frames and features.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibration/correspondence_file.h"
#include "calibration/kinematic_sample.h"
#include "vision/geometry/field_features.h"
#include "vision/geometry/field_model.h"
#include "vision/geometry/kinematics.h"

namespace sv::widgets {

struct Correspondence {
  std::optional<vision::FieldFeature> feature;  // the snapped feature; nullopt: a free point
  std::string name;                             // the feature's English name, or "(x, y)", or an imported name
  int64_t frame_index = -1;                     // the frame clicked on; -1 when not known (imported)
  std::string frame_name;                       // its name in the source ("frames/000012.png")
  Eigen::Vector2d pixel{0, 0};                  // distorted image, px
  Eigen::Vector2d field_m{0, 0};                // field frame, m (the ego point when !pose_known)
  vision::FieldPose robot_pose;                 // the ego frame in the field at that frame
  bool pose_known = true;                       // false for imported samples: field_m is then the ego point
  Eigen::Isometry3d ego_from_torso = Eigen::Isometry3d::Identity();
  double head_yaw_rad = 0.0, head_pitch_rad = 0.0;

  // The field point in the ego frame of its frame, m (what the solver and the file want).
  Eigen::Vector2d ground_in_ego() const;
  // As reported and written: "frame 12: penalty mark own" (or the name alone without a frame).
  std::string label() const;
};

class Correspondences {
 public:
  const std::vector<Correspondence>& items() const { return items_; }
  const Correspondence& operator[](size_t i) const { return items_[i]; }
  size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  void Insert(size_t at, Correspondence c);
  void Remove(size_t at);
  void Replace(size_t at, Correspondence c);
  void Clear() { items_.clear(); }

  // The solver's samples, in order (T_torso_camera from the head angles through `robot`).
  std::vector<calibration::KinematicSample> Samples(const vision::RobotDescription& robot) const;
  // The file's samples (head angles, not T_torso_camera: the robot config turns them into it).
  std::vector<calibration::CorrespondenceSample> FileSamples() const;
  // From a file's samples: frames and features recovered from the names where they follow the
  // "frame N: feature" form (a feature by its English name among `features`); poses unknown.
  // Samples with T_torso_camera instead of head angles cannot be edited here: they are refused
  // (the index of the first is returned in `refused`).
  static Correspondences FromFile(const std::vector<calibration::CorrespondenceSample>& samples,
                                  const std::vector<vision::FieldFeature>& features, int* refused = nullptr);

 private:
  std::vector<Correspondence> items_;
};

}  // namespace sv::widgets
