// The stage table (pipeline_stages.h): the paper's order, every slot a row reads written above it,
// and the trace (pipeline_trace.h) handing out the context's images and each row's time without
// changing what is detected.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tests/support/test_paths.h"
#include "vision/io/recording.h"
#include "vision/percepts/detections.h"
#include "vision/pipeline/pipeline.h"
#include "vision/pipeline/pipeline_stages.h"
#include "vision/synth/synth_recording.h"

namespace sv::vision {
namespace {

TEST(PipelineStagesTest, EveryReadIsWrittenAboveAndNamesAreUnique) {
  uint32_t written = kSlotFrame;
  std::set<std::string> names;
  for (const PipelineStage& s : PipelineStages()) {
    EXPECT_EQ(s.reads & ~written, 0u) << s.name << " reads a slot no row above it writes";
    EXPECT_NE(s.writes, 0u) << s.name;
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    written |= s.writes;
  }
}

TEST(PipelineStagesTest, DetectorsRunInThePapersOrder) {
  // Field boundary, ball, lines, circle, goal posts, obstacles (paper, "System Overview").
  const std::vector<std::string> paper = {"field boundary", "ball", "lines", "circle", "goal posts", "obstacles"};
  std::vector<std::string> rows;
  for (const PipelineStage& s : PipelineStages()) rows.push_back(s.name);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front(), "hsv");
  // The detectors' rows, in table order, are the paper's list (the ball's row comes with its
  // detector; until then it is the only one that may be missing).
  std::vector<std::string> detectors, expected;
  for (const std::string& r : rows)
    if (std::find(paper.begin(), paper.end(), r) != paper.end()) detectors.push_back(r);
  for (const std::string& p : paper)
    if (p != "ball" || std::find(rows.begin(), rows.end(), p) != rows.end()) expected.push_back(p);
  EXPECT_EQ(detectors, expected);
}

TEST(PipelineStagesTest, TraceHandsOutTheImagesAndTimesWithoutChangingDetections) {
  test::ScratchDir dir;
  SynthOptions o;
  o.out = dir.path() / "rec";
  o.frames = 1;
  o.seed = 3;
  o.lightings = {Lighting::kNormal};
  ASSERT_TRUE(WriteSynthRecording(o).ok());
  auto source = RecordingSource::Open(o.out);
  ASSERT_TRUE(source.ok()) << source.error();
  Frame frame;
  ASSERT_EQ((*source)->Read(frame).status, ReadStatus::kFrame);
  const Pipeline pipeline(Camera((*source)->recording().camera), PipelineConfig{});
  const Detections plain = pipeline.Process(frame);
  PipelineTrace trace;
  const Detections traced = pipeline.Process(frame, &trace);
  Json a = ToJson(plain), b = ToJson(traced);
  a.Set("stage_ms", Json());
  b.Set("stage_ms", Json());
  EXPECT_EQ(a.Dump(), b.Dump());

  const cv::Size size = frame.bgr.size();
  for (const cv::Mat* m : {&trace.green_mask, &trace.white_mask, &trace.black_mask, &trace.field_mask, &trace.line_edges}) {
    ASSERT_FALSE(m->empty());
    EXPECT_EQ(m->size(), size);
    EXPECT_EQ(m->type(), CV_8U);
  }
  EXPECT_GT(cv::countNonZero(trace.line_edges), 100);
  // The edges lie inside the field.
  cv::Mat outside;
  cv::bitwise_and(trace.line_edges, ~trace.field_mask, outside);
  EXPECT_EQ(cv::countNonZero(outside), 0);
  ASSERT_EQ(trace.stage_ms.size(), PipelineStages().size());
  for (size_t i = 0; i < trace.stage_ms.size(); ++i) {
    EXPECT_EQ(trace.stage_ms[i].first, PipelineStages()[i].name);
    EXPECT_GE(trace.stage_ms[i].second, 0.0);
  }

  // Without a pose the line stage runs in image space: its edges, and lines with image
  // coordinates only; the centre circle (on the ground) is not looked for.
  Frame no_pose = frame;
  no_pose.has_pose = false;
  const Detections image_space = pipeline.Process(no_pose, &trace);
  EXPECT_GT(cv::countNonZero(trace.line_edges), 100);
  EXPECT_FALSE(trace.field_mask.empty());
  EXPECT_FALSE(image_space.lines.empty());
  for (const LineDetection& l : image_space.lines) EXPECT_EQ(l.a_m, Eigen::Vector2d::Zero());
  EXPECT_FALSE(image_space.centre_circle.has_value());
}

}  // namespace
}  // namespace sv::vision
