#include "vision/evaluation/evaluation_report.h"

#include <cstdio>

namespace sv::vision {
namespace {

std::string Frames(int64_t n) { return std::to_string(n) + (n == 1 ? " frame" : " frames"); }

}  // namespace

Json FeatureScoresToJson(const FeatureScores& scores) {
  Json out = Json::MakeObject();
  for (const Feature f : kAllFeatures) {
    const FeatureScore& s = scores[f];
    Json o = Json::MakeObject();
    o.Set("success_rate", s.SuccessRate());
    o.Set("false_positives", s.false_positives);
    o.Set("frames", s.frames);
    o.Set("instances", s.instances);
    o.Set("found", s.found);
    o.Set("detections", s.detections);
    out.Set(FeatureKey(f), o);
  }
  return out;
}

Json EvaluationToJson(const EvaluationResult& result) {
  Json out = Json::MakeObject();
  out.Set("features", FeatureScoresToJson(result.overall));
  Json by = Json::MakeObject();
  for (const auto& [lighting, scores] : result.by_lighting) by.Set(lighting, FeatureScoresToJson(scores));
  out.Set("by_lighting", by);
  out.Set("frames_evaluated", result.frames.size());
  out.Set("detection_lines", result.detection_lines);
  return out;
}

std::string FormatFeatureTable(const FeatureScores& scores) {
  std::string out = "Feature          Success rate  False positives   Frames   Found / instances\n";
  char row[160];
  for (const Feature f : kAllFeatures) {
    const FeatureScore& s = scores[f];
    std::snprintf(row, sizeof row, "%-16s %10.1f %% %16lld %8lld %19s\n", FeatureTitle(f), 100.0 * s.SuccessRate(),
                  static_cast<long long>(s.false_positives), static_cast<long long>(s.frames),
                  (std::to_string(s.found) + " / " + std::to_string(s.instances)).c_str());
    out += row;
  }
  return out;
}

std::string FormatEvaluationTables(const EvaluationResult& result) {
  int64_t with_detections = 0;
  for (const auto& f : result.frames) with_detections += f.has_detections ? 1 : 0;
  std::string out = "Overall: " + Frames(static_cast<int64_t>(result.frames.size())) + ", " +
                    std::to_string(with_detections) + " with a detection line\n";
  out += FormatFeatureTable(result.overall);
  for (const auto& [lighting, scores] : result.by_lighting) {
    int64_t n = 0;
    for (const auto& f : result.frames) n += f.lighting == lighting ? 1 : 0;
    out += "\nLighting " + lighting + ": " + Frames(n) + "\n";
    out += FormatFeatureTable(scores);
  }
  out +=
      "\nSuccess rate = found / instances expected observable (0 % when none are: frames 0); "
      "rules in docs/evaluation.md\n";
  return out;
}

}  // namespace sv::vision
