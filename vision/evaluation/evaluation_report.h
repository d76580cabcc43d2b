#pragma once
// How an EvaluationResult is shown: the JSON object of `evaluate --json` and the text tables in
// the layout of the paper's Table II. Formatting only; printing is the caller's (app/) choice.
#include <string>

#include "vision/core/json.h"
#include "vision/evaluation/evaluator.h"

namespace sv::vision {

// {"features": {KEY: SCORE, ...}, "by_lighting": {"normal": {KEY: SCORE, ...}, ...},
//  "frames_evaluated": n, "detection_lines": n}, KEY in FeatureKey order, SCORE =
// {"success_rate": 0..1, "false_positives": n, "frames": n, "instances": n, "found": n,
//  "detections": n}.
Json EvaluationToJson(const EvaluationResult& result);
Json FeatureScoresToJson(const FeatureScores& scores);

// The overall table, then one per lighting condition, each:
//   Feature          Success rate  False positives   Frames   Found / instances
//   Field boundary        93.0 %                 0     1482         1378 / 1482
std::string FormatEvaluationTables(const EvaluationResult& result);
std::string FormatFeatureTable(const FeatureScores& scores);

}  // namespace sv::vision
