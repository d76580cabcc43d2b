#pragma once
// The scorer behind `soccer-vision-cli evaluate`: the paper's Table II, computed. Reads a rendered
// recording (ground_truth.jsonl, labels/field/*.png, metadata.jsonl) and a detections file (one
// Detections object per line, matched to the truth by "frame"), scores every frame of the
// recording with ScoreFrame (frame_scorer.h) and sums the counts, overall and per lighting
// condition. A frame without a detection line is scored as a frame without detections, so an
// empty detection file scores 0 % everywhere. Rules and formulas: docs/evaluation.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "vision/core/result.h"
#include "vision/evaluation/evaluation_options.h"
#include "vision/evaluation/feature_score.h"
#include "vision/evaluation/frame_scorer.h"
#include "vision/percepts/detections.h"

namespace sv::vision {

// The canonical lighting conditions, in the order tables list them (other names follow, in the
// order they first appear; frames with no lighting are listed as "unspecified").
inline constexpr const char* kLightingOrder[] = {"normal", "poor", "natural", "dark"};

struct FrameEvaluation {
  int64_t index = 0;            // frame number in the recording
  std::string lighting;         // the condition it was rendered under
  bool has_detections = false;  // whether the detection file has a line for it
  FrameScore score;
};

struct EvaluationResult {
  FeatureScores overall;                                           // the sum over all frames
  std::vector<std::pair<std::string, FeatureScores>> by_lighting;  // per condition, kLightingOrder first
  std::vector<FrameEvaluation> frames;                             // every frame of the ground truth, in order
  int64_t detection_lines = 0;                                     // frames the detection file covers

  // The table of one lighting condition; nullptr when the recording has none of it.
  const FeatureScores* Lighting(const std::string& name) const;
};

// Called after each scored frame with (frames done, frames in total); return false to cancel
// (Evaluate then returns the error "evaluation cancelled").
using EvaluationProgress = std::function<bool(int64_t done, int64_t total)>;

// Errors (one line naming the input and the problem): the folder is missing or not a recording,
// it has no ground truth, a field mask is unreadable or of the wrong size, the detection file is
// missing or a line does not parse ("FILE:LINE: ..."), a line's frame is not a frame of the
// recording, appears twice, or names another frame file than the recording's.
// options must pass Check() (a contract: it throws otherwise).
Result<EvaluationResult> Evaluate(const std::filesystem::path& recording_folder,
                                  const std::filesystem::path& detections_file, const EvaluationOptions& options = {},
                                  const EvaluationProgress& progress = {});
// The same for detections in memory (one per frame, as `detect` writes them; a bad one is named
// "detections:N", N counting from 1); move them in to spare a copy.
Result<EvaluationResult> Evaluate(const std::filesystem::path& recording_folder, std::vector<Detections> detections,
                                  const EvaluationOptions& options = {}, const EvaluationProgress& progress = {});

// One parsed line of a detections file.
struct DetectionsLine {
  int line = 0;  // 1-based line number in the file
  Detections detections;
};

// Reads a detections file (docs/formats.md, "Detections"); blank lines are skipped. Errors name
// the file and the line ("det.jsonl:3: lines[0].a_m: expected [x, y]").
Result<std::vector<DetectionsLine>> ReadDetectionsJsonl(const std::filesystem::path& file);

}  // namespace sv::vision
