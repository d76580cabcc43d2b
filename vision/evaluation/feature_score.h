#pragma once
// The counts behind one row of the paper's Table II (success rate, false positives, frames) for the
// six features the pipeline detects, and the table of all six. Counts add up over frames, so a
// recording's table is the sum of its frames' tables (docs/evaluation.md).
#include <array>
#include <cstddef>
#include <cstdint>

namespace sv::vision {

// The rows of Table II, in the paper's order.
enum class Feature { kFieldBoundary, kBall, kFieldLines, kCentreCircle, kGoalPosts, kRobots };
inline constexpr int kFeatureCount = 6;
inline constexpr std::array<Feature, kFeatureCount> kAllFeatures = {Feature::kFieldBoundary, Feature::kBall,
                                                                    Feature::kFieldLines,    Feature::kCentreCircle,
                                                                    Feature::kGoalPosts,     Feature::kRobots};

// JSON key: "field_boundary", "ball", "field_lines", "centre_circle", "goal_posts", "robots".
const char* FeatureKey(Feature feature);
// Row title as in Table II: "Field boundary", "Ball", "Field lines", "Centre circle", "Goal posts",
// "Other robots".
const char* FeatureTitle(Feature feature);

struct FeatureScore {
  int64_t instances = 0;        // true instances expected observable (Table I); field boundary: 1 per frame
  int64_t found = 0;            // of those, the ones a detection satisfied
  int64_t false_positives = 0;  // detections that match nothing true (docs/evaluation.md, per feature)
  int64_t frames = 0;           // frames with at least one observable instance
  int64_t detections = 0;       // detections scored; field boundary: frames with found = true

  // found / instances, 0..1; 0 when no instance was observable (then frames is 0 too).
  double SuccessRate() const {
    return instances > 0 ? static_cast<double>(found) / static_cast<double>(instances) : 0.0;
  }
  FeatureScore& operator+=(const FeatureScore& o);
  bool operator==(const FeatureScore&) const = default;
};

// One score per feature, indexed by Feature.
struct FeatureScores {
  std::array<FeatureScore, kFeatureCount> by_feature{};

  FeatureScore& operator[](Feature f) { return by_feature[static_cast<std::size_t>(f)]; }
  const FeatureScore& operator[](Feature f) const { return by_feature[static_cast<std::size_t>(f)]; }
  FeatureScores& operator+=(const FeatureScores& o);
  bool operator==(const FeatureScores&) const = default;
};

}  // namespace sv::vision
