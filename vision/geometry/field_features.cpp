#include "vision/geometry/field_features.h"

#include <cmath>

namespace sv::vision {
namespace {

const char* KindName(FieldFeatureKind k) {
  switch (k) {
    case FieldFeatureKind::kCentreMark: return "centre mark";
    case FieldFeatureKind::kPenaltyMark: return "penalty mark";
    case FieldFeatureKind::kCorner: return "corner";
    case FieldFeatureKind::kGoalAreaCorner: return "goal area corner";
    case FieldFeatureKind::kGoalAreaT: return "goal area T";
    case FieldFeatureKind::kHalfwayT: return "halfway T";
    case FieldFeatureKind::kCircleCrossing: return "centre circle crossing";
    case FieldFeatureKind::kGoalPostBase: return "goal post";
  }
  return "?";
}

}  // namespace

std::string FieldFeature::name() const {
  std::string n = KindName(kind);
  if (end == FieldEnd::kOwn) n += " own";
  if (end == FieldEnd::kOpponent) n += " opponent";
  if (side == FieldSide::kLeft) n += " left";
  if (side == FieldSide::kRight) n += " right";
  return n;
}

std::vector<FieldFeature> FieldFeatures(const FieldDimensions& d) {
  const double hx = d.length_m / 2, hy = d.width_m / 2;
  const double gx = hx - d.goal_area_length_m, gy = d.goal_area_width_m / 2;
  const double px = hx - d.penalty_mark_distance_m, r = CentreCircleRadius(d), posts = d.goal_width_m / 2;
  using K = FieldFeatureKind;
  std::vector<FieldFeature> out;
  out.push_back({K::kCentreMark, FieldEnd::kNone, FieldSide::kNone, {0, 0}});
  for (const FieldSide side : {FieldSide::kLeft, FieldSide::kRight}) {
    const double s = side == FieldSide::kLeft ? 1.0 : -1.0;
    out.push_back({K::kCircleCrossing, FieldEnd::kNone, side, {0, s * r}});
    out.push_back({K::kHalfwayT, FieldEnd::kNone, side, {0, s * hy}});
  }
  for (const FieldEnd end : {FieldEnd::kOwn, FieldEnd::kOpponent}) {
    const double e = end == FieldEnd::kOwn ? -1.0 : 1.0;
    out.push_back({K::kPenaltyMark, end, FieldSide::kNone, {e * px, 0}});
    for (const FieldSide side : {FieldSide::kLeft, FieldSide::kRight}) {
      const double s = side == FieldSide::kLeft ? 1.0 : -1.0;
      out.push_back({K::kCorner, end, side, {e * hx, s * hy}});
      out.push_back({K::kGoalAreaCorner, end, side, {e * gx, s * gy}});
      out.push_back({K::kGoalAreaT, end, side, {e * hx, s * gy}});
      out.push_back({K::kGoalPostBase, end, side, {e * hx, s * posts}});
    }
  }
  return out;
}

std::optional<FieldFeature> SnapToFeature(const std::vector<FieldFeature>& features, const Eigen::Vector2d& point_m,
                                          double radius_m) {
  std::optional<FieldFeature> best;
  double best_d = radius_m;
  for (const FieldFeature& f : features) {
    const double dist = (f.position_m - point_m).norm();
    if (dist <= best_d) {
      best_d = dist;
      best = f;
    }
  }
  return best;
}

}  // namespace sv::vision
