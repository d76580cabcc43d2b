// The frames of automatic kinematic calibration from a recording (recording_line_frames.h): every
// frame in the range with a pose, with the checked line segments of the pipeline; progress per
// frame; cancel; a range without frames is an error.
#include "calibration/recording_line_frames.h"

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"
#include "vision/synth/synth_recording.h"

namespace sv::calibration {
namespace {

TEST(RecordingLineFramesTest, FramesOfTheRangeWithTheirSegments) {
  test::ScratchDir dir;
  vision::SynthOptions o;
  o.out = dir / "rec";
  o.frames = 6;
  o.seed = 3;
  o.lightings = {vision::Lighting::kNormal};
  ASSERT_TRUE(vision::WriteSynthRecording(o).ok());
  auto rec = vision::ReadRecording(dir / "rec");
  ASSERT_TRUE(rec.ok()) << rec.error();
  std::vector<double> progress;
  JobCallbacks callbacks;
  callbacks.progress = [&](double f, const std::string&) { progress.push_back(f); };
  auto frames = LineFramesFromRecording(*rec, rec->robot.description, vision::PipelineConfig{}, 1, 4, callbacks);
  ASSERT_TRUE(frames.ok()) << frames.error();
  ASSERT_EQ(frames->frames.size(), 4u);
  EXPECT_EQ(frames->frames.front().name, "frames/000001.png");
  size_t segments = 0;
  for (const LineFrame& f : frames->frames) segments += f.segments.size();
  EXPECT_GT(segments, 8u) << "the rendered field's lines are found";
  // The nominal chain of each frame (no offset): the recording's own pose is the chain with its offset.
  const vision::RecordedFrame& rf = rec->frames[1];
  const Eigen::Isometry3d chain = vision::EgoFromCamera(frames->frames[0].ego_from_torso, rec->robot.offset, frames->frames[0].torso_from_camera);
  EXPECT_LT((chain.matrix() - rf.ego_from_camera.matrix()).norm(), 1e-9);
  ASSERT_GE(progress.size(), 2u);
  EXPECT_EQ(progress.back(), 1.0);
  for (size_t i = 1; i < progress.size(); ++i) EXPECT_GE(progress[i], progress[i - 1]);

  JobCallbacks cancel;
  cancel.cancel = [] { return true; };
  auto cancelled = LineFramesFromRecording(*rec, rec->robot.description, vision::PipelineConfig{}, 0, 6, cancel);
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error(), kCancelledMessage);
  auto none = LineFramesFromRecording(*rec, rec->robot.description, vision::PipelineConfig{}, 100, 5);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("no frame"), std::string::npos) << none.error();
}

}  // namespace
}  // namespace sv::calibration
