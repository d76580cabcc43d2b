#pragma once
// The ball model: what the ball stage learned from samples (calibration/ball_training.h) and reads
// at run time: the HOG layout of its window, the boosted cascade over those features, and the
// ball's colour histograms with the largest distance a candidate may have from them. One OpenCV
// FileStorage YAML file (docs/formats.md, "Ball model"):
//
//   format: soccer-vision-ball-model      version: 1
//   hog:    {window_px, cell_px, block_px, block_stride_px, bins, context}
//   colour: {h_bins, s_bins, v_bins, disc_fraction, max_distance, prototypes: [{h, s, v}, ...]}
//   stages: [{threshold, positive_median, stumps: [feature, threshold, left, right, ...]}, ...]
//   description: free text (how it was trained)
//
// A model ships in resources/models/ (ball_cascade.yaml, the default of every pipeline) and the
// GUI hands freshly trained ones to the pipeline as objects (PipelineConfig::ball_model).
#include <filesystem>
#include <memory>
#include <string>

#include "vision/core/result.h"
#include "vision/learning/boosted_cascade.h"
#include "vision/learning/colour_histograms.h"
#include "vision/learning/hog_layout.h"

namespace sv::vision {

inline constexpr const char* kBallModelFormat = "soccer-vision-ball-model";
inline constexpr int kBallModelVersion = 1;

struct BallModel {
  HogLayout layout;
  BoostedCascade cascade;
  BallColourModel colour;
  std::string description;
  // Consistent: the layout checks, every stump reads a feature of the layout, thresholds finite,
  // the colour histograms (if any) have the bins' lengths.
  bool Check(std::string* why = nullptr) const;
};

// Errors name the file and what is wrong ("m.yaml: not a ball model (format is ...)", "m.yaml:
// stages[2].stumps: feature 400 outside the 324 HOG features", "m.yaml: not valid YAML: ...").
Result<BallModel> ReadBallModel(const std::filesystem::path& path);
Result<BallModel> ParseBallModel(const std::string& text, const std::string& name);
std::string FormatBallModel(const BallModel& model);
Status WriteBallModel(const std::filesystem::path& path, const BallModel& model);  // atomic

// resources/models/ball_cascade.yaml (vision/core/resources.h).
std::filesystem::path DefaultBallModelPath();
// The shipped model, read once (thread-safe); the error names the file when it cannot be read.
Result<std::shared_ptr<const BallModel>> DefaultBallModel();

}  // namespace sv::vision
