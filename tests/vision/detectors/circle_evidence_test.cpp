#include "vision/detectors/circle_evidence.h"

#include <random>

#include <gtest/gtest.h>

#include "tests/support/raycast_scene.h"
#include "vision/camera/camera.h"
#include "vision/detectors/circle_detection.h"

namespace sv::vision {
namespace {

// The default robot looking down at lit grass with a painted circle (radius 0.75 m, line 5 cm)
// around kCentre and a straight line 1 m to its side; sensor noise added (sigma 5, as in a dim hall).
const Eigen::Vector2d kCentre(2.0, 0.0);

class CircleEvidenceTest : public ::testing::Test {
 protected:
  CircleEvidenceTest() : proj_(Camera(DefaultWideAngleCamera()), test::HeadPose(0.5)) {
    ground_ = [](const Eigen::Vector2d& g) -> std::optional<cv::Vec3b> {
      if (std::abs(g.x()) >= 6 || std::abs(g.y()) >= 4) return std::nullopt;
      const bool on_circle = std::abs((g - kCentre).norm() - 0.75) < 0.025;
      const bool on_line = std::abs(g.y() + 1.75) < 0.025;
      return on_circle || on_line ? cv::Vec3b(200, 200, 200) : cv::Vec3b(40, 140, 50);
    };
    bgr_ = test::RayCastScene(proj_, {640, 480}, {}, ground_, {110, 110, 110});
    cv::Mat noise(bgr_.size(), CV_16SC3);
    cv::randn(noise, 0, 5);
    cv::Mat noisy;
    bgr_.convertTo(noisy, CV_16SC3);
    noisy += noise;
    noisy.convertTo(bgr_, CV_8UC3);
    scene_ = std::make_unique<test::SceneFrame>(bgr_, proj_);
    scene_->ctx().field_mask = test::GroundMask(proj_, bgr_.size(), ground_);
  }

  CircleEvidence At(const Eigen::Vector2d& c) const { return CircleEvidenceInImage(scene_->ctx(), c, 0.75, CircleEvidenceOptions{}); }

  Projection proj_;
  test::GroundColour ground_;
  cv::Mat bgr_;
  std::unique_ptr<test::SceneFrame> scene_;
};

TEST_F(CircleEvidenceTest, ThePaintedCircleShowsAndCentresBesideItDoNot) {
  const CircleEvidenceOptions o;
  const CircleEvidence here = At(kCentre);
  EXPECT_GE(here.in_view, o.min_in_view);
  EXPECT_GE(here.on_line, 0.9 * here.in_view);
  EXPECT_TRUE(here.Shows(o));
  // A circle 0.4 m off touches the painted one at two points or so.
  for (const Eigen::Vector2d& off : {Eigen::Vector2d(0.4, 0), Eigen::Vector2d(0, 0.4), Eigen::Vector2d(-0.3, 0.3)}) {
    const CircleEvidence e = At(kCentre + off);
    EXPECT_FALSE(e.Shows(o)) << off.transpose() << ": " << e.on_line << " of " << e.in_view;
  }
  // A circle tangent to the straight line (centre 0.75 m from it) is on it only near the tangent point.
  EXPECT_FALSE(At({2.0, -1.0}).Shows(o));
}

TEST_F(CircleEvidenceTest, NothingInViewIsNoEvidence) {
  const CircleEvidence behind = At({-3.0, 0.0});
  EXPECT_EQ(behind.in_view, 0);
  EXPECT_FALSE(behind.Shows(CircleEvidenceOptions{}));
}

TEST_F(CircleEvidenceTest, OptionsAreChecked) {
  CircleEvidenceOptions o;
  std::string why;
  EXPECT_TRUE(o.Check(&why));
  o.min_on_line = 1.5;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("min_on_line"), std::string::npos);
}

// DetectCircle with a check: the largest cluster of centre estimates is tried first; when the
// check rejects it, the next cluster is the circle.
TEST(CircleCandidatesTest, TheNextClusterWhenTheImageRejectsTheLargest) {
  auto chords = [](const Eigen::Vector2d& c, double from, double to) {
    std::vector<Segment2> out;
    for (double a = from; a + 20 <= to + 1e-9; a += 20) {
      const double a0 = a * M_PI / 180, a1 = (a + 20) * M_PI / 180;
      out.push_back({c + 0.75 * Eigen::Vector2d(std::cos(a0), std::sin(a0)), c + 0.75 * Eigen::Vector2d(std::cos(a1), std::sin(a1))});
    }
    return out;
  };
  const Eigen::Vector2d big(2, 0), small(-1, 3);
  std::vector<Segment2> segments = chords(big, 180, 340);  // eight chords: 28 points
  for (const Segment2& s : chords(small, 0, 100)) segments.push_back(s);  // five chords: 10 points
  const CircleFitOptions o;
  const auto plain = DetectCircle(segments, o);
  ASSERT_TRUE(plain);
  EXPECT_LT((plain->center - big).norm(), 0.05);
  int calls = 0;
  const auto checked = DetectCircle(segments, o, [&](const Eigen::Vector2d& c) {
    ++calls;
    return (c - big).norm() > 0.5;  // "the image shows no circle at the big one"
  });
  ASSERT_TRUE(checked);
  EXPECT_LT((checked->center - small).norm(), 0.05);
  EXPECT_EQ(calls, 2);
  // Rejecting every candidate: no circle, after at most max_candidates tries.
  calls = 0;
  EXPECT_FALSE(DetectCircle(segments, o, [&](const Eigen::Vector2d&) { ++calls; return false; }));
  EXPECT_LE(calls, o.max_candidates);
  EXPECT_GE(calls, 2);
}

}  // namespace
}  // namespace sv::vision

namespace sv::vision {
namespace {

// With the unmerged segments a near circle gives thousands of centre estimates; their cluster
// sizes are then ranked among a subsample (DetectCircle): the centre is still the circle's, and
// a second, smaller circle among them is still the next candidate.
TEST(CircleCandidatesTest, ThousandsOfEstimatesStillGiveTheCircle) {
  std::vector<Segment2> segments;
  const Eigen::Vector2d c(1.5, 0.5), other(-2, -2);
  for (int k = 0; k < 120; ++k) {  // 3 deg chords all round: 7140 pairs
    const double a0 = k * 3.0 * M_PI / 180, a1 = (k + 1) * 3.0 * M_PI / 180;
    segments.push_back({c + 0.75 * Eigen::Vector2d(std::cos(a0), std::sin(a0)), c + 0.75 * Eigen::Vector2d(std::cos(a1), std::sin(a1))});
  }
  for (int k = 0; k < 6; ++k) {
    const double a0 = k * 20.0 * M_PI / 180, a1 = (k + 1) * 20.0 * M_PI / 180;
    segments.push_back({other + 0.75 * Eigen::Vector2d(std::cos(a0), std::sin(a0)), other + 0.75 * Eigen::Vector2d(std::cos(a1), std::sin(a1))});
  }
  const auto fit = DetectCircle(segments, CircleFitOptions{});
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->center - c).norm(), 0.02);
  const auto next = DetectCircle(segments, CircleFitOptions{}, [&](const Eigen::Vector2d& x) { return (x - c).norm() > 0.5; });
  ASSERT_TRUE(next);
  EXPECT_LT((next->center - other).norm(), 0.02);
}

}  // namespace
}  // namespace sv::vision
