#pragma once
// How well a ball model does on a rendered recording, as `evaluate` scores it (docs/evaluation.md:
// Table II's ball row, observable balls found and detections on no ball; and the robots' row, since
// a ball stage also changes what is taken for feet). The Samples panel shows a newly trained
// model's figures beside the previous one's on the recording it has loaded. Slow (the whole
// pipeline per frame): the GUI runs it off the UI thread.
#include <filesystem>
#include <memory>

#include "calibration/job_callbacks.h"
#include "vision/core/result.h"
#include "vision/detectors/ball_model.h"
#include "vision/evaluation/feature_score.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::calibration {

struct BallModelScore {
  vision::FeatureScore ball;    // the ball row
  vision::FeatureScore robots;  // the robots' row
  int frames = 0;               // frames run
};

// `config` with `model` as its ball model (null: the config's own, or the shipped one). Progress
// after each frame; cancel polled between frames. Errors: not a rendered recording, an unreadable
// frame, cancelled.
vision::Result<BallModelScore> ScoreBallModel(const std::filesystem::path& recording, vision::PipelineConfig config,
                                              std::shared_ptr<const vision::BallModel> model, const JobCallbacks& callbacks = {});

}  // namespace sv::calibration
