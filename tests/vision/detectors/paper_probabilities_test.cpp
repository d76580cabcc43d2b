#include "vision/detectors/paper_probabilities.h"

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

TEST(LineProbabilityTest, EquationOneAtItsCaseBoundaries) {
  // L <= 1: zero, whatever the counts.
  EXPECT_EQ(LineProbability(1.0, 20, 20, 20, 20), 0.0);
  EXPECT_EQ(LineProbability(0.5, 20, 20, 20, 20), 0.0);
  // 1 < L < 3: V_G/V_GM * V_E/V_EM * (L-1)/3.
  EXPECT_NEAR(LineProbability(1.0 + 1e-9, 20, 20, 20, 20), 0.0, 1e-9);
  EXPECT_NEAR(LineProbability(2.0, 10, 15, 20, 20), 0.5 * 0.75 / 3.0, 1e-12);
  EXPECT_NEAR(LineProbability(3.0 - 1e-9, 20, 20, 20, 20), 2.0 / 3.0, 1e-9);
  // L >= 3: V_G/V_GM only (the edge count no longer matters).
  EXPECT_NEAR(LineProbability(3.0, 10, 0, 20, 20), 0.5, 1e-12);
  EXPECT_NEAR(LineProbability(7.5, 20, 3, 20, 20), 1.0, 1e-12);
  // There is a jump at L = 3 (2/3 of full just below, full at 3): the paper's equation as written.
  EXPECT_LT(LineProbability(2.999, 20, 20, 20, 20), LineProbability(3.0, 20, 20, 20, 20));
}

TEST(CircleProbabilityTest, EquationTwo) {
  // Two segments, mean V_G 15/20, mean V_E 10/20, spread 0.375 of 0.75.
  EXPECT_NEAR(CircleProbability({20, 10}, {12, 8}, 20, 20, 0.375), 0.75 * 0.5 * 0.5, 1e-12);
  EXPECT_NEAR(CircleProbability({20}, {20}, 20, 20, 0.0), 0.0, 1e-12);
  EXPECT_EQ(CircleProbability({}, {}, 20, 20, 0.3), 0.0);
  EXPECT_LE(CircleProbability({20}, {20}, 20, 20, 5.0), 1.0);  // clamped
}

TEST(GoalPostProbabilityTest, EquationThreeForEachCount) {
  const double d = 2.6;
  EXPECT_EQ(GoalPostProbability({}, d), 0.0);
  EXPECT_EQ(GoalPostProbability({{1, 0}}, d), 0.75);
  EXPECT_NEAR(GoalPostProbability({{3, 1.3}, {3, -1.3}}, d), 1.0, 1e-12);           // exactly the goal width
  EXPECT_NEAR(GoalPostProbability({{3, 1.3}, {3, -0.7}}, d), 1.0 - 0.6 / 6.0, 1e-12);  // 0.6 m off
  EXPECT_NEAR(GoalPostProbability({{3, 4}, {3, -4}}, d), 1.0 - 5.4 / 6.0, 1e-12);
  EXPECT_EQ(GoalPostProbability({{3, 10}, {3, -10}}, d), 0.0);  // clamped at 0
  EXPECT_NEAR(GoalPostProbability({{1, 0}, {2, 0}, {3, 0}}, d), 1.0 - 3.0 / 5.0, 1e-12);
  EXPECT_NEAR(GoalPostProbability({{1, 0}, {2, 0}, {3, 0}, {4, 0}}, d), 1.0 - 4.0 / 5.0, 1e-12);
  EXPECT_EQ(GoalPostProbability({{1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}, d), 0.0);
}

}  // namespace
}  // namespace sv::vision
