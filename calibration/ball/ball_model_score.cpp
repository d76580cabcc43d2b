#include "calibration/ball/ball_model_score.h"

#include "vision/evaluation/evaluator.h"
#include "vision/pipeline/recording_runner.h"

namespace sv::calibration {

vision::Result<BallModelScore> ScoreBallModel(const std::filesystem::path& recording, vision::PipelineConfig config,
                                              std::shared_ptr<const vision::BallModel> model, const JobCallbacks& callbacks) {
  if (model) config.ball_model = std::move(model);
  auto run = vision::RunPipelineOnRecording(recording, config, [&](int64_t done, int64_t total) {
    if (total > 0) callbacks.Report(static_cast<double>(done) / static_cast<double>(total), "scoring");
    return !callbacks.Cancelled();
  });
  if (!run) return run.failure();
  const int frames = static_cast<int>(run->detections.size());
  auto result = vision::Evaluate(recording, std::move(run->detections));
  if (!result) return result.failure();
  BallModelScore score;
  score.ball = result->overall[vision::Feature::kBall];
  score.robots = result->overall[vision::Feature::kRobots];
  score.frames = frames;
  return score;
}

}  // namespace sv::calibration
