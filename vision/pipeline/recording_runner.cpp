#include "vision/pipeline/recording_runner.h"

#include "vision/core/atomic_file.h"
#include "vision/io/file_sources.h"
#include "vision/io/recording.h"
#include "vision/pipeline/pipeline.h"

namespace sv::vision {

Result<RecordingRun> RunPipelineOnRecording(const std::filesystem::path& folder, const PipelineConfig& config,
                                            const RunProgress& progress) {
  std::string why;
  if (!config.Check(&why)) return Error{"pipeline config: " + why};
  auto source = RecordingSource::Open(folder);
  if (!source) return Error{source.error()};
  const Pipeline pipeline(Camera((*source)->recording().camera), config);
  const int64_t total = static_cast<int64_t>((*source)->recording().frames.size());
  RecordingRun run;
  Frame frame;
  int64_t done = 0;
  while (true) {
    const ReadResult r = (*source)->Read(frame);
    if (r.status == ReadStatus::kEnd) break;
    ++done;
    if (r.status == ReadStatus::kBadFrame) {
      run.skipped.push_back(r.message);
    } else if (r.status != ReadStatus::kFrame) {
      return Error{r.message};
    } else {
      if (frame.bgr.size() != pipeline.camera().model().image_size())
        return Error{(folder / frame.name).string() + ": " + std::to_string(frame.bgr.cols) + "x" + std::to_string(frame.bgr.rows) +
                     " does not match the recording's camera.yaml"};
      run.detections.push_back(pipeline.Process(frame));
    }
    if (progress && !progress(done, total)) return Error{"cancelled"};
  }
  return run;
}

Result<RecordingRun> RunPipelineOnImages(const std::filesystem::path& folder, const PipelineConfig& config,
                                         const std::optional<CameraModel>& camera, double fallback_hfov_rad,
                                         const RunProgress& progress) {
  std::string why;
  if (!config.Check(&why)) return Error{"pipeline config: " + why};
  auto source = ImageFolderSource::Open(folder);
  if (!source) return Error{source.error()};
  std::map<std::pair<int, int>, std::unique_ptr<Pipeline>> pipelines;  // one per image size
  const int64_t total = static_cast<int64_t>((*source)->files().size());
  RecordingRun run;
  Frame frame;
  int64_t done = 0;
  while (true) {
    const ReadResult r = (*source)->Read(frame);
    if (r.status == ReadStatus::kEnd) break;
    ++done;
    if (r.status == ReadStatus::kBadFrame) {
      run.skipped.push_back(r.message);
    } else if (r.status != ReadStatus::kFrame) {
      return Error{r.message};
    } else {
      auto& p = pipelines[{frame.bgr.cols, frame.bgr.rows}];
      if (!p) {
        const CameraModel model = camera && camera->image_size() == frame.bgr.size() ? *camera
                                                                                   : PinholeCamera(frame.bgr.size(), fallback_hfov_rad);
        p = std::make_unique<Pipeline>(Camera(model), config);
      }
      run.detections.push_back(p->Process(frame));
    }
    if (progress && !progress(done, total)) return Error{"cancelled"};
  }
  return run;
}

Status WriteDetectionsFile(const std::filesystem::path& path, const std::vector<Detections>& detections) {
  std::string text;
  for (const Detections& d : detections) text += ToJson(d).Dump() + "\n";
  return WriteFileAtomically(path, text);
}

}  // namespace sv::vision
