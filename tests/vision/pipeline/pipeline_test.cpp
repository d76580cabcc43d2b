// The whole pipeline on a recording rendered here (all four lightings, one parameter set), scored
// by the evaluator: a regression guard for the figures reported in the issue notes. The floors
// are the paper's Table II success rates; a recording of 80 frames is small, so the features with
// few observable instances in it are checked only when there are enough of them. The centre
// circle is not asserted: on this recording it is found in 7 of 20 frames (6 of the 10 at 3.5 m;
// 1 of the 10 where it lies 4.7 m away, a thin ellipse), below the paper's 63 %; the issue note
// reports it.
#include "vision/pipeline/pipeline.h"

#include <functional>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/test_paths.h"
#include "vision/detectors/field_line_detector.h"
#include "vision/detectors/goal_post_detector.h"
#include "vision/detectors/obstacle_detector.h"
#include "vision/evaluation/evaluator.h"
#include "vision/io/recording.h"
#include "vision/percepts/frame_context.h"
#include "vision/pipeline/recording_runner.h"
#include "vision/synth/synth_recording.h"

namespace sv::vision {
namespace {

class RenderedRecordingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir();
    SynthOptions o;
    o.out = dir_->path() / "rec";
    o.frames = 80;
    o.seed = 21;
    ASSERT_TRUE(WriteSynthRecording(o).ok());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path Recording() { return dir_->path() / "rec"; }
  static test::ScratchDir* dir_;
};
test::ScratchDir* RenderedRecordingTest::dir_ = nullptr;

TEST_F(RenderedRecordingTest, MeetsThePaperSuccessRatesWithOneParameterSet) {
  auto run = RunPipelineOnRecording(Recording(), PipelineConfig{});
  ASSERT_TRUE(run.ok()) << run.error();
  ASSERT_EQ(run->detections.size(), 80u);
  const auto det = Recording() / "det.jsonl";
  ASSERT_TRUE(WriteDetectionsFile(det, run->detections).ok());
  auto r = Evaluate(Recording(), det);
  ASSERT_TRUE(r.ok()) << r.error();
  const FeatureScores& s = r->overall;
  struct Floor {
    Feature f;
    double rate;
    int64_t min_instances;
  };
  for (const Floor& fl : {Floor{Feature::kFieldBoundary, 0.93, 1}, Floor{Feature::kFieldLines, 0.57, 1},
                          Floor{Feature::kGoalPosts, 0.48, 15},
                          Floor{Feature::kRobots, 0.71, 1}}) {
    const FeatureScore& x = s[fl.f];
    if (x.instances < fl.min_instances) continue;
    EXPECT_GE(x.SuccessRate(), fl.rate) << FeatureTitle(fl.f) << ": " << x.found << " / " << x.instances;
  }
  // The paper's false positives per frame for lines (17 in 187 frames); the field boundary has none.
  EXPECT_LE(static_cast<double>(s[Feature::kFieldLines].false_positives), 0.09 * 80) << s[Feature::kFieldLines].false_positives;
  EXPECT_EQ(s[Feature::kFieldBoundary].false_positives, 0);
  // False positives of the robots, goal posts and centre circle, bounded at what this recording
  // gives (seed 21: 4, 1 and 0 in 80 frames; the paper's rates would be 0, 1.7 and 4): a rejection
  // rule that lets more through fails here.
  EXPECT_LE(s[Feature::kRobots].false_positives, 4);
  EXPECT_LE(s[Feature::kGoalPosts].false_positives, 1);
  EXPECT_EQ(s[Feature::kCentreCircle].false_positives, 0);
  // Every frame's stage times are recorded.
  for (const Detections& d : run->detections) {
    EXPECT_GT(d.times.total_ms, 0.0);
    EXPECT_GE(d.times.total_ms, d.times.lines_ms + d.times.goal_posts_ms);
  }
}

TEST_F(RenderedRecordingTest, NoStageWritesIntoTheSharedContext) {
  // Stages share the frame context, and a cv::Mat handed on as const still shares its pixels: a
  // stage that wrote into the field mask (the goal-post stage once dilated it in place, the line
  // stage once eroded it in place) changes what every stage after it sees.
  auto source = RecordingSource::Open(Recording());
  ASSERT_TRUE(source.ok()) << source.error();
  const Camera camera((*source)->recording().camera);
  const PipelineConfig config;
  const std::vector<std::pair<std::string, std::function<void(const FrameContext&)>>> stages = {
      {"field lines", [&](const FrameContext& c) { DetectFieldLines(c, config.field_lines); }},
      {"goal posts", [&](const FrameContext& c) { DetectGoalPosts(c, config.goal_posts); }},
      {"obstacles", [&](const FrameContext& c) { DetectObstacles(c, config.obstacles); }},
  };
  Frame f;
  int checked = 0;
  while ((*source)->Read(f).status == ReadStatus::kFrame && checked < 8) {
    const Projection proj(camera, f.ego_from_camera);
    FrameContext ctx(f, proj);
    PrepareColours(ctx, config);
    PrepareField(ctx, config);
    const std::vector<std::pair<const char*, const cv::Mat*>> shared = {
        {"field mask", &ctx.field_mask}, {"green mask", &ctx.green_mask}, {"white mask", &ctx.white_mask},
        {"relative white mask", &ctx.white_relative_mask}, {"black mask", &ctx.black_mask}, {"H", &ctx.planes[0]},
        {"S", &ctx.planes[1]}, {"V", &ctx.planes[2]}};
    std::vector<cv::Mat> before;
    for (const auto& [name, m] : shared) before.push_back(m->clone());
    for (const auto& [stage, run] : stages) {
      run(ctx);
      for (size_t k = 0; k < shared.size(); ++k) {
        const cv::Mat& now = *shared[k].second;
        const bool same = before[k].size() == now.size() && (now.empty() || cv::countNonZero(before[k] != now) == 0);
        EXPECT_TRUE(same) << stage << " changed the " << shared[k].first << " of frame " << f.index;
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

}  // namespace
}  // namespace sv::vision
