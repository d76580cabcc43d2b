#pragma once
// A ball model scored on a rendered recording, as `evaluate` scores the ball (docs/evaluation.md:
// observable balls found, detections on no ball): for the GUI to show a newly trained model's
// figures beside the previous one's on the recording it has loaded. Only the stages up to the
// ball's run (the ball does not depend on the others).
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>

#include "vision/core/result.h"
#include "vision/detectors/ball_model.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::calibration {

struct BallModelScore {
  int frames = 0;           // frames scored
  int counted_frames = 0;   // frames with an observable ball (Table II's "frames")
  int instances = 0;        // observable balls
  int found = 0;            // of those, matched by a detection
  int false_positives = 0;  // detections on no ball
  double seconds = 0.0;
  double hit_rate() const { return instances > 0 ? static_cast<double>(found) / instances : 0.0; }
  // False positives per counted frame (the paper's Table II: 11 in 457).
  double false_positives_per_frame() const { return counted_frames > 0 ? static_cast<double>(false_positives) / counted_frames : 0.0; }
};

// `config` with `model` as its ball model (config.ball_model is not used). Errors: not a rendered
// recording, an unreadable frame, or cancelled ("cancelled"). `progress(done, total)` after each
// frame; `cancel` polled between frames.
vision::Result<BallModelScore> ScoreBallModel(const std::filesystem::path& recording, const vision::PipelineConfig& config,
                                              std::shared_ptr<const vision::BallModel> model,
                                              const std::function<void(int done, int total)>& progress = {},
                                              const std::atomic<bool>* cancel = nullptr);

}  // namespace sv::calibration
