#pragma once
// Running the pipeline over a whole recording, and the detections file (docs/formats.md,
// "Detections"): what `detect` and `demo` do, as library calls a GUI job can run too.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "vision/camera/camera_model.h"
#include "vision/core/result.h"
#include "vision/percepts/detections.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::vision {

struct RecordingRun {
  std::vector<Detections> detections;  // one per readable frame, in order
  std::vector<std::string> skipped;    // frames that could not be read, with why
};

// Called after each frame with (frames done, total); return false to cancel.
using RunProgress = std::function<bool(int64_t done, int64_t total)>;

// Errors: the folder is not a readable recording, a frame's size differs from its camera.yaml,
// or the run was cancelled.
Result<RecordingRun> RunPipelineOnRecording(const std::filesystem::path& folder, const PipelineConfig& config,
                                            const RunProgress& progress = {});

// Runs the pipeline over a folder of images taken without a known pose (foreign recordings): the
// frames carry no pose, so only the image-space detectors report (pipeline.h). `camera` is used for
// images of its size; other sizes get a PinholeCamera of `fallback_hfov_rad`.
Result<RecordingRun> RunPipelineOnImages(const std::filesystem::path& folder, const PipelineConfig& config,
                                         const std::optional<CameraModel>& camera, double fallback_hfov_rad,
                                         const RunProgress& progress = {});

// One JSON object per line, written atomically.
Status WriteDetectionsFile(const std::filesystem::path& path, const std::vector<Detections>& detections);

}  // namespace sv::vision
