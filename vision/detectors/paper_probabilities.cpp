#include "vision/detectors/paper_probabilities.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sv::vision {

double LineProbability(double length_m, double v_g, double v_e, double v_gm, double v_em) {
  if (!(length_m > 1.0) || v_gm <= 0 || v_em <= 0) return 0.0;
  const double g = std::clamp(v_g / v_gm, 0.0, 1.0), e = std::clamp(v_e / v_em, 0.0, 1.0);
  if (length_m >= 3.0) return g;
  return g * e * (length_m - 1.0) / 3.0;
}

double CircleProbability(const std::vector<double>& v_g, const std::vector<double>& v_e, double v_gm, double v_em,
                         double max_point_distance_m, double radius_m) {
  const size_t n = v_g.size();
  if (n == 0 || v_e.size() != n || v_gm <= 0 || v_em <= 0 || radius_m <= 0) return 0.0;
  const double g = std::accumulate(v_g.begin(), v_g.end(), 0.0) / (static_cast<double>(n) * v_gm);
  const double e = std::accumulate(v_e.begin(), v_e.end(), 0.0) / (static_cast<double>(n) * v_em);
  return std::clamp(g * e * max_point_distance_m / radius_m, 0.0, 1.0);
}

double GoalPostProbability(const std::vector<Eigen::Vector2d>& posts, double goal_width_m) {
  const size_t n = posts.size();
  if (n == 1) return 0.75;
  if (n == 2) return std::clamp(1.0 - std::abs(goal_width_m - (posts[0] - posts[1]).norm()) / 6.0, 0.0, 1.0);
  if (n == 3 || n == 4) return 1.0 - static_cast<double>(n) / 5.0;
  return 0.0;
}

}  // namespace sv::vision
