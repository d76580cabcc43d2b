// Automatic kinematic calibration from field lines (calibration/line_calibration.h) against
// segments made by projecting the true field lines through a known offset, with endpoint noise,
// the unmodelled centre circle and random false detections (calibration/synthetic_line_frames.h).
#include "calibration/line_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calibration/synthetic_line_frames.h"
#include "vision/camera/camera.h"

namespace sv::calibration {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(LineCalibrationTest, RecoversTheOffsetFromNoisyLinesWithClutter) {
  const vision::CameraModel camera = vision::DefaultWideAngleCamera();
  const SyntheticLineOptions o;  // 6 frames, 0.7 px endpoint noise, 15% false segments, centre circle
  const auto frames = MakeSyntheticLineFrames(camera, vision::RobotDescription{}, o);
  ASSERT_EQ(frames.size(), 6u);
  size_t segments = 0;
  for (const LineFrame& f : frames) segments += f.segments.size();
  EXPECT_GT(segments, 60u);
  auto r = CalibrateKinematicsFromLines(camera, frames, LineCalibrationOptions{});
  ASSERT_TRUE(r.ok()) << r.error();
  const double t_err = (r->offset.translation_m - o.true_offset.translation_m).norm();
  const double r_err = (r->offset.rotation_rad - o.true_offset.rotation_rad).cwiseAbs().maxCoeff() / kDeg;
  std::printf(
      "[lines] %d of %d segments matched, %d rounds, %d iterations, %.1f ms; rms %.2f -> %.2f px; "
      "translation error %.2f mm, rotation error %.3f deg\n",
      r->matched, r->segments, r->rounds, r->iterations, 1e3 * r->seconds, r->rms_before_px, r->rms_after_px,
      1e3 * t_err, r_err);
  EXPECT_LT(t_err, 0.01);
  EXPECT_LT(r_err, 0.3);
  EXPECT_LT(r->rms_after_px, 1.5);
  EXPECT_GT(r->rms_before_px, 5.0);
  for (int m : r->matched_per_frame) EXPECT_GT(m, 0);
  EXPECT_EQ(r->termination, SolverTermination::kConverged);
}

TEST(LineCalibrationTest, NoLinesInViewIsAnError) {
  const vision::CameraModel camera = vision::DefaultWideAngleCamera();
  SyntheticLineOptions o;
  const auto frames = MakeSyntheticLineFrames(camera, vision::RobotDescription{}, o);
  std::vector<LineFrame> empty = frames;
  for (LineFrame& f : empty) f.segments.clear();
  auto r = CalibrateKinematicsFromLines(camera, empty, LineCalibrationOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("matched 0 of 0 usable segments"), std::string::npos) << r.error();

  // Cancelled before the first round.
  JobCallbacks cancel;
  cancel.cancel = [] { return true; };
  auto c = CalibrateKinematicsFromLines(camera, frames, LineCalibrationOptions{}, cancel);
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_EQ(c->termination, SolverTermination::kCancelled);
}

TEST(LineCalibrationTest, OptionsNameTheBadField) {
  LineCalibrationOptions o;
  std::string why;
  EXPECT_TRUE(o.Check(&why)) << why;
  o.gates_m = {};
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("gates_m"), std::string::npos);
  o = {};
  o.max_angle_rad = 2.0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("max_angle_rad"), std::string::npos);
}

}  // namespace
}  // namespace sv::calibration
