// The geometric primitives of the scorer: IoU of a polygon with a mask, greedy nearest matching,
// coverage of a true segment by a detected one, interval unions, the on-markings share.
#include "vision/evaluation/matching.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vision/core/error.h"

namespace sv {
namespace {

using Eigen::Vector2d;

TEST(MatchingTest, PolygonMaskIoUCountsPixels) {
  cv::Mat mask = cv::Mat::zeros(100, 100, CV_8UC1);
  mask.rowRange(50, 100).setTo(255);
  EXPECT_DOUBLE_EQ(vision::PolygonMaskIoU({{0, 50}, {99, 50}, {99, 99}, {0, 99}}, mask), 1.0);
  EXPECT_DOUBLE_EQ(vision::PolygonMaskIoU({{0, 75}, {99, 75}, {99, 99}, {0, 99}}, mask), 25.0 / 50.0);
  EXPECT_DOUBLE_EQ(vision::PolygonMaskIoU({{0, 0}, {99, 0}, {99, 24}, {0, 24}}, mask), 0.0);
  // Half the image, the left half: overlap 50 x 50, union 50 x 100 + 50 x 50.
  EXPECT_NEAR(vision::PolygonMaskIoU({{0, 0}, {49, 0}, {49, 99}, {0, 99}}, mask), 2500.0 / 7500.0, 1e-12);
  // Vertices far outside the image are fine (clipped by the raster).
  EXPECT_DOUBLE_EQ(vision::PolygonMaskIoU({{-1e9, 50}, {1e9, 50}, {1e9, 1e9}, {-1e9, 1e9}}, mask), 1.0);
  EXPECT_DOUBLE_EQ(vision::PolygonMaskIoU({{0, 50}, {99, 50}}, mask), 0.0);
  EXPECT_DOUBLE_EQ(vision::PolygonMaskIoU({}, cv::Mat::zeros(10, 10, CV_8UC1)), 0.0);
  EXPECT_THROW(vision::PolygonMaskIoU({}, cv::Mat()), vision::ContractError);
}

TEST(MatchingTest, MatchNearestIsGreedyOneToOne) {
  // Two truths 1 apart, tolerance 1; detection 0 between them, detection 1 right on truth 1.
  const auto m = vision::MatchNearest({{0.5, 0}, {1.0, 0}, {5, 5}}, {{0, 0}, {1, 0}}, {1.0, 1.0});
  EXPECT_EQ(m.truth_of_detection, (std::vector<int>{0, 1, -1}));
  EXPECT_EQ(m.near_any_truth, (std::vector<bool>{true, true, false}));
  // A duplicate stays unmatched but is near a truth.
  const auto dup = vision::MatchNearest({{0.1, 0}, {0.2, 0}}, {{0, 0}}, {0.5});
  EXPECT_EQ(dup.truth_of_detection, (std::vector<int>{0, -1}));
  EXPECT_EQ(dup.near_any_truth, (std::vector<bool>{true, true}));
  // Exactly at the tolerance matches.
  EXPECT_EQ(vision::MatchNearest({{0.3, 0}}, {{0, 0}}, {0.3}).truth_of_detection[0], 0);
  EXPECT_THROW(vision::MatchNearest({}, {{0, 0}}, {}), vision::ContractError);
}

TEST(MatchingTest, SegmentAngleIsUndirected) {
  EXPECT_NEAR(vision::SegmentAngleRad({0, 0}, {1, 0}, {1, 0}, {0, 0}), 0.0, 1e-12);
  EXPECT_NEAR(vision::SegmentAngleRad({0, 0}, {1, 0}, {0, 0}, {1, 1}), M_PI / 4, 1e-12);
  EXPECT_NEAR(vision::SegmentAngleRad({0, 0}, {1, 0}, {0, 0}, {-1, 1}), M_PI / 4, 1e-12);
  EXPECT_NEAR(vision::SegmentAngleRad({0, 0}, {0, 0}, {0, 0}, {1, 1}), M_PI / 2, 1e-12);
}

TEST(MatchingTest, CoveredIntervalProjectsTheNearPartAndClips) {
  const double deg = M_PI / 180;
  // Parallel, 0.1 m off, longer than the truth on both sides: the whole truth.
  auto c = vision::CoveredInterval({0, 0}, {2, 0}, {-1, 0.1}, {3, 0.1}, 0.15, 10 * deg);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->lo, 0.0, 1e-12);
  EXPECT_NEAR(c->hi, 2.0, 1e-12);
  // Reversed direction, partial.
  c = vision::CoveredInterval({0, 0}, {2, 0}, {1.5, -0.05}, {0.5, -0.05}, 0.15, 10 * deg);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->lo, 0.5, 1e-12);
  EXPECT_NEAR(c->hi, 1.5, 1e-12);
  // Tilted: crosses the line at x = 1, leaves the 0.15 m band at |x - 1| = 0.15 / tan(5 deg).
  const double t = std::tan(5 * deg);
  c = vision::CoveredInterval({-5, 0}, {5, 0}, {-3, -4 * t}, {5, 4 * t}, 0.15, 10 * deg);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->lo, 5 + 1 - 0.15 / t, 1e-9);
  EXPECT_NEAR(c->hi, 5 + 1 + 0.15 / t, 1e-9);
  EXPECT_FALSE(vision::CoveredInterval({0, 0}, {2, 0}, {0, 0.16}, {2, 0.16}, 0.15, 10 * deg));
  EXPECT_FALSE(vision::CoveredInterval({0, 0}, {2, 0}, {0, 0}, {2, 2 * std::tan(10.01 * deg)}, 0.15, 10 * deg));
  EXPECT_FALSE(vision::CoveredInterval({0, 0}, {2, 0}, {3, 0}, {4, 0}, 0.15, 10 * deg));  // beyond the end
  EXPECT_FALSE(vision::CoveredInterval({0, 0}, {2, 0}, {1, 0}, {1, 0}, 0.15, 10 * deg));  // zero length
}

TEST(MatchingTest, UnionLengthMergesOverlaps) {
  EXPECT_DOUBLE_EQ(vision::UnionLength({}), 0.0);
  EXPECT_DOUBLE_EQ(vision::UnionLength({{0, 1}, {0.5, 1.5}, {2, 3}}), 2.5);
  EXPECT_DOUBLE_EQ(vision::UnionLength({{2, 3}, {0, 1}, {1, 2}}), 3.0);
  EXPECT_DOUBLE_EQ(vision::UnionLength({{0, 3}, {1, 2}}), 3.0);
}

TEST(MatchingTest, OnMarkingsShareCountsLinesCircleAndMarks) {
  vision::TrueLineMarkings m;
  m.straight_lines.push_back({{0, 0}, {4, 0}, "line"});
  const double deg = M_PI / 180;
  EXPECT_DOUBLE_EQ(vision::OnMarkingsShare({1, 0.1}, {3, 0.1}, m, 0.15, 10 * deg, 0.15), 1.0);
  EXPECT_DOUBLE_EQ(vision::OnMarkingsShare({1, 0.2}, {3, 0.2}, m, 0.15, 10 * deg, 0.15), 0.0);
  EXPECT_NEAR(vision::OnMarkingsShare({3, 0}, {5, 0}, m, 0.15, 10 * deg, 0.15), 1.15 / 2, 0.005);
  EXPECT_DOUBLE_EQ(vision::OnMarkingsShare({2, -0.5}, {2, 0.5}, m, 0.15, 10 * deg, 0.15),
                   0.0);  // crosses, wrong direction
  m.circle_center_m = Vector2d(0, 5);
  m.circle_radius_m = 1;
  EXPECT_DOUBLE_EQ(vision::OnMarkingsShare({-0.1, 6}, {0.1, 6}, m, 0.15, 10 * deg, 0.15), 1.0);
  m.marks.push_back({{10, -0.05}, {10, 0.05}, "mark"});
  EXPECT_DOUBLE_EQ(vision::OnMarkingsShare({9.9, 0.1}, {10.1, 0.1}, m, 0.15, 10 * deg, 0.15), 1.0);
  EXPECT_DOUBLE_EQ(vision::OnMarkingsShare({9.9, 0.1}, {10.1, 0.1}, m, 0.15, 10 * deg, 0.0), 0.0);
}

}  // namespace
}  // namespace sv
