#pragma once
// A cascade of boosted decision stumps (Viola and Jones' attentional cascade with AdaBoost stages,
// here over HOG features as in the paper): each stage sums its weak classifiers' votes and passes
// a sample on when the sum reaches the stage's threshold; a sample that passes every stage is
// accepted. Early stages are short and let most negatives go, so a rejection usually costs only a
// few stumps. Trained by calibration/cascade_training.h (cv::ml::Boost per stage); this is the
// runtime, with no OpenCV ml dependency.
#include <cstddef>
#include <vector>

namespace sv::vision {

// One weak classifier: a depth-1 tree on one feature.
struct Stump {
  int feature = 0;        // index into the feature vector
  float threshold = 0.f;  // x[feature] <= threshold: left, else right
  float left = 0.f, right = 0.f;
  float Vote(const float* x) const { return x[feature] <= threshold ? left : right; }
};

struct CascadeStage {
  std::vector<Stump> stumps;
  float threshold = 0.f;        // the sum of the votes must reach this to pass
  // The median sum over the training positives (> threshold): where the probability reaches 1.
  float positive_median = 1.f;
  double Sum(const float* x) const;
};

struct CascadeVerdict {
  bool accepted = false;
  int stages_passed = 0;
  // In [0, 1]: over the stages evaluated, the smallest of 0.5 + 0.5 (sum - threshold) /
  // (positive_median - threshold), clamped: 0.5 at a stage's threshold, 1 at (or beyond) the
  // positives' median there. At least 0.5 when accepted, below 0.5 when rejected.
  double probability = 0.0;
};

class BoostedCascade {
 public:
  std::vector<CascadeStage> stages;

  // `x` holds at least FeatureSpan() values. An empty cascade accepts everything (probability 1).
  CascadeVerdict Classify(const float* x) const;
  int WeakCount() const;
  // One more than the largest feature index a stump reads (0 for none).
  int FeatureSpan() const;
};

}  // namespace sv::vision
