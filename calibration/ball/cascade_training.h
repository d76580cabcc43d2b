#pragma once
// Training a cascade of boosted stumps (vision/learning/boosted_cascade.h) on feature vectors, one
// cv::ml::Boost per stage. OpenCV 4 has neither opencv_traincascade nor HOG cascades any more, so
// this is the Viola-Jones procedure written out:
//
//  - a stage is trained (gentle AdaBoost, depth-1 trees) on the positives and on the negatives that
//    every earlier stage let through (bootstrapping: later stages see only what is hard);
//  - it keeps the fewest of its weak classifiers whose sum, with the threshold that passes
//    min_hit_rate of its positives, lets at most max_false_alarm_rate of its negatives through
//    (AdaBoost is sequential, so the first k stumps of one run are what a run of k would give);
//  - stages are added until the weak classifiers of all stages reach weak_classifiers (the paper:
//    20 in all), max_stages, or fewer than min_negatives negatives are left.
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/ml.hpp>

#include "vision/learning/boosted_cascade.h"

namespace sv::calibration {

struct CascadeTrainingOptions {
  int weak_classifiers = 20;          // over all stages (the paper: 20); [1, 1000]
  int max_stages = 10;                // [1, 100]
  double min_hit_rate = 0.995;        // per stage, of its training positives; (0, 1]
  // Per stage, of its training negatives; (0, 1]. With the paper's 20 stumps in all, a few strong
  // stages do better than Viola-Jones' many stages of 0.5: chosen on a paper-size set of seeds
  // 1004-1006 (docs/results.md, "Ball").
  double max_false_alarm_rate = 0.2;
  int min_negatives = 10;             // fewer negatives left: no more stages; [1, 1e6]
  bool Check(std::string* why = nullptr) const;
};

// What one stage did on its own training data.
struct StageReport {
  int weak = 0;                  // stumps in the stage
  int positives = 0, negatives = 0;  // its training samples (negatives: those the earlier stages let through)
  double hit_rate = 0.0;         // share of its positives it passes
  double false_alarm_rate = 0.0; // share of its negatives it passes
};

struct CascadeTrainingResult {
  vision::BoostedCascade cascade;
  std::vector<StageReport> stages;
  bool cancelled = false;
};

// Called after each stage with (fraction of the weak-classifier budget used, "stage 2: ...").
using CascadeProgress = std::function<void(double fraction, const std::string& message)>;

// The trees of a trained cv::ml::Boost of depth-1 trees as stumps, in training order: their votes
// sum to the Boost's RAW_OUTPUT prediction (positive: the class with the larger label). A tree that
// could not split is a constant vote; a deeper tree is a contract violation.
std::vector<vision::Stump> StumpsOf(const cv::ml::Boost& boost);

// `positives`, `negatives`: CV_32F, one sample per row, the same number of columns (>= 1). Both
// need rows (a contract violation otherwise). `cancelled` (when set) is polled between stages.
CascadeTrainingResult TrainBoostedCascade(const cv::Mat& positives, const cv::Mat& negatives, const CascadeTrainingOptions& options,
                                          const CascadeProgress& progress = {}, const std::function<bool()>& cancelled = {});

}  // namespace sv::calibration
