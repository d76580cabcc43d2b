#include "vision/evaluation/evaluator.h"

#include <algorithm>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "vision/core/json_reader.h"
#include "vision/io/recording.h"
#include "vision/synth/ground_truth.h"

namespace sv::vision {
namespace {

constexpr const char* kUnspecifiedLighting = "unspecified";

// Canonical conditions first, then the others in the order given.
std::vector<std::string> OrderLightings(const std::vector<std::string>& seen) {
  std::vector<std::string> out;
  for (const char* name : kLightingOrder)
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) out.emplace_back(name);
  for (const auto& name : seen)
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  return out;
}

bool SameFrameFile(const std::string& detected_name, const std::string& recorded_file) {
  if (detected_name.empty() || detected_name == recorded_file) return true;
  const std::string suffix = "/" + recorded_file;
  return detected_name.size() > suffix.size() &&
         detected_name.compare(detected_name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

const FeatureScores* EvaluationResult::Lighting(const std::string& name) const {
  for (const auto& [lighting, scores] : by_lighting)
    if (lighting == name) return &scores;
  return nullptr;
}

Result<std::vector<DetectionsLine>> ReadDetectionsJsonl(const std::filesystem::path& file) {
  std::vector<DetectionsLine> out;
  const Status read = ReadJsonLines(file, [&](const Json& j, int line) -> Status {
    auto d = DetectionsFromJson(j);
    if (!d) return d.failure();
    out.push_back({line, std::move(d).value()});
    return Ok();
  });
  if (!read) return read.failure();
  return out;
}

namespace {

// The recording and its ground truth are read (and their errors reported) before the detections
// (`read_lines`; `detections_name` names them in the errors of their lines).
Result<EvaluationResult> EvaluateWith(const std::filesystem::path& recording_folder,
                                      const std::function<Result<std::vector<DetectionsLine>>()>& read_lines,
                                      const std::string& detections_name, const EvaluationOptions& options,
                                      const EvaluationProgress& progress) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);

  auto recording = ReadRecording(recording_folder);
  if (!recording) return recording.failure();
  const Recording& rec = recording.value();
  const std::string folder_name = recording_folder.string();
  const std::filesystem::path truth_path = recording_folder / "ground_truth.jsonl";
  if (!rec.has_ground_truth)
    return Error{folder_name + ": no ground truth (ground_truth.jsonl); only rendered recordings can be scored"};
  auto truth_read = ReadGroundTruth(recording_folder.string());
  if (!truth_read) return truth_read.failure();
  const std::vector<FrameTruth>& truth = truth_read.value();
  if (truth.empty()) return Error{truth_path.string() + ": no frames"};

  std::map<int64_t, const RecordedFrame*> meta_of;
  for (const auto& f : rec.frames) meta_of[f.index] = &f;
  std::map<int64_t, size_t> truth_of;
  for (size_t i = 0; i < truth.size(); ++i) {
    const int64_t index = truth[i].index;
    if (!truth_of.emplace(index, i).second)
      return Error{truth_path.string() + ": frame " + std::to_string(index) + " appears twice"};
    if (!meta_of.count(index))
      return Error{truth_path.string() + ": frame " + std::to_string(index) + " is not in metadata.jsonl"};
  }

  auto lines = read_lines();
  if (!lines) return lines.failure();
  const std::vector<DetectionsLine>& detection_lines = lines.value();
  std::map<int64_t, const DetectionsLine*> detections_of;
  auto line_error = [&](const DetectionsLine& l, const std::string& what) {
    return Error{detections_name + ":" + std::to_string(l.line) + ": frame " +
                 std::to_string(l.detections.frame_index) + " " + what};
  };
  const std::string frame_range =
      std::to_string(truth_of.begin()->first) + ".." + std::to_string(truth_of.rbegin()->first);
  for (const auto& l : detection_lines) {
    const int64_t frame = l.detections.frame_index;
    if (!truth_of.count(frame))
      return line_error(
          l, "is not a frame of the recording " + folder_name + " (its ground truth has frames " + frame_range + ")");
    const auto [it, inserted] = detections_of.emplace(frame, &l);
    if (!inserted) return line_error(l, "appears twice (first on line " + std::to_string(it->second->line) + ")");
    const std::string& recorded = meta_of.at(frame)->file;
    if (!SameFrameFile(l.detections.frame_name, recorded))
      return line_error(l, "is \"" + l.detections.frame_name + "\" here but \"" + recorded + "\" in the recording " +
                               folder_name + ": the detections are of another recording");
  }

  EvaluationResult result;
  result.detection_lines = static_cast<int64_t>(detection_lines.size());
  std::vector<std::string> seen = rec.header.lightings;
  std::map<std::string, FeatureScores> by_lighting;
  const Detections no_detections;
  const FieldDimensions& field = options.field;
  const int64_t total = static_cast<int64_t>(truth.size());
  for (const FrameTruth& t : truth) {
    const RecordedFrame& meta = *meta_of.at(t.index);
    const auto found_line = detections_of.find(t.index);
    const bool has_detections = found_line != detections_of.end();
    Detections det = has_detections ? found_line->second->detections : no_detections;
    det.frame_index = t.index;

    cv::Mat mask;
    if (det.field_boundary.found) {
      const std::string mask_file = t.field_boundary.mask_file.empty() ? "labels/field/" + FrameStem(t.index) + ".png"
                                                                       : t.field_boundary.mask_file;
      const std::filesystem::path mask_path = recording_folder / mask_file;
      std::error_code ec;
      if (std::filesystem::is_regular_file(mask_path, ec)) {
        mask = cv::imread(mask_path.string(), cv::IMREAD_GRAYSCALE);
        if (mask.empty()) return Error{mask_path.string() + ": cannot decode the field mask"};
        if (mask.cols != rec.camera.width() || mask.rows != rec.camera.height())
          return Error{mask_path.string() + ": field mask is " + std::to_string(mask.cols) + "x" +
                       std::to_string(mask.rows) + ", the camera's images are " + std::to_string(rec.camera.width()) +
                       "x" + std::to_string(rec.camera.height())};
      } else if (!t.field_boundary.observable && t.field_boundary.area_fraction <= 0.0) {
        mask = cv::Mat::zeros(rec.camera.height(), rec.camera.width(), CV_8UC1);  // no field in view
      } else {
        return Error{mask_path.string() + ": no such file (the true field mask of frame " + std::to_string(t.index) +
                     ")"};
      }
    }

    std::vector<FieldSegment> marks;
    if (meta.robot_pose) marks = MarksInEgo(field, *meta.robot_pose);

    FrameEvaluation fe;
    fe.index = t.index;
    fe.lighting = !t.lighting.empty() ? t.lighting : !meta.lighting.empty() ? meta.lighting : kUnspecifiedLighting;
    fe.has_detections = has_detections;
    fe.score = ScoreFrame(t, det, mask, marks, options);
    result.overall += fe.score.features;
    by_lighting[fe.lighting] += fe.score.features;
    if (std::find(seen.begin(), seen.end(), fe.lighting) == seen.end()) seen.push_back(fe.lighting);
    result.frames.push_back(std::move(fe));
    if (progress && !progress(static_cast<int64_t>(result.frames.size()), total)) return Error{"evaluation cancelled"};
  }
  for (const auto& name : OrderLightings(seen)) result.by_lighting.emplace_back(name, by_lighting[name]);
  return result;
}

}  // namespace

Result<EvaluationResult> Evaluate(const std::filesystem::path& recording_folder, const std::filesystem::path& detections_file,
                                  const EvaluationOptions& options, const EvaluationProgress& progress) {
  return EvaluateWith(
      recording_folder, [&] { return ReadDetectionsJsonl(detections_file); }, detections_file.string(), options, progress);
}

Result<EvaluationResult> Evaluate(const std::filesystem::path& recording_folder, std::vector<Detections> detections,
                                  const EvaluationOptions& options, const EvaluationProgress& progress) {
  return EvaluateWith(
      recording_folder,
      [&]() -> Result<std::vector<DetectionsLine>> {
        std::vector<DetectionsLine> lines;
        lines.reserve(detections.size());
        for (size_t i = 0; i < detections.size(); ++i) lines.push_back({static_cast<int>(i + 1), std::move(detections[i])});
        return lines;
      },
      "detections", options, progress);
}

}  // namespace sv::vision
