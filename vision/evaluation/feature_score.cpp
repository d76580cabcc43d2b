#include "vision/evaluation/feature_score.h"

#include "vision/core/error.h"

namespace sv::vision {

const char* FeatureKey(Feature feature) {
  switch (feature) {
    case Feature::kFieldBoundary:
      return "field_boundary";
    case Feature::kBall:
      return "ball";
    case Feature::kFieldLines:
      return "field_lines";
    case Feature::kCentreCircle:
      return "centre_circle";
    case Feature::kGoalPosts:
      return "goal_posts";
    case Feature::kRobots:
      return "robots";
  }
  ThrowContractError(__FILE__, __LINE__, "unknown Feature value");
}

const char* FeatureTitle(Feature feature) {
  switch (feature) {
    case Feature::kFieldBoundary:
      return "Field boundary";
    case Feature::kBall:
      return "Ball";
    case Feature::kFieldLines:
      return "Field lines";
    case Feature::kCentreCircle:
      return "Centre circle";
    case Feature::kGoalPosts:
      return "Goal posts";
    case Feature::kRobots:
      return "Other robots";
  }
  ThrowContractError(__FILE__, __LINE__, "unknown Feature value");
}

FeatureScore& FeatureScore::operator+=(const FeatureScore& o) {
  instances += o.instances;
  found += o.found;
  false_positives += o.false_positives;
  frames += o.frames;
  detections += o.detections;
  return *this;
}

FeatureScores& FeatureScores::operator+=(const FeatureScores& o) {
  for (size_t i = 0; i < by_feature.size(); ++i) by_feature[i] += o.by_feature[i];
  return *this;
}

}  // namespace sv::vision
