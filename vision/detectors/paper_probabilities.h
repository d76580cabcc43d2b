#pragma once
// The paper's detection probabilities, equations (1)-(3).
#include <vector>

#include <Eigen/Core>

namespace sv::vision {

// Eq. (1): a field line of length L (m) with check counts V_G, V_E out of their maxima V_GM, V_EM:
//   V_G/V_GM * V_E/V_EM * (L-1)/3   if 1 < L < 3
//   V_G/V_GM                         if L >= 3
//   0                                if L <= 1
double LineProbability(double length_m, double v_g, double v_e, double v_gm, double v_em);

// Eq. (2): a centre circle from n segments with check counts V_Gi, V_Ei, and the spread of the
// estimated centres P (MaxPtDistance(P), m); the 0.75 is the circle radius.
//   (sum V_Gi / (n V_GM)) * (sum V_Ei / (n V_EM)) * MaxPtDistance(P) / 0.75
// Clamped to [0, 1] (Algorithm 1 already requires MaxPtDistance(P) < 0.75).
double CircleProbability(const std::vector<double>& v_g, const std::vector<double>& v_e, double v_gm, double v_em,
                         double max_point_distance_m, double radius_m = 0.75);

// Eq. (3): n detected goal posts at ego positions X_i, goal width D (m):
//   3/4                          if n = 1
//   1 - |D - |X1 - X2|| / 6      if n = 2
//   1 - n/5                      if 3 <= n <= 4
//   0                            if n >= 5 (and n = 0)
// Clamped to [0, 1].
double GoalPostProbability(const std::vector<Eigen::Vector2d>& posts_m, double goal_width_m);

}  // namespace sv::vision
