// The stage table (pipeline_stages.h): the paper's order, every slot a row reads written above it,
// and the trace (pipeline_trace.h) handing out the context's images and each row's time without
// changing what is detected.
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tests/support/raycast_scene.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/detectors/circle_detection.h"
#include "vision/io/recording.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"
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

// Eight short lines tangent to a circle of 0.75 m around (2, 0.5) m (every 45 deg, 0.3 m long),
// the first slid 0.05 m along itself so that the centre estimates spread; check counts per line.
FieldLineResult TangentLines(const std::vector<int>& v_g, const std::vector<int>& v_e) {
  FieldLineResult lines;
  const Eigen::Vector2d centre(2.0, 0.5);
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4;
    const Eigen::Vector2d touch = centre + 0.75 * Eigen::Vector2d(std::cos(a), std::sin(a));
    const Eigen::Vector2d along(-std::sin(a), std::cos(a));
    const Eigen::Vector2d mid = touch + (k == 0 ? 0.05 : 0.0) * along;
    LineDetection& l = lines.lines.emplace_back();
    l.a_m = mid - 0.15 * along;
    l.b_m = mid + 0.15 * along;
    l.v_g = v_g[static_cast<size_t>(k)];
    l.v_e = v_e[static_cast<size_t>(k)];
  }
  return lines;
}

// Eq. (2) at the centre-circle stage: P(C) = (sum V_Gi / (n V_GM)) (sum V_Ei / (n V_EM))
// MaxPtDistance(P) / 0.75 over the lines that gave a centre estimate (all eight here).
TEST(CentreCircleStageTest, TheProbabilityIsEquationTwoOfTheLinesChecks) {
  const Frame frame;
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  const FrameContext ctx(frame, proj);
  PipelineConfig config;
  config.centre_circle.check_image = false;
  config.centre_circle.unmerged_segments = false;
  ASSERT_EQ(config.field_lines.check_points, 10);  // V_GM = V_EM = 20
  const FieldLineResult lines = TangentLines({20, 18, 16, 14, 20, 18, 16, 14}, {12, 10, 12, 10, 12, 10, 12, 10});
  std::vector<Segment2> segments;
  for (const LineDetection& l : lines.lines) segments.push_back({l.a_m, l.b_m});
  const auto fit = DetectCircle(segments, config.centre_circle.fit);
  ASSERT_TRUE(fit.has_value());
  ASSERT_EQ(fit->segments.size(), 8u);
  ASSERT_GT(fit->spread_m, 0.01);
  const auto circle = DetectCentreCircle(ctx, lines, config);
  ASSERT_TRUE(circle.has_value());
  EXPECT_LT((circle->center_m - fit->center).norm(), 1e-12);
  // sum V_G = 136 of 8 * 20: 0.85; sum V_E = 88 of 160: 0.55; 0.85 * 0.55 = 0.4675.
  EXPECT_NEAR(circle->probability, 0.4675 * fit->spread_m / 0.75, 1e-12);
  // With full counts the first two factors are 1: the spread's share of the radius alone.
  const auto full = DetectCentreCircle(ctx, TangentLines(std::vector<int>(8, 20), std::vector<int>(8, 20)), config);
  ASSERT_TRUE(full.has_value());
  EXPECT_NEAR(full->probability, fit->spread_m / 0.75, 1e-12);
}

}  // namespace
}  // namespace sv::vision
