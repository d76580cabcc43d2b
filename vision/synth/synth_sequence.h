#pragma once
// SynthSequence: what each frame of a rendered recording shows, from a seed. The recording is cut
// into segments of segment_frames frames; each segment draws (from its own generator, seeded by
// the recording seed and the segment number, so any frame can be produced without the others):
//  - the camera robot's pose on the field and a walking twist (or standing still), integrated
//    smoothly over the segment;
//  - head yaw and pitch sweeps (yaw within +-1.2 rad, pitch 0.1..1.0 rad, down positive) and the
//    torso's walking sway (small roll and pitch), which feed the kinematic chain (kinematics.h);
//  - the scene (GenerateScene): 1-3 balls, 2-4 other robots, people and white clutter beyond the
//    carpet; balls and robots are often placed where the robot is looking;
//  - the lights of every condition (DrawIllumination).
// Per frame, the camera robot's own legs (OwnBody, scene.h) stand at its pose; walking, the left
// foot is ahead of the right by 0.05 sin(step phase) m (the same phase as the torso's sway), standing
// both feet are level.
// The lighting of frame i is lightings[floor(i * L / frames)] (L conditions in equal consecutive
// blocks). Timestamps are i * frame_step_s. With motion_blur, every frame gets a linear blur of
// 2.5..7 px in a random direction.
// With variety (variety.h) other than kNone, each segment also has a look: its carpet (per block of
// kCarpetBlockSegments segments: SynthFrameSpec::carpet, the scene's field line width), light,
// torso height, head pitch range, other robots and what stands beyond the carpet, and the blur
// length range. The draws above stay as they are; the look only maps or adds to them, from streams
// of its own, so kNone gives exactly the frames without variety.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vision/geometry/field_model.h"
#include "vision/geometry/kinematics.h"
#include "vision/synth/illumination.h"
#include "vision/synth/lighting.h"
#include "vision/synth/rng.h"
#include "vision/synth/scene.h"
#include "vision/synth/variety.h"

namespace sv::vision {

// A random scene for one segment: the field furniture of MakeFieldScene plus balls, other robots,
// people and clutter. Objects on the field keep clear of the camera robot at `robot_pose`; about
// two thirds of the balls and half of the robots lie within ~1 rad of `look_bearing_rad` (ego).
// variety.enabled: the robots' colours and proportions and extra people and white things beyond
// the carpet are drawn from variety's own stream (rng draws the same values as without).
Scene GenerateScene(const FieldDimensions& field, Rng& rng, const FieldPose& robot_pose, double look_bearing_rad,
                    const SceneVariety& variety = {});

struct SynthSequenceOptions {
  int64_t frames = 40;  // [1, 1000000]
  uint64_t seed = 1;    // any value; equal seeds give equal recordings
  std::vector<Lighting> lightings{kAllLightings.begin(), kAllLightings.end()};  // blocks, in order; 1..4 distinct
  bool motion_blur = false;                                                     // blur every frame (see above)
  double frame_step_s = 1.0 / 30.0;                                             // between timestamps, s; (0, 10]
  int segment_frames = 10;  // frames per random pose and scene; [1, 10000]
  Variety variety = Variety::kNone;  // how far the looks vary (variety.h); kNone: the one look
  FieldDimensions field;
  RobotDescription robot;
  KinematicOffset offset;  // the robot's torso-camera offset (zero: the nominal model)
  bool Check(std::string* why = nullptr) const;
};

struct SynthFrameSpec {
  int64_t index = 0;
  double stamp_s = 0.0;
  Lighting lighting = Lighting::kNormal;
  bool motion_blur = false;
  FieldPose robot_pose;  // the camera robot's ego frame in the field
  KinematicState kinematics;
  Eigen::Isometry3d ego_from_torso = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d ego_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d field_from_camera = Eigen::Isometry3d::Identity();
  std::shared_ptr<const Scene> scene;  // shared by the frames of a segment
  OwnBody own_body;                    // the camera robot's legs at robot_pose (Renderer::Render's own_body)
  Illumination illumination;
  int64_t carpet_block = 0;  // segment / kCarpetBlockSegments with variety, else 0 (one carpet)
  CarpetLook carpet;         // the carpet of the block (kNone: defaults; the renderer's options stand)
};

class SynthSequence {
 public:
  explicit SynthSequence(SynthSequenceOptions options);

  const SynthSequenceOptions& options() const { return options_; }
  int64_t frames() const { return options_.frames; }
  Lighting LightingOf(int64_t index) const;
  // The lighting conditions present, in block order, each once.
  std::vector<Lighting> LightingsPresent() const;
  // Frame `index` in [0, frames). Keeps the last segment (not thread-safe).
  SynthFrameSpec Frame(int64_t index);

 private:
  struct Segment;
  std::shared_ptr<const Segment> SegmentAt(int64_t segment);
  SynthSequenceOptions options_;
  int64_t cached_index_ = -1;
  std::shared_ptr<const Segment> cached_;
};

}  // namespace sv::vision
