#include "vision/detectors/segment_merging.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "vision/core/error.h"

namespace sv::vision {
namespace {

Segment2 S(double ax, double ay, double bx, double by) { return {{ax, ay}, {bx, by}}; }

TEST(SegmentGeometryTest, TableThreeHelpers) {
  EXPECT_DOUBLE_EQ(MinDistance(S(0, 0, 1, 0), S(0, 1, 1, 1)), 1.0);
  EXPECT_DOUBLE_EQ(MinDistance(S(0, 0, 1, 0), S(2, 0, 3, 0)), 1.0);
  EXPECT_DOUBLE_EQ(MinDistance(S(0, -1, 0, 1), S(-1, 0, 1, 0)), 0.0);  // crossing
  EXPECT_NEAR(AngleDiffDeg(S(0, 0, 1, 0), S(0, 0, 1, 1)), 45.0, 1e-12);
  EXPECT_NEAR(AngleDiffDeg(S(0, 0, 1, 0), S(1, 0, 0, 0)), 0.0, 1e-12);  // direction does not matter
  EXPECT_NEAR(AngleDiffDeg(S(0, 0, 1, 0), S(0, 0, -1, 1)), 45.0, 1e-12);
  EXPECT_NEAR(DistanceToSegment({0.5, 2}, S(0, 0, 1, 0)), 2.0, 1e-12);
  EXPECT_NEAR(DistanceToSegment({3, 0}, S(0, 0, 1, 0)), 2.0, 1e-12);
  const auto c = Intersect(PerpendicularBisector(S(-1, 1, 1, 1)), PerpendicularBisector(S(1, -1, 1, 1)));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->x(), 0.0, 1e-12);
  EXPECT_NEAR(c->y(), 0.0, 1e-12);
  EXPECT_FALSE(Intersect(PerpendicularBisector(S(0, 0, 1, 0)), PerpendicularBisector(S(0, 1, 1, 1))).has_value());
  EXPECT_NEAR(MaxPointDistance({{0, 0}, {3, 4}, {1, 1}}), 5.0, 1e-12);
  EXPECT_EQ(MaxPointDistance({{1, 1}}), 0.0);
}

// For many points only the convex hull's vertices are compared: the same as every pair, for
// random clouds, points on a line, on a circle, and repeated points.
TEST(SegmentGeometryTest, MaxPointDistanceOfManyPointsIsEveryPairs) {
  auto brute = [](const std::vector<Eigen::Vector2d>& p) {
    double best = 0;
    for (size_t i = 0; i < p.size(); ++i)
      for (size_t j = i + 1; j < p.size(); ++j) best = std::max(best, (p[i] - p[j]).norm());
    return best;
  };
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 1);
  for (int n : {65, 100, 500, 2000}) {
    std::vector<Eigen::Vector2d> cloud, line, circle, repeated;
    for (int k = 0; k < n; ++k) {
      cloud.emplace_back(g(rng), 0.3 * g(rng));
      const double t = g(rng);
      line.emplace_back(1 + 2 * t, -3 + t);
      circle.emplace_back(std::cos(t), std::sin(t));
      repeated.emplace_back(k % 3, 0.5);
    }
    for (const auto* p : {&cloud, &line, &circle, &repeated}) EXPECT_DOUBLE_EQ(MaxPointDistance(*p), brute(*p)) << n;
  }
  EXPECT_EQ(MaxPointDistance(std::vector<Eigen::Vector2d>(100, Eigen::Vector2d(2, 2))), 0.0);
}

TEST(MergeTwoTest, CollinearOverlapSpansBoth) {
  const Segment2 q = MergeTwo(S(0, 0, 2, 0), S(1, 0, 3, 0));
  EXPECT_NEAR(std::min(q.a.x(), q.b.x()), 0.0, 1e-12);
  EXPECT_NEAR(std::max(q.a.x(), q.b.x()), 3.0, 1e-12);
  EXPECT_NEAR(q.a.y(), 0.0, 1e-12);
  EXPECT_NEAR(q.Length(), 3.0, 1e-12);
}

TEST(MergeTwoTest, ParallelOffsetLiesAtTheLengthWeightedMidpointWithTheLongerSlope) {
  // X: length 3 at y = 0; Y: about 1 long at y ~ 0.11, slightly tilted.
  const Segment2 x = S(0, 0, 3, 0), y = S(1, 0.1, 2, 0.12);
  const double r = x.Length() / (x.Length() + y.Length());
  const double expected_y = r * 0.0 + (1 - r) * 0.11;
  const Segment2 q = MergeTwo(x, y);
  EXPECT_NEAR(q.a.y(), expected_y, 1e-12);  // slope of the longer segment: horizontal
  EXPECT_NEAR(q.b.y(), expected_y, 1e-12);
  EXPECT_NEAR(q.Length(), 3.0, 1e-12);
  // Symmetric in its arguments.
  const Segment2 q2 = MergeTwo(y, x);
  EXPECT_NEAR(std::min(q2.a.x(), q2.b.x()), 0.0, 1e-12);
  EXPECT_NEAR(q2.a.y(), expected_y, 1e-12);
}

TEST(MergeAllTest, RespectsTheThresholdsOfTheAlgorithm) {
  const MergeOptions o;  // 0.25 m, 15 deg
  EXPECT_EQ(MergeAll({S(0, 0, 1, 0), S(1.24, 0, 2, 0)}, o).size(), 1u);  // gap 0.24 m
  EXPECT_EQ(MergeAll({S(0, 0, 1, 0), S(1.26, 0, 2, 0)}, o).size(), 2u);  // gap 0.26 m
  const double a14 = 14.0 * M_PI / 180, a16 = 16.0 * M_PI / 180;
  EXPECT_EQ(MergeAll({S(0, 0, 1, 0), S(0.5, 0, 0.5 + std::cos(a14), std::sin(a14))}, o).size(), 1u);
  EXPECT_EQ(MergeAll({S(0, 0, 1, 0), S(0.5, 0, 0.5 + std::cos(a16), std::sin(a16))}, o).size(), 2u);
  EXPECT_TRUE(MergeAll({}, o).empty());
}

// Fragments of three well-separated field lines with noise, as the line detector produces them.
std::vector<Segment2> Fragments(std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Segment2> out;
  const Segment2 lines[] = {S(0, 0, 4, 0), S(0, 1.5, 4, 1.5), S(5, -2, 5, 2)};
  for (const Segment2& l : lines)
    for (double t = 0; t < 0.95; t += 0.1) {
      const Eigen::Vector2d a = l.a + t * (l.b - l.a), b = l.a + (t + 0.12) * (l.b - l.a);
      out.push_back({a + Eigen::Vector2d(noise(rng), noise(rng)), b + Eigen::Vector2d(noise(rng), noise(rng))});
      // The other border of the painted line, 5 cm away.
      const Eigen::Vector2d n = Eigen::Vector2d(-(l.b - l.a).y(), (l.b - l.a).x()).normalized() * 0.05;
      out.push_back({a + n, b + n});
    }
  return out;
}

TEST(MergeAllTest, ReachesAFixedPoint) {
  std::mt19937 rng(4);
  const auto merged = MergeAll(Fragments(rng), MergeOptions{});
  const auto again = MergeAll(merged, MergeOptions{});
  ASSERT_EQ(again.size(), merged.size());
  for (size_t i = 0; i < merged.size(); ++i) {
    EXPECT_LT((again[i].a - merged[i].a).norm(), 1e-12);
    EXPECT_LT((again[i].b - merged[i].b).norm(), 1e-12);
  }
  EXPECT_EQ(merged.size(), 3u);
}

// The extent of the merged segments along each true line: [min, max] of their projections.
std::vector<std::pair<double, double>> Extents(const std::vector<Segment2>& merged) {
  const Segment2 lines[] = {S(0, 0, 4, 0), S(0, 1.5, 4, 1.5), S(5, -2, 5, 2)};
  std::vector<std::pair<double, double>> out;
  for (const Segment2& l : lines) {
    double lo = 1e9, hi = -1e9;
    for (const Segment2& m : merged) {
      if (DistanceToInfiniteLine(m.Midpoint(), l) > 0.2 || AngleDiffDeg(m, l) > 15) continue;
      for (const Eigen::Vector2d& e : {m.a, m.b}) {
        lo = std::min(lo, ProjectOnto(e, l));
        hi = std::max(hi, ProjectOnto(e, l));
      }
    }
    out.emplace_back(lo, hi);
  }
  return out;
}

TEST(MergeAllTest, CoverageDoesNotDependOnTheOrder) {
  std::mt19937 rng(9);
  std::vector<Segment2> input = Fragments(rng);
  std::vector<Eigen::Vector2d> samples;
  for (const Segment2& s : input)
    for (double t = 0; t <= 1.0; t += 0.25) samples.push_back(s.a + t * (s.b - s.a));
  const auto reference = Extents(MergeAll(input, MergeOptions{}));
  for (int trial = 0; trial < 30; ++trial) {
    std::shuffle(input.begin(), input.end(), rng);
    std::vector<std::vector<int>> sources;
    const auto merged = MergeAll(input, MergeOptions{}, &sources);
    EXPECT_EQ(merged.size(), 3u) << "trial " << trial;
    // The same stretch of every line is covered, whatever the order ...
    const auto extents = Extents(merged);
    for (size_t i = 0; i < extents.size(); ++i) {
      EXPECT_NEAR(extents[i].first, reference[i].first, 0.03) << "trial " << trial << " line " << i;
      EXPECT_NEAR(extents[i].second, reference[i].second, 0.03) << "trial " << trial << " line " << i;
    }
    // ... every input point stays within the evaluator's 0.15 m of a merged line (Algorithm 2
    // keeps one fragment's slope, so a noisy fragment's tilt carries along the whole line) ...
    for (const auto& p : samples) {
      double best = 1e9;
      for (const auto& m : merged) best = std::min(best, DistanceToSegment(p, m));
      EXPECT_LT(best, 0.15) << "trial " << trial;
    }
    // ... and every input went into exactly one output.
    std::vector<int> all;
    for (const auto& s : sources) all.insert(all.end(), s.begin(), s.end());
    std::sort(all.begin(), all.end());
    ASSERT_EQ(all.size(), input.size());
    for (size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i], static_cast<int>(i));
  }
}

TEST(MergeAllTest, BadOptionsAreAContractViolation) {
  MergeOptions o;
  o.max_angle_deg = 0;
  EXPECT_THROW(MergeAll({S(0, 0, 1, 0)}, o), ContractError);
}

}  // namespace
}  // namespace sv::vision
