#pragma once
// How well a ball model does on a rendered recording (the Samples panel shows a new model's
// figures beside the previous one's): the pipeline over every frame with that model, scored
// against the ground truth as `evaluate` scores it (Table II's ball row: found / instances and
// false positives). Qt-free; slow (the whole pipeline per frame), so run it off the UI thread.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>

#include "vision/core/result.h"
#include "vision/detectors/ball_model.h"
#include "vision/evaluation/feature_score.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::widgets {

struct BallModelScore {
  vision::FeatureScore ball;    // the ball row
  vision::FeatureScore robots;  // the robots' row (a ball stage also changes what is taken for feet)
  int frames = 0;
};

// `model` null: the config's own (or the shipped one). Errors: not a rendered recording, an
// unreadable frame, cancelled (when `cancel` turns true).
vision::Result<BallModelScore> ScoreBallModel(const std::filesystem::path& recording, vision::PipelineConfig config,
                                              std::shared_ptr<const vision::BallModel> model,
                                              const std::function<void(int done, int total)>& progress = {},
                                              const std::atomic<bool>* cancel = nullptr);

}  // namespace sv::widgets
