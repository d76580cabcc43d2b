// The camera robot's own body (vision::MakeOwnBody, drawn by Renderer::Render): its visible parts
// lie inside the pipeline's default body-mask box; it appears when the head pitches down and not
// when the head is level; the default body mask (vision::BodyMask) covers it in the image for many
// head angles and over a rendered sequence; it is no other robot in the truth but hides the field
// behind it; it casts shadows; and a mask fitted to it leaves other robots' feet alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "tests/support/synth_view.h"
#include "vision/core/error.h"
#include "vision/detectors/body_mask.h"
#include "vision/synth/synth_sequence.h"

namespace sv {
namespace {

using vision::FieldPose;
using vision::Scene;

Scene Field() { return vision::MakeFieldScene(vision::FieldDimensions{}); }

vision::RobotLook Stride(double stride_m) {
  vision::RobotLook look;
  look.stride_m = stride_m;
  return look;
}

// Pixels showing the own body, and how many of them the mask covers.
struct Coverage {
  int pixels = 0, covered = 0;
  double Fraction() const { return pixels > 0 ? static_cast<double>(covered) / pixels : 1.0; }
};
Coverage OwnBodyCoverage(const cv::Mat& ids, const cv::Mat& mask) {
  Coverage c;
  for (int v = 0; v < ids.rows; ++v)
    for (int u = 0; u < ids.cols; ++u)
      if (vision::IsOwnBodyId(ids.at<uint16_t>(v, u))) {
        ++c.pixels;
        c.covered += mask.at<uint8_t>(v, u) != 0;
      }
  return c;
}

int CountId(const cv::Mat& ids, uint16_t id) {
  int n = 0;
  for (int v = 0; v < ids.rows; ++v)
    for (int u = 0; u < ids.cols; ++u) n += ids.at<uint16_t>(v, u) == id;
  return n;
}
int OwnBodyPixels(const cv::Mat& ids) {
  return CountId(ids, vision::kIdOwnFootLeft) + CountId(ids, vision::kIdOwnFootRight) +
         CountId(ids, vision::kIdOwnLegs);
}

// Ego-frame bounds of the own body's visible parts (box corners).
void VisibleBounds(const vision::OwnBody& body, const FieldPose& pose, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = Eigen::Vector3d::Constant(1e9);
  hi = Eigen::Vector3d::Constant(-1e9);
  const Eigen::Isometry3d ego_from_field = pose.FieldFromEgo3d().inverse();
  for (const vision::Primitive& p : body.primitives) {
    if (!p.visible) continue;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c((k & 1) ? p.half_size.x() : -p.half_size.x(),
                              (k & 2) ? p.half_size.y() : -p.half_size.y(),
                              (k & 4) ? p.half_size.z() : -p.half_size.z());
      const Eigen::Vector3d e = ego_from_field * (p.field_from_local * c);
      lo = lo.cwiseMin(e);
      hi = hi.cwiseMax(e);
    }
  }
}

TEST(SynthOwnBodyTest, VisiblePartsLieInsideTheDefaultBodyMaskBox) {
  const vision::BodyMaskOptions box;
  const FieldPose pose{1.2, -0.7, 2.1};
  for (const double stride : {-0.06, -0.03, 0.0, 0.03, 0.06}) {
    const vision::OwnBody body = vision::MakeOwnBody(pose, Stride(stride));
    Eigen::Vector3d lo, hi;
    VisibleBounds(body, pose, lo, hi);
    constexpr double kMargin = 0.01 - 1e-9;  // the default box is fitted with 1 cm to spare (and dilated 6 px)
    EXPECT_GE(lo.x(), box.min_m.x() + kMargin) << stride;
    EXPECT_GE(lo.y(), box.min_m.y() + kMargin) << stride;
    EXPECT_NEAR(lo.z(), 0.0, 1e-9) << "the feet stand on the ground";
    EXPECT_LE(hi.x(), box.max_m.x() - kMargin) << stride;
    EXPECT_LE(hi.y(), box.max_m.y() - kMargin) << stride;
    EXPECT_LE(hi.z(), box.max_m.z() - kMargin) << stride;
    int visible = 0, shadow_only = 0;
    for (const vision::Primitive& p : body.primitives) {
      EXPECT_TRUE(vision::IsOwnBodyId(p.id));
      EXPECT_TRUE(p.casts_shadow);
      (p.visible ? visible : shadow_only)++;
    }
    EXPECT_EQ(visible, 7) << "2 feet, 2 shanks, 2 thighs, the hip";
    EXPECT_GT(shadow_only, 0) << "torso, arms and head cast shadows";
    EXPECT_EQ(body.contact_shadows.size(), 2u);
    // The left foot is ahead by the stride.
    const Eigen::Vector3d left = pose.FieldFromEgo3d().inverse() * body.field_from_foot[0].translation();
    const Eigen::Vector3d right = pose.FieldFromEgo3d().inverse() * body.field_from_foot[1].translation();
    EXPECT_NEAR(left.x() - right.x(), stride, 1e-9);
    EXPECT_GT(left.y(), 0.0);
    EXPECT_LT(right.y(), 0.0);
  }
  EXPECT_THROW(vision::MakeOwnBody(pose, Stride(0.07)), vision::ContractError);
  for (const uint16_t id :
       {vision::kIdNone, vision::kIdCarpet, vision::kIdFloor, vision::kIdWall, vision::kFirstObjectId})
    EXPECT_FALSE(vision::IsOwnBodyId(id)) << id;
}

TEST(SynthOwnBodyTest, FeetAppearWithTheHeadDownAndNotWithTheHeadLevel) {
  const FieldPose pose{-1.0, 0.5, 0.4};
  for (const double pitch : {0.9, 1.0}) {
    const test::SynthView v = test::RenderView(Field(), pose, 0.0, pitch);
    EXPECT_GT(CountId(v.out.object_ids, vision::kIdOwnFootLeft), 500) << pitch;
    EXPECT_GT(CountId(v.out.object_ids, vision::kIdOwnFootRight), 500) << pitch;
    EXPECT_GT(CountId(v.out.object_ids, vision::kIdOwnLegs), 2000) << pitch;
    // Where the projection says: the top of each foot near its toe.
    for (size_t f = 0; f < 2; ++f) {
      const Eigen::Vector3d toe_top = v.Ego(v.own_body.field_from_foot[f] * Eigen::Vector3d(0.08, 0.0, 0.02));
      const auto px = v.projection().EgoToPixel(toe_top);
      ASSERT_TRUE(px && v.projection().camera().model().InImage(*px)) << pitch << " foot " << f;
      EXPECT_EQ(
          v.out.object_ids.at<uint16_t>(static_cast<int>(std::lround(px->y())), static_cast<int>(std::lround(px->x()))),
          f == 0 ? vision::kIdOwnFootLeft : vision::kIdOwnFootRight)
          << pitch << " foot " << f;
    }
    // The feet are black, like other robots' feet.
    const cv::Mat ids = v.out.object_ids;
    double sum = 0;
    int n = 0;
    for (int r = 0; r < ids.rows; ++r)
      for (int c = 0; c < ids.cols; ++c)
        if (ids.at<uint16_t>(r, c) == vision::kIdOwnFootLeft) {
          const cv::Vec3b b = v.out.bgr.at<cv::Vec3b>(r, c);
          sum += std::max({b[0], b[1], b[2]});
          ++n;
        }
    ASSERT_GT(n, 0);
    EXPECT_LT(sum / n, 60.0) << "mean V of the left foot";
  }
  for (const double pitch : {0.0, 0.1, 0.5})
    for (const double yaw : {-1.2, -0.6, 0.0, 0.6, 1.2}) {
      const test::SynthView v = test::RenderView(Field(), pose, yaw, pitch);
      EXPECT_EQ(OwnBodyPixels(v.out.object_ids), 0) << "pitch " << pitch << " yaw " << yaw;
    }
}

TEST(SynthOwnBodyTest, DefaultBodyMaskCoversTheOwnBody) {
  const FieldPose pose{0.8, -1.1, -2.5};
  int views = 0;
  Coverage total;
  for (const double pitch : {0.75, 0.85, 0.95, 1.0})
    for (const double yaw : {-1.2, -0.6, 0.0, 0.3, 1.2})
      for (const double stride : {-0.05, 0.05}) {
        const test::SynthView v = test::RenderView(Field(), pose, yaw, pitch, test::CleanLighting(), Stride(stride));
        const Coverage c =
            OwnBodyCoverage(v.out.object_ids, vision::BodyMask(v.projection(), vision::BodyMaskOptions{}));
        if (c.pixels == 0) continue;
        ++views;
        total.pixels += c.pixels;
        total.covered += c.covered;
        EXPECT_GE(c.Fraction(), 0.99) << "pitch " << pitch << " yaw " << yaw << " stride " << stride << ": " << c.pixels
                                      << " px";
      }
  EXPECT_GE(views, 36) << "the own body is in most of these views";
  EXPECT_GE(total.Fraction(), 0.99);
}

TEST(SynthOwnBodyTest, DefaultBodyMaskCoversTheOwnBodyOverARenderedSequence) {
  // Walking and standing segments, torso sway, head sweeps: each frame's mask from its own
  // T_ego_camera, as the pipeline computes it.
  vision::SynthSequenceOptions o;
  o.frames = 600;
  o.seed = 2;
  o.lightings = {vision::Lighting::kNatural};
  vision::SynthSequence seq(o);
  const vision::Renderer& renderer = test::SharedRenderer();
  int frames = 0;
  for (int64_t i = 0; i < o.frames && frames < 10; i += 7) {
    const vision::SynthFrameSpec s = seq.Frame(i);
    if (s.kinematics.head_pitch_rad < 0.75) continue;
    const vision::RenderOutput out = renderer.Render(*s.scene, s.field_from_camera, s.illumination, s.own_body);
    const vision::Projection projection(renderer.camera(), s.ego_from_camera);
    const Coverage c = OwnBodyCoverage(out.object_ids, vision::BodyMask(projection, vision::BodyMaskOptions{}));
    if (c.pixels == 0) continue;
    ++frames;
    EXPECT_GE(c.Fraction(), 0.99) << "frame " << i << ": " << c.pixels << " px";
  }
  EXPECT_GE(frames, 5) << "frames showing the own body";
}

TEST(SynthOwnBodyTest, IsNoOtherRobotButHidesTheFieldBehindIt) {
  // Standing on the halfway line (ego x = 0, along y), looking down at it: the line runs under
  // both feet and the hip.
  Scene scene = Field();
  vision::AddRobot(scene, {2.0, 0.3, 2.5});
  const FieldPose pose{0.0, 0.0, 0.0};
  const test::SynthView with = test::RenderView(scene, pose, 0.0, 1.0);
  ASSERT_GT(OwnBodyPixels(with.out.object_ids), 2000);
  EXPECT_EQ(with.truth.robots.size(), 1u) << "only the other robot";
  const vision::RenderOutput without =
      test::SharedRenderer().Render(with.scene, with.field_from_camera, test::CleanLighting());
  const vision::FrameTruth bare = vision::BuildFrameTruth(with.scene, with.projection(), pose, without);
  EXPECT_EQ(OwnBodyPixels(without.object_ids), 0);
  // The field mask ignores what stands on the carpet, the own body too.
  EXPECT_EQ(cv::norm(with.out.field_mask, without.field_mask, cv::NORM_INF), 0.0);
  auto spans_the_feet = [](const vision::FrameTruth& t) {
    for (const vision::TruthLine& l : t.lines)
      if (l.name == "halfway line" && std::min(l.a_m.y(), l.b_m.y()) < -0.1 && std::max(l.a_m.y(), l.b_m.y()) > 0.1)
        return true;
    return false;
  };
  EXPECT_TRUE(spans_the_feet(bare)) << "without the body the line is seen in one piece";
  EXPECT_FALSE(spans_the_feet(with.truth)) << "the own feet and hip hide the line under them";
  int pieces = 0;
  for (const vision::TruthLine& l : with.truth.lines) pieces += l.name == "halfway line";
  EXPECT_GE(pieces, 2) << "seen on both sides of the robot";
}

TEST(SynthOwnBodyTest, CastsShadowsOfTheWholeRobot) {
  // Light from behind the robot: the shadow falls ahead of it, into view.
  vision::Illumination il = test::CleanLighting();
  il.directional_shadows = true;
  il.directional = 0.8f;
  il.to_light = Eigen::Vector3f(-0.6f, 0.2f, 0.8f).normalized();
  il.contact_shadow = 0.0f;
  const FieldPose pose{-2.0, 1.0, 0.0};
  const test::SynthView v = test::RenderView(Field(), pose, 0.0, 0.9, il);
  vision::OwnBody legs = v.own_body;
  std::erase_if(legs.primitives, [](const vision::Primitive& p) { return !p.visible; });
  const vision::RenderOutput none = test::SharedRenderer().Render(v.scene, v.field_from_camera, il);
  const vision::RenderOutput legs_only = test::SharedRenderer().Render(v.scene, v.field_from_camera, il, legs);
  auto darkened = [&](const vision::RenderOutput& a) {
    int n = 0;
    for (int r = 0; r < 480; ++r)
      for (int c = 0; c < 640; ++c) {
        if (a.object_ids.at<uint16_t>(r, c) != vision::kIdCarpet ||
            none.object_ids.at<uint16_t>(r, c) != vision::kIdCarpet)
          continue;
        const cv::Vec3b p = a.bgr.at<cv::Vec3b>(r, c), q = none.bgr.at<cv::Vec3b>(r, c);
        n += q[1] - p[1] > 20;
      }
    return n;
  };
  const int by_legs = darkened(legs_only), by_all = darkened(v.out);
  EXPECT_GT(by_legs, 1000);
  EXPECT_GT(by_all, by_legs + 1000) << "torso, arms and head add to the shadow";
  EXPECT_EQ(cv::norm(legs_only.object_ids, v.out.object_ids, cv::NORM_INF), 0.0) << "the shadow casters are not seen";
}

// How many pixels of other robots' feet a body mask covers, over robots at distance_m from the
// camera robot at several bearings and orientations, the head turned towards them and pitched down.
int OtherFeetInMask(double distance_m, const vision::BodyMaskOptions& mask_options) {
  int worst = 0;
  for (const double bearing : {0.0, 0.5, 1.0})
    for (const double robot_yaw : {0.0, 0.8, M_PI / 2, M_PI})
      for (const double pitch : {0.75, 1.0}) {
        Scene scene = Field();
        vision::AddRobot(scene, {distance_m * std::cos(bearing), distance_m * std::sin(bearing), robot_yaw});
        const test::SynthView v = test::RenderView(std::move(scene), FieldPose{0.0, 0.0, 0.0}, bearing, pitch);
        const cv::Mat mask = vision::BodyMask(v.projection(), mask_options);
        const vision::SceneRobot& r = v.scene.robots.at(0);
        int feet = 0, in = 0;
        for (int row = 0; row < 480; ++row)
          for (int col = 0; col < 640; ++col) {
            const uint16_t id = v.out.object_ids.at<uint16_t>(row, col);
            if (id != r.foot_ids[0] && id != r.foot_ids[1]) continue;
            ++feet;
            in += mask.at<uint8_t>(row, col) != 0;
          }
        EXPECT_GT(feet, 500) << "the other robot's feet are in view";
        worst = std::max(worst, in);
      }
  return worst;
}

TEST(SynthOwnBodyTest, OtherRobotsFeetAreOutsideABodyMaskFittedToTheOwnBody) {
  // A body-mask box 1 cm around the own body's visible parts (default dilation) covers all of it
  // and no foot of a robot 0.65 m away or farther: the own body is compact.
  const FieldPose pose{0.0, 0.0, 0.0};
  vision::BodyMaskOptions fitted;
  Eigen::Vector3d lo, hi, lo2, hi2;
  VisibleBounds(vision::MakeOwnBody(pose, Stride(0.05)), pose, lo, hi);
  VisibleBounds(vision::MakeOwnBody(pose, Stride(-0.05)), pose, lo2, hi2);
  fitted.min_m = lo.cwiseMin(lo2) - Eigen::Vector3d(0.01, 0.01, 0.0);
  fitted.max_m = hi.cwiseMax(hi2) + Eigen::Vector3d::Constant(0.01);
  for (const double pitch : {0.75, 0.9, 1.0})
    for (const double yaw : {-1.2, 0.0, 0.6}) {
      const test::SynthView v = test::RenderView(Field(), pose, yaw, pitch);
      EXPECT_GE(OwnBodyCoverage(v.out.object_ids, vision::BodyMask(v.projection(), fitted)).Fraction(), 0.99)
          << pitch << " " << yaw;
    }
  EXPECT_EQ(OtherFeetInMask(0.65, fitted), 0);
  EXPECT_EQ(OtherFeetInMask(0.8, fitted), 0);
}

// The pipeline's default body mask: fitted to the body (x [-0.12, 0.16], |y| <= 0.13, z <= 0.51),
// its image keeps clear of another robot's feet 0.65 m away even with the head turned towards them
// (at 0.6 m it touches a dozen of their pixels: the 6 px dilation).
TEST(SynthOwnBodyTest, OtherRobotsFeetAtSixtyFiveCentimetresAreOutsideTheDefaultBodyMask) {
  EXPECT_EQ(OtherFeetInMask(0.65, vision::BodyMaskOptions{}), 0);
  EXPECT_LT(OtherFeetInMask(0.6, vision::BodyMaskOptions{}), 50);
}

}  // namespace
}  // namespace sv
