// Harvesting, training and scoring the ball model (ball_harvest.h, ball_training.h,
// ball_model_score.h) end to end on a small rendered recording: positives sit on the true balls,
// negatives on none; training gives a consistent model with per-stage rates and held-out figures,
// is cancelled when asked and refuses a set without negatives; the trained model, handed to the
// scorer as an object, finds balls on the recording.

#include <gtest/gtest.h>

#include "calibration/ball/ball_harvest.h"
#include "calibration/ball/ball_model_score.h"
#include "calibration/ball/ball_training.h"
#include "tests/support/test_paths.h"
#include "vision/synth/ground_truth.h"
#include "vision/synth/synth_recording.h"

namespace sv::calibration {
namespace {

class BallTrainingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir();
    vision::SynthOptions o;
    o.out = dir_->path() / "rec";
    o.frames = 60;
    o.seed = 5;
    ASSERT_TRUE(vision::WriteSynthRecording(o).ok());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path Rec() { return dir_->path() / "rec"; }
  static test::ScratchDir* dir_;
};
test::ScratchDir* BallTrainingTest::dir_ = nullptr;

TEST_F(BallTrainingTest, HarvestTrainAndScore) {
  test::ScratchDir work;
  auto set = SampleSet::Create(work / "set");
  ASSERT_TRUE(set.ok()) << set.error();
  auto harvest = HarvestBallSamples(Rec(), set.value(), vision::PipelineConfig{}, HarvestOptions{});
  ASSERT_TRUE(harvest.ok()) << harvest.error();
  EXPECT_EQ(harvest->frames, 60);
  ASSERT_GE(harvest->positives, 8);
  ASSERT_GE(harvest->negatives, 8);
  // Each positive's box is on a true ball of its frame, each negative's on none.
  const auto truth = vision::ReadGroundTruth(Rec().string()).value();
  for (const SampleEntry& e : set.value().entries()) {
    const Eigen::Vector2d c(e.box.x + e.box.width / 2.0, e.box.y + e.box.height / 2.0);
    bool on_ball = false;
    for (const vision::TruthBall& b : truth[static_cast<size_t>(e.origin.frame)].balls)
      on_ball |= b.projected && (c - b.center_px).norm() <= b.radius_px;
    EXPECT_EQ(on_ball, e.label == SampleLabel::kPositive) << "sample " << e.id;
  }
  ASSERT_TRUE(set.value().AugmentAll().ok());

  BallTrainingOptions o;
  o.cascade.weak_classifiers = 20;
  std::vector<double> fractions;
  const BallTrainingResult r = TrainBallCascade(set.value(), o, [&](double f, const std::string&) { fractions.push_back(f); });
  ASSERT_EQ(r.status, BallTrainingResult::Status::kTrained) << r.message;
  ASSERT_TRUE(r.model);
  EXPECT_TRUE(r.model->Check());
  EXPECT_FALSE(r.model->colour.empty());
  EXPECT_LE(r.model->cascade.WeakCount(), 20);
  ASSERT_FALSE(r.stages.empty());
  for (const StageReport& s : r.stages) EXPECT_GE(s.hit_rate, o.cascade.min_hit_rate);
  EXPECT_GT(r.test_positives, 0);
  EXPECT_GT(r.test_negatives, 0);
  EXPECT_EQ(r.positives + r.test_positives, set.value().Count(SampleLabel::kPositive));
  EXPECT_GT(r.seconds, 0.0);
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);

  // Scored on the recording it was harvested from, the model finds most of its balls.
  auto score = ScoreBallModel(Rec(), vision::PipelineConfig{}, r.model);
  ASSERT_TRUE(score.ok()) << score.error();
  EXPECT_EQ(score->frames, 60);
  ASSERT_GT(score->ball.instances, 0);
  EXPECT_GE(score->ball.SuccessRate(), 0.6) << score->ball.found << " of " << score->ball.instances;
  // Cancelled from the first frame on, the scoring stops and says so.
  JobCallbacks stop;
  stop.cancel = [] { return true; };
  EXPECT_FALSE(ScoreBallModel(Rec(), vision::PipelineConfig{}, r.model, stop).ok());
}

TEST_F(BallTrainingTest, CancelledAndRefused) {
  test::ScratchDir work;
  auto set = SampleSet::Create(work / "set");
  ASSERT_TRUE(set.ok());
  HarvestOptions h;
  h.max_negatives = 1;
  h.every = 3;
  ASSERT_TRUE(HarvestBallSamples(Rec(), set.value(), vision::PipelineConfig{}, h).ok());
  EXPECT_EQ(TrainBallCascade(set.value(), {}, {}, [] { return true; }).status, BallTrainingResult::Status::kCancelled);
  std::vector<int> negatives;
  for (const SampleEntry& e : set.value().entries())
    if (e.label == SampleLabel::kNegative) negatives.push_back(e.id);
  ASSERT_TRUE(set.value().Delete(negatives).ok());
  const BallTrainingResult r = TrainBallCascade(set.value(), {});
  EXPECT_EQ(r.status, BallTrainingResult::Status::kFailed);
  EXPECT_NE(r.message.find((work / "set").string()), std::string::npos) << r.message;
  EXPECT_FALSE(r.model);
}

}  // namespace
}  // namespace sv::calibration
