#include "vision/detectors/circle_detection.h"

#include <random>

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

// Chords of the centre circle (radius 0.75 around c) over an arc, as Hough would find them.
std::vector<Segment2> Chords(const Eigen::Vector2d& c, double from_deg, double to_deg, double chord_deg, double radius = 0.75) {
  std::vector<Segment2> out;
  for (double a = from_deg; a + chord_deg <= to_deg + 1e-9; a += chord_deg) {
    const double a0 = a * M_PI / 180, a1 = (a + chord_deg) * M_PI / 180;
    out.push_back({c + radius * Eigen::Vector2d(std::cos(a0), std::sin(a0)), c + radius * Eigen::Vector2d(std::cos(a1), std::sin(a1))});
  }
  return out;
}

TEST(CircleDetectionTest, FindsTheCentreFromAThirdOfTheCircle) {
  const Eigen::Vector2d c(2.3, -0.4);
  const auto fit = DetectCircle(Chords(c, 180, 300, 20), CircleFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT((fit->center - c).norm(), 0.02);
  EXPECT_GE(fit->points.size(), 5u);
  EXPECT_LT(fit->spread_m, 0.75);
  EXPECT_EQ(fit->segments.size(), 6u);
}

// Algorithm 1 exactly as the paper gives it.
CircleFitOptions Paper() {
  CircleFitOptions o;
  o.chord_tolerance = false;
  o.cluster = false;
  o.all_pairs_agree = false;
  return o;
}

TEST(CircleDetectionTest, NeedsFivePointsAndASmallSpread) {
  const Eigen::Vector2d c(1, 1);
  const CircleFitOptions paper = Paper();
  // Three chords give three pairs: |P| = 3 < 5.
  EXPECT_FALSE(DetectCircle(Chords(c, 0, 60, 20), paper).has_value());
  // Four chords give six pairs.
  EXPECT_TRUE(DetectCircle(Chords(c, 0, 80, 20), paper).has_value());
  CircleFitOptions o = paper;
  o.min_points = 7;
  EXPECT_FALSE(DetectCircle(Chords(c, 0, 80, 20), o).has_value());
  // Two circles 1 m apart: the centres spread over more than 0.75 m.
  auto two = Chords(c, 0, 100, 20);
  const auto other = Chords(c + Eigen::Vector2d(1.0, 0), 0, 100, 20);
  two.insert(two.end(), other.begin(), other.end());
  EXPECT_FALSE(DetectCircle(two, paper).has_value());
  // Clustering keeps the larger of the two groups instead.
  auto unequal = Chords(c, 0, 140, 20);
  unequal.insert(unequal.end(), other.begin(), other.end() - 1);
  const auto fit = DetectCircle(unequal, CircleFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT((fit->center - c).norm(), 0.05);
}

TEST(CircleDetectionTest, AFewWrongPairsDoNotVetoAClusteredCircle) {
  const Eigen::Vector2d c(2.0, 0.5);
  auto segments = Chords(c, 100, 260, 20);
  // Segments of a line crossing near the circle give centre estimates far from it.
  segments.push_back({{2.0 - 0.75, -1.2}, {2.0 - 0.75, -0.9}});
  segments.push_back({{1.0, 1.55}, {1.3, 1.6}});
  const auto paper = DetectCircle(segments, Paper());
  const auto ours = DetectCircle(segments, CircleFitOptions{});
  ASSERT_TRUE(ours.has_value());
  EXPECT_LT((ours->center - c).norm(), 0.05);
  // Algorithm 1 as written either rejects it or agrees; it never does better.
  if (paper) {
    EXPECT_LT((paper->center - c).norm(), 0.05);
  }
}

TEST(CircleDetectionTest, LongMergedChordsVoteWithTheChordTolerance) {
  // Five 60-degree chords (0.75 m long): each lies sqrt(0.75^2 - 0.375^2) = 0.65 m from the centre,
  // 0.10 m closer than the radius.
  const auto chords = Chords({0, 0}, 0, 300, 60);
  CircleFitOptions strict = Paper();
  strict.radius_tolerance_m = 0.08;
  EXPECT_FALSE(DetectCircle(chords, strict).has_value());
  strict.chord_tolerance = true;
  const auto fit = DetectCircle(chords, strict);
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(fit->center.norm(), 0.02);
}

TEST(CircleDetectionTest, StraightLinesAndWrongRadiiAreNoCircle) {
  for (const CircleFitOptions& o : {Paper(), CircleFitOptions{}}) {
    std::vector<Segment2> straight;
    for (int i = 0; i < 8; ++i) straight.push_back({{0.3 * i, 0}, {0.3 * i + 0.25, 0.0}});
    EXPECT_FALSE(DetectCircle(straight, o).has_value());
    // A circle of radius 1.2 m is not the centre circle.
    EXPECT_FALSE(DetectCircle(Chords({0, 0}, 0, 180, 20, 1.2), o).has_value());
  }
  // The tolerance (Algorithm 1): a radius 0.1 m off is found with 0.12 m, 0.15 m off is not.
  EXPECT_TRUE(DetectCircle(Chords({0, 0}, 0, 180, 20, 0.85), Paper()).has_value());
  EXPECT_FALSE(DetectCircle(Chords({0, 0}, 0, 180, 20, 0.9), Paper()).has_value());
}

TEST(CircleDetectionTest, NoisyChordsStillGiveTheCentre) {
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0, 0.015);
  auto chords = Chords({0.5, 2.0}, 90, 250, 16);
  for (auto& s : chords) {
    s.a += Eigen::Vector2d(noise(rng), noise(rng));
    s.b += Eigen::Vector2d(noise(rng), noise(rng));
  }
  const auto fit = DetectCircle(chords, CircleFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT((fit->center - Eigen::Vector2d(0.5, 2.0)).norm(), 0.1);
}

TEST(CircleDetectionTest, ThreeArcsWhoseEveryPairAgreesAreACircle) {
  // Three chords of a third of the circle give three points: below Algorithm 1's five, but every
  // pair agrees.
  const Eigen::Vector2d c(1.5, -2.0);
  const auto three = Chords(c, 200, 320, 40);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_FALSE(DetectCircle(three, Paper()).has_value());
  const auto ours = DetectCircle(three, CircleFitOptions{});
  ASSERT_TRUE(ours.has_value());
  EXPECT_LT((ours->center - c).norm(), 0.05);
  EXPECT_EQ(ours->points.size(), 3u);
  // Two chords are never enough, and a third that disagrees (a straight line's piece) spoils it.
  EXPECT_FALSE(DetectCircle({three[0], three[1]}, CircleFitOptions{}).has_value());
  auto spoiled = std::vector<Segment2>{three[0], three[1], {{c.x() + 0.2, c.y() + 0.9}, {c.x() + 0.6, c.y() + 0.95}}};
  EXPECT_FALSE(DetectCircle(spoiled, CircleFitOptions{}).has_value());
}

// DetectCircle with a check: the largest cluster of centre estimates is tried first; when the
// check rejects it, the next cluster is the circle.
TEST(CircleCandidatesTest, TheNextClusterWhenTheImageRejectsTheLargest) {
  const Eigen::Vector2d big(2, 0), small(-1, 3);
  std::vector<Segment2> segments = Chords(big, 180, 340, 20);             // eight chords: 28 points
  for (const Segment2& s : Chords(small, 0, 100, 20)) segments.push_back(s);  // five chords: 10 points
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

// With the unmerged segments a near circle gives thousands of centre estimates; their cluster
// sizes are then ranked among a subsample (DetectCircle): the centre is still the circle's, and
// a second, smaller circle among them is still the next candidate.
TEST(CircleCandidatesTest, ThousandsOfEstimatesStillGiveTheCircle) {
  const Eigen::Vector2d c(1.5, 0.5), other(-2, -2);
  std::vector<Segment2> segments = Chords(c, 0, 360, 3);  // 3 deg chords all round: 7140 pairs
  for (const Segment2& s : Chords(other, 0, 120, 20)) segments.push_back(s);
  const auto fit = DetectCircle(segments, CircleFitOptions{});
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->center - c).norm(), 0.02);
  const auto next = DetectCircle(segments, CircleFitOptions{}, [&](const Eigen::Vector2d& x) { return (x - c).norm() > 0.5; });
  ASSERT_TRUE(next);
  EXPECT_LT((next->center - other).norm(), 0.02);
}

// A frame of noise gives thousands of short segments, and pairing them all took over a second:
// only the longest max_segments are paired. The circle's chords, longer than the noise, are
// among them, and the fit's segment indices are those of the input.
TEST(CircleDetectionTest, OnlyTheLongestSegmentsArePairedWhenThereAreTooMany) {
  const Eigen::Vector2d c(1.0, -0.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> where(-4, 4), turn(0, 2 * M_PI);
  std::vector<Segment2> segments;
  for (int k = 0; k < 2000; ++k) {  // short random segments (0.05 m) all over, the chords among them
    const Eigen::Vector2d a(where(rng), where(rng));
    const double t = turn(rng);
    segments.push_back({a, a + 0.05 * Eigen::Vector2d(std::cos(t), std::sin(t))});
    if (k % 200 == 0)
      for (const Segment2& chord : Chords(c, 36.0 * (k / 200), 36.0 * (k / 200) + 30, 15)) segments.push_back(chord);
  }
  CircleFitOptions o;
  o.max_segments = 40;
  const auto fit = DetectCircle(segments, o);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->center - c).norm(), 0.02);
  for (int i : fit->segments) EXPECT_GT(segments[static_cast<size_t>(i)].Length(), 0.1) << i;  // chords only
  EXPECT_EQ(fit->segments.size(), 20u);
  // The bound is a key like the others.
  o.max_segments = 2;
  EXPECT_FALSE(o.Check());
}

}  // namespace
}  // namespace sv::vision
