#include "vision/detectors/circle_evidence.h"

#include <random>

#include <gtest/gtest.h>

#include "tests/support/raycast_scene.h"
#include "vision/camera/camera.h"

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

}  // namespace
}  // namespace sv::vision
