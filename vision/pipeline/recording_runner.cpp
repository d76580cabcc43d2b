#include "vision/pipeline/recording_runner.h"

#include "vision/core/atomic_file.h"
#include "vision/io/file_sources.h"
#include "vision/io/recording.h"
#include "vision/pipeline/pipeline.h"
#include "vision/pipeline/pipelines_by_size.h"

namespace sv::vision {

namespace {

// Reads `source` to its end: the good frames go through `process` (which may refuse one with an
// error that ends the run), unreadable ones are listed as skipped, and the caller may cancel.
template <typename Source, typename Process>
Result<RecordingRun> RunOverSource(Source& source, int64_t total, Process&& process, const RunProgress& progress) {
  RecordingRun run;
  Frame frame;
  int64_t done = 0;
  while (true) {
    const ReadResult r = source.Read(frame);
    if (r.status == ReadStatus::kEnd) break;
    ++done;
    if (r.status == ReadStatus::kBadFrame) {
      run.skipped.push_back(r.message);
    } else if (r.status != ReadStatus::kFrame) {
      return Error{r.message};
    } else {
      Result<Detections> d = process(frame);
      if (!d) return d.failure();
      run.detections.push_back(std::move(d).value());
    }
    if (progress && !progress(done, total)) return Error{"cancelled"};
  }
  return run;
}

}  // namespace

Result<RecordingRun> RunPipelineOnRecording(const std::filesystem::path& folder, const PipelineConfig& config,
                                            const RunProgress& progress) {
  std::string why;
  if (!config.Check(&why)) return Error{"pipeline config: " + why};
  auto source = RecordingSource::Open(folder);
  if (!source) return source.failure();
  const Pipeline pipeline(Camera((*source)->recording().camera), config);
  const auto total = static_cast<int64_t>((*source)->recording().frames.size());
  return RunOverSource(**source, total, [&](const Frame& frame) -> Result<Detections> {
    if (frame.bgr.size() != pipeline.camera().model().image_size())
      return Error{(folder / frame.name).string() + ": " + std::to_string(frame.bgr.cols) + "x" + std::to_string(frame.bgr.rows) +
                   " does not match the recording's camera.yaml"};
    return pipeline.Process(frame);
  }, progress);
}

Result<RecordingRun> RunPipelineOnImages(const std::filesystem::path& folder, const PipelineConfig& config,
                                         const std::optional<CameraModel>& camera, double fallback_hfov_rad,
                                         const RunProgress& progress) {
  std::string why;
  if (!config.Check(&why)) return Error{"pipeline config: " + why};
  auto source = ImageFolderSource::Open(folder);
  if (!source) return source.failure();
  PipelinesBySize pipelines(camera, config, fallback_hfov_rad);
  const auto total = static_cast<int64_t>((*source)->files().size());
  return RunOverSource(**source, total, [&](const Frame& frame) -> Result<Detections> {
    return pipelines.For(frame.bgr.size()).Process(frame);
  }, progress);
}

Status WriteDetectionsFile(const std::filesystem::path& path, const std::vector<Detections>& detections) {
  std::string text;
  for (const Detections& d : detections) text += ToJson(d).Dump() + "\n";
  return WriteFileAtomically(path, text);
}

}  // namespace sv::vision
