// The ball stage (ball_detector.h) through the pipeline on rendered views: a ball in front of the
// robot is found where it is, on the ground where it lies, with its candidate; the same view
// without the ball shows none; the stage's switches do what they say.
#include "vision/detectors/ball_detector.h"

#include <cstdio>
#include <gtest/gtest.h>

#include "tests/support/synth_view.h"
#include "vision/pipeline/pipeline.h"
#include "vision/synth/scene.h"

namespace sv::vision {
namespace {

const FieldPose kPose{-1.5, 0.5, 0.3};
constexpr double kYaw = 0.2, kPitch = 0.6;

// A ball `distance_m` ahead along the head's bearing.
Eigen::Vector2d Ahead(double distance_m) {
  const double b = kPose.theta_rad + kYaw;
  return {kPose.x_m + distance_m * std::cos(b), kPose.y_m + distance_m * std::sin(b)};
}

Detections Detect(const test::SynthView& v, const PipelineConfig& config = {}) {
  const Pipeline pipeline(test::SharedRenderer().camera(), config);
  Frame f;
  f.bgr = v.out.bgr;
  f.has_pose = true;
  f.ego_from_camera = v.ego_from_camera;
  f.name = "rendered";
  return pipeline.Process(f);
}

// Even light with a camera's sensor noise: the shipped model learned the ball's colours from noisy
// frames, as every camera gives them.
vision::Illumination CameraLighting() {
  vision::Illumination il;
  il.vignetting = 0.0f;
  il.noise_seed = 11;
  return il;
}

TEST(BallDetectorTest, ARenderedBallIsFoundWhereItIsAndWhereItLies) {
  for (const double distance : {1.0, 2.0, 3.0}) {
    Scene s = MakeFieldScene(FieldDimensions{});
    AddBall(s, Ahead(distance));
    const test::SynthView v = test::RenderView(s, kPose, kYaw, kPitch, CameraLighting());
    ASSERT_EQ(v.truth.balls.size(), 1u);
    const TruthBall& truth = v.truth.balls.front();
    ASSERT_TRUE(truth.observable) << distance;
    const Detections d = Detect(v);
    ASSERT_EQ(d.balls.size(), 1u) << distance << " m";
    const BallDetection& b = d.balls.front();
    EXPECT_LE((b.center_px - truth.center_px).norm(), 0.3 * truth.radius_px) << distance;
    EXPECT_NEAR(b.radius_px, truth.radius_px, 0.3 * truth.radius_px) << distance;
    EXPECT_LE((b.ego_m - truth.ego_m).norm(), 0.05 * distance + 0.05) << distance;
    EXPECT_GE(b.probability, PipelineConfig{}.ball.min_probability);
    EXPECT_LE(b.probability, 1.0);
    int as_ball = 0;
    for (const BallCandidate& c : d.ball_candidates) {
      EXPECT_GE(c.arc_fraction, 1.0 / 3);
      as_ball += c.verdict == BallVerdict::kBall;
    }
    EXPECT_EQ(as_ball, 1);
  }
}

TEST(BallDetectorTest, NoBallWhereThereIsNone) {
  const test::SynthView v = test::RenderView(MakeFieldScene(FieldDimensions{}), kPose, kYaw, kPitch);
  EXPECT_TRUE(Detect(v).balls.empty());
}

TEST(BallDetectorTest, TheSwitchesDoWhatTheySay) {
  Scene s = MakeFieldScene(FieldDimensions{});
  AddBall(s, Ahead(1.5));
  const test::SynthView v = test::RenderView(s, kPose, kYaw, kPitch);
  PipelineConfig off;
  off.ball.enabled = false;
  const Detections none = Detect(v, off);
  EXPECT_TRUE(none.balls.empty());
  EXPECT_TRUE(none.ball_candidates.empty());
  // Without the colour check and the cascade every candidate is a ball, with probability 1.
  PipelineConfig all;
  all.ball.colour_check = false;
  all.ball.cascade = false;
  const Detections every = Detect(v, all);
  EXPECT_EQ(every.balls.size(), every.ball_candidates.size());
  for (const BallCandidate& c : every.ball_candidates) {
    EXPECT_EQ(c.verdict, BallVerdict::kBall);
    EXPECT_DOUBLE_EQ(c.probability, 1.0);
    EXPECT_DOUBLE_EQ(c.colour_distance, -1.0);
  }
  // A model object handed to the pipeline is the one it uses: an empty cascade with no colour
  // prototypes accepts every candidate.
  PipelineConfig handed;
  handed.ball_model = std::make_shared<const BallModel>();
  EXPECT_EQ(Detect(v, handed).balls.size(), every.ball_candidates.size());
}

// A candidate whose outline covers at most partial_arc_fraction of its circle is reported only
// from partial_min_probability on: the same ball, made "partial" by raising partial_arc_fraction
// to its arc, is dropped when its probability is below that bar and kept when it is above.
TEST(BallDetectorTest, APartialOutlineNeedsTheHigherProbability) {
  bool tried = false;
  // Balls from near to far in even light: those found with a probability below 1 are the tests.
  for (const double distance : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0}) {
    Scene s = MakeFieldScene(FieldDimensions{});
    AddBall(s, Ahead(distance));
    const test::SynthView v = test::RenderView(s, kPose, kYaw, kPitch, CameraLighting());
    const Detections d = Detect(v);
    ASSERT_LE(d.balls.size(), 1u) << distance << " m";
    if (d.balls.empty()) continue;
    const double p = d.balls.front().probability;
    std::printf("[ ball     ] %.1f m: probability %.3f\n", distance, p);
    if (p >= 0.99) continue;  // no room above it for the bar
    double arc = 0;
    for (const BallCandidate& c : d.ball_candidates)
      if (c.verdict == BallVerdict::kBall) arc = c.arc_fraction;
    tried = true;
    PipelineConfig strict;
    strict.ball.partial_arc_fraction = arc;
    strict.ball.partial_min_probability = std::min(1.0, p + 0.01);
    const Detections dropped = Detect(v, strict);
    EXPECT_TRUE(dropped.balls.empty()) << distance << " m: arc " << arc << ", probability " << p;
    PipelineConfig lenient = strict;
    lenient.ball.partial_min_probability = std::max(0.5, p - 0.01);
    EXPECT_EQ(Detect(v, lenient).balls.size(), 1u) << distance << " m";
    PipelineConfig whole = strict;
    whole.ball.partial_arc_fraction = std::max(0.0, arc - 0.01);  // the outline is not partial
    EXPECT_EQ(Detect(v, whole).balls.size(), 1u) << distance << " m";
  }
  EXPECT_TRUE(tried) << "every rendered ball had probability 1: the test needs one below it";
}

}  // namespace
}  // namespace sv::vision
