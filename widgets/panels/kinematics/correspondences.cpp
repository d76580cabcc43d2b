#include "widgets/panels/kinematics/correspondences.h"

#include <cstdio>
#include <cstdlib>

namespace sv::widgets {

Eigen::Vector2d Correspondence::ground_in_ego() const {
  if (!pose_known) return field_m;
  return robot_pose.FieldFromEgo().inverse() * field_m;
}

std::string Correspondence::label() const {
  if (frame_index < 0) return name;
  return "frame " + std::to_string(frame_index) + ": " + name;
}

void Correspondences::Insert(size_t at, Correspondence c) {
  items_.insert(items_.begin() + static_cast<std::ptrdiff_t>(std::min(at, items_.size())), std::move(c));
}

void Correspondences::Remove(size_t at) {
  if (at < items_.size()) items_.erase(items_.begin() + static_cast<std::ptrdiff_t>(at));
}

void Correspondences::Replace(size_t at, Correspondence c) {
  if (at < items_.size()) items_[at] = std::move(c);
}

std::vector<calibration::KinematicSample> Correspondences::Samples(const vision::RobotDescription& robot) const {
  std::vector<calibration::KinematicSample> out;
  out.reserve(items_.size());
  for (const Correspondence& c : items_) {
    calibration::KinematicSample s;
    s.name = c.label();
    s.ego_from_torso = c.ego_from_torso;
    s.torso_from_camera = vision::TorsoFromCamera(robot, c.head_yaw_rad, c.head_pitch_rad);
    s.pixel = c.pixel;
    s.ground_in_ego = c.ground_in_ego();
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<calibration::CorrespondenceSample> Correspondences::FileSamples() const {
  std::vector<calibration::CorrespondenceSample> out;
  out.reserve(items_.size());
  for (const Correspondence& c : items_) {
    calibration::CorrespondenceSample s;
    s.name = c.label();
    s.ego_from_torso = c.ego_from_torso;
    s.head_yaw_rad = c.head_yaw_rad;
    s.head_pitch_rad = c.head_pitch_rad;
    s.pixel = c.pixel;
    s.field_in_ego = c.ground_in_ego();
    out.push_back(std::move(s));
  }
  return out;
}

Correspondences Correspondences::FromFile(const std::vector<calibration::CorrespondenceSample>& samples,
                                          const std::vector<vision::FieldFeature>& features, int* refused) {
  Correspondences out;
  if (refused) *refused = -1;
  for (size_t i = 0; i < samples.size(); ++i) {
    const calibration::CorrespondenceSample& s = samples[i];
    if (!s.head_yaw_rad || !s.head_pitch_rad) {
      if (refused && *refused < 0) *refused = static_cast<int>(i);
      continue;
    }
    Correspondence c;
    c.name = s.name.empty() ? "sample " + std::to_string(i) : s.name;
    // "frame N: rest"
    long long frame = -1;
    int consumed = 0;
    if (std::sscanf(c.name.c_str(), "frame %lld: %n", &frame, &consumed) == 1 && consumed > 0 && frame >= 0) {
      c.frame_index = frame;
      c.name = c.name.substr(static_cast<size_t>(consumed));
    }
    for (const vision::FieldFeature& f : features)
      if (f.name() == c.name) c.feature = f;
    c.pixel = s.pixel;
    c.field_m = s.field_in_ego;
    c.pose_known = false;
    c.ego_from_torso = s.ego_from_torso;
    c.head_yaw_rad = *s.head_yaw_rad;
    c.head_pitch_rad = *s.head_pitch_rad;
    out.items_.push_back(std::move(c));
  }
  return out;
}

}  // namespace sv::widgets
