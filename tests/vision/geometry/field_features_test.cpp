// The field's named points (field_features.h) and the robot's preset places (pose_presets.h): each
// feature lies where its name says, on the painted lines it names; snapping finds the nearest one
// within the radius and nothing beyond it; each preset stands where it says and looks at what it says.
#include "vision/geometry/field_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "vision/geometry/pose_presets.h"

namespace sv::vision {
namespace {

// Distance from p to the nearest painted straight line's centre line.
double ToLines(const FieldDimensions& d, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const FieldSegment& s : FieldLines(d)) {
    const Eigen::Vector2d ab = s.b - s.a;
    const double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (s.a + t * ab - p).norm());
  }
  return best;
}

// How many straight lines pass through p (within 1 mm).
int LinesThrough(const FieldDimensions& d, const Eigen::Vector2d& p) {
  int n = 0;
  for (const FieldSegment& s : FieldLines(d)) {
    const Eigen::Vector2d ab = s.b - s.a;
    const double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    n += (s.a + t * ab - p).norm() < 1e-3;
  }
  return n;
}

TEST(FieldFeaturesTest, EveryFeatureIsWhereItsNameSays) {
  FieldDimensions d;
  d.length_m = 10.0;  // not the default, so nothing is hard-wired to KidSize
  d.width_m = 7.0;
  const std::vector<FieldFeature> features = FieldFeatures(d);
  EXPECT_EQ(features.size(), 23u);  // 1 centre mark, 2 circle crossings, 2 halfway T, 2 x (penalty mark + 4 x 4)
  std::set<std::string> names;
  for (const FieldFeature& f : features) {
    EXPECT_TRUE(names.insert(f.name()).second) << "duplicate name " << f.name();
    const Eigen::Vector2d p = f.position_m;
    // Own end is x < 0, left is y > 0.
    if (f.end == FieldEnd::kOwn) {
      EXPECT_LT(p.x(), 0) << f.name();
    }
    if (f.end == FieldEnd::kOpponent) {
      EXPECT_GT(p.x(), 0) << f.name();
    }
    if (f.side == FieldSide::kLeft) {
      EXPECT_GT(p.y(), 0) << f.name();
    }
    if (f.side == FieldSide::kRight) {
      EXPECT_LT(p.y(), 0) << f.name();
    }
    switch (f.kind) {
      case FieldFeatureKind::kCentreMark: EXPECT_EQ(p, Eigen::Vector2d(0, 0)); break;
      case FieldFeatureKind::kPenaltyMark:
        EXPECT_NEAR(std::abs(p.x()), d.length_m / 2 - d.penalty_mark_distance_m, 1e-12);
        EXPECT_EQ(p.y(), 0.0);
        break;
      case FieldFeatureKind::kCorner:
      case FieldFeatureKind::kGoalAreaT:
      case FieldFeatureKind::kHalfwayT:
      case FieldFeatureKind::kGoalAreaCorner:
        EXPECT_EQ(LinesThrough(d, p), 2) << f.name() << ": where two painted lines meet";
        break;
      case FieldFeatureKind::kCircleCrossing:
        EXPECT_NEAR(p.norm(), CentreCircleRadius(d), 1e-12);
        EXPECT_LT(ToLines(d, p), 1e-12) << "on the halfway line";
        EXPECT_EQ(p.x(), 0.0);
        break;
      case FieldFeatureKind::kGoalPostBase:
        EXPECT_NEAR(std::abs(p.y()), d.goal_width_m / 2, 1e-12);
        EXPECT_NEAR(std::abs(p.x()), d.length_m / 2, 1e-12) << "on the goal line";
        break;
    }
  }
  EXPECT_TRUE(names.count("corner opponent left"));
  EXPECT_TRUE(names.count("penalty mark own"));
  EXPECT_TRUE(names.count("centre circle crossing right"));
}

TEST(FieldFeaturesTest, SnappingTakesTheNearestFeatureWithinTheRadius) {
  const FieldDimensions d;
  const auto features = FieldFeatures(d);
  const double px = d.length_m / 2 - d.penalty_mark_distance_m;
  auto snapped = SnapToFeature(features, {px + 0.1, -0.05}, 0.3);
  ASSERT_TRUE(snapped.has_value());
  EXPECT_EQ(snapped->name(), "penalty mark opponent");
  EXPECT_FALSE(SnapToFeature(features, {px + 0.35, 0.0}, 0.3).has_value()) << "beyond the radius";
  // Between the goal post base (y = 1.3) and the goal area T (y = 2.5) on the goal line: the nearer one.
  snapped = SnapToFeature(features, {d.length_m / 2, 1.8}, 1.0);
  ASSERT_TRUE(snapped.has_value());
  EXPECT_EQ(snapped->name(), "goal post opponent left");
  snapped = SnapToFeature(features, {d.length_m / 2, 2.0}, 1.0);
  ASSERT_TRUE(snapped.has_value());
  EXPECT_EQ(snapped->name(), "goal area T opponent left");
  EXPECT_FALSE(SnapToFeature({}, {0, 0}, 1.0).has_value());
}

TEST(PosePresetsTest, EachPresetStandsAndLooksWhereItSays) {
  const FieldDimensions d;
  auto ahead = [](const FieldPose& pose, const Eigen::Vector2d& field_point) {
    return pose.FieldFromEgo().inverse() * field_point;  // in ego: x ahead, y left
  };
  const Eigen::Vector2d opponent_goal(d.length_m / 2, 0), own_goal(-d.length_m / 2, 0), centre(0, 0);
  const auto presets = AllPosePresets();
  ASSERT_EQ(presets.size(), static_cast<size_t>(kPosePresetCount));
  for (const PosePreset p : presets) {
    const FieldPose pose = PresetPose(p, d);
    Eigen::Vector2d target = centre;
    switch (p) {
      case PosePreset::kCentreFacingOpponentGoal:
      case PosePreset::kPenaltyMarkFacingGoal: target = opponent_goal; break;
      case PosePreset::kCentreFacingOwnGoal:
      case PosePreset::kOwnPenaltyMarkFacingGoal: target = own_goal; break;
      default: break;
    }
    const Eigen::Vector2d in_ego = ahead(pose, target);
    EXPECT_GT(in_ego.x(), 0.5) << ToString(p) << ": the target is ahead";
    EXPECT_NEAR(in_ego.y(), 0.0, 1e-9) << ToString(p) << ": straight ahead";
  }
  // Where they stand.
  EXPECT_NEAR(PresetPose(PosePreset::kPenaltyMarkFacingGoal, d).x_m, d.length_m / 2 - d.penalty_mark_distance_m, 1e-12);
  EXPECT_NEAR(PresetPose(PosePreset::kRightTouchLineFacingCentre, d).y_m, -d.width_m / 2, 1e-12);
  EXPECT_NEAR(PresetPose(PosePreset::kLeftTouchLineFacingCentre, d).y_m, d.width_m / 2, 1e-12);
}

}  // namespace
}  // namespace sv::vision
