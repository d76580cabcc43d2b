#include "calibration/ball/ball_model_score.h"

#include <chrono>

#include "vision/evaluation/frame_scorer.h"
#include "vision/io/recording.h"
#include "vision/pipeline/pipeline_stages.h"
#include "vision/synth/ground_truth.h"

namespace sv::calibration {

vision::Result<BallModelScore> ScoreBallModel(const std::filesystem::path& recording, const vision::PipelineConfig& config,
                                              std::shared_ptr<const vision::BallModel> model,
                                              const std::function<void(int, int)>& progress, const std::atomic<bool>* cancel) {
  SV_REQUIRE(model != nullptr, "ScoreBallModel: no model");
  const auto t0 = std::chrono::steady_clock::now();
  auto source = vision::RecordingSource::Open(recording);
  if (!source) return vision::Error{source.error()};
  if (!(*source)->recording().has_ground_truth)
    return vision::Error{recording.string() + ": no ground truth (ground_truth.jsonl): scoring needs a rendered recording"};
  auto truth = vision::ReadGroundTruth(recording.string());
  if (!truth) return vision::Error{truth.error()};
  const vision::Camera camera((*source)->recording().camera);
  vision::PipelineConfig c = config;
  c.ball.enabled = true;
  c.ball_model = std::move(model);
  const vision::EvaluationOptions options;
  BallModelScore score;
  const auto total = static_cast<int>(truth->size());
  for (int i = 0; i < total; ++i) {
    if (cancel && cancel->load()) return vision::Error{"cancelled"};
    const vision::FrameTruth& t = (*truth)[static_cast<size_t>(i)];
    if (!(*source)->Seek(static_cast<size_t>(t.index))) return vision::Error{recording.string() + ": frame " + std::to_string(t.index) + " has no image"};
    vision::Frame frame;
    const vision::ReadResult r = (*source)->Read(frame);
    if (r.status != vision::ReadStatus::kFrame) return vision::Error{r.message};
    vision::Detections d;
    d.frame_index = t.index;
    d.pose_known = frame.has_pose;
    d.balls = vision::RunStagesUpTo(camera, frame, c, vision::kSlotBalls).balls;
    const vision::FeatureScore s = vision::ScoreFrame(t, d, cv::Mat(), {}, options).features[vision::Feature::kBall];
    ++score.frames;
    score.counted_frames += static_cast<int>(s.frames);
    score.instances += static_cast<int>(s.instances);
    score.found += static_cast<int>(s.found);
    score.false_positives += static_cast<int>(s.false_positives);
    if (progress) progress(i + 1, total);
  }
  score.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return score;
}

}  // namespace sv::calibration
