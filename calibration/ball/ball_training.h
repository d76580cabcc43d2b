#pragma once
// Training the ball model (vision/detectors/ball_model.h) from a sample set: the HOG cascade
// (cascade_training.h) on the crops' windows, and the ball's colour histograms (prototypes: the means
// of clusters of the positives' histograms) with the largest distance a ball may have from the
// nearest (a quantile of the positives' own distances). A fraction of the set is held out, by original (an original positive and its
// nine augmented versions stay on one side), and the trained cascade is scored on it.
//
// The paper trained 20 weak classifiers on about 400 positives (4000 with the augmented ones) and
// 700 negatives in about 10 hours; this takes seconds (one cv::ml::Boost per stage on 324 HOG
// features), so the GUI can train on the samples just collected.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "calibration/ball/cascade_training.h"
#include "calibration/ball/sample_set.h"
#include "vision/detectors/ball_model.h"

namespace sv::calibration {

struct BallTrainingOptions {
  vision::HogLayout layout;            // the window and HOG layout (its context at most SampleSet::kCropContext)
  CascadeTrainingOptions cascade;      // stages, weak classifiers, hit and false-alarm rates
  vision::HistogramBins colour_bins;   // the colour histograms' bins
  double colour_disc_fraction = 0.9;   // histograms over this fraction of the ball's radius; (0, 1]
  int colour_prototypes = 6;           // clusters of the positives' histograms (BallColourModel); [1, 64]
  // The largest colour distance accepted: this quantile of the training positives' distances to
  // their mean histograms, plus colour_margin. (0, 1]; [0, 1]
  double colour_quantile = 0.98;
  double colour_margin = 0.02;
  // The cascade trains on the negatives that pass the colour check (what it sees at run time).
  bool negatives_pass_colour = true;
  // Beyond the paper: the training negatives get the positives' ten versions too (rotated and
  // mirrored: still no ball), ten times as many negatives for the stages to bootstrap from.
  bool augment_negatives = true;
  double test_fraction = 0.2;          // held out for test_tpr / test_fpr, by original; [0, 0.9]
  uint64_t seed = 1;                   // of the held-out draw
  bool Check(std::string* why = nullptr) const;
};

struct BallTrainingResult {
  enum class Status { kTrained, kCancelled, kFailed };
  Status status = Status::kFailed;
  std::string message;                            // why it failed (names the set); empty when trained
  std::shared_ptr<const vision::BallModel> model; // the trained model (kTrained only)
  std::vector<StageReport> stages;                // per stage: weak classifiers, hit and false-alarm rates
  int positives = 0, negatives = 0;               // samples trained on (augmented positives included)
  int test_positives = 0, test_negatives = 0;     // held out
  int cascade_negatives = 0;                      // of `negatives`, those the cascade trained on
  // The held-out samples through the model as the ball stage applies it (the colour check, then
  // the cascade; 0 when none held out), and through the cascade alone.
  double test_tpr = 0.0, test_fpr = 0.0;
  double test_tpr_cascade = 0.0, test_fpr_cascade = 0.0;
  double seconds = 0.0;                           // wall time of the whole call
};

// (fraction done in [0, 1], what it is doing). Called on the calling thread.
using TrainingProgress = std::function<void(double fraction, const std::string& message)>;

// Needs positives and negatives in the set (else kFailed, saying so). `cancelled`, when set and
// true, stops the training at the next check (features, each stage) with kCancelled.
BallTrainingResult TrainBallCascade(const SampleSet& set, const BallTrainingOptions& options, const TrainingProgress& progress = {},
                                    const std::function<bool()>& cancelled = {});

}  // namespace sv::calibration
