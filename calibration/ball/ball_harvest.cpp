#include "calibration/ball/ball_harvest.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "vision/core/check_fail.h"
#include "vision/io/recording.h"
#include "vision/pipeline/pipeline_stages.h"
#include "vision/synth/ground_truth.h"

namespace sv::calibration {
namespace {

using vision::Error;

cv::Rect SquareAround(const Eigen::Vector2d& c, double r) {
  const int side = std::max(2, static_cast<int>(std::lround(2 * r)));
  return {static_cast<int>(std::lround(c.x() - side / 2.0)), static_cast<int>(std::lround(c.y() - side / 2.0)), side, side};
}

}  // namespace

bool HarvestOptions::Check(std::string* why) const {
  if (every < 1 || every > 1000) return vision::CheckFail(why, "every: must be in [1, 1000]");
  if (!(min_visible >= 0 && min_visible <= 1)) return vision::CheckFail(why, "min_visible: must be in [0, 1]");
  if (!(min_radius_px >= 1 && min_radius_px <= 500)) return vision::CheckFail(why, "min_radius_px: must be in [1, 500]");
  if (max_positives < 0 || max_negatives < 0) return vision::CheckFail(why, "max_positives, max_negatives: must be >= 0");
  if (!(clearance >= 1 && clearance <= 10)) return vision::CheckFail(why, "clearance: must be in [1, 10]");
  if (!(match_distance >= 0 && match_distance <= 1 && match_radius >= 0 && match_radius <= 1))
    return vision::CheckFail(why, "match_distance, match_radius: must be in [0, 1]");
  return true;
}

vision::Result<HarvestSummary> HarvestBallSamples(const std::filesystem::path& recording, SampleSet& set, const vision::PipelineConfig& config,
                                                  const HarvestOptions& o, const std::function<void(int, int)>& progress) {
  std::string why;
  if (!o.Check(&why)) return Error{"harvest options: " + why};
  auto source = vision::RecordingSource::Open(recording);
  if (!source) return Error{source.error()};
  if (!(*source)->recording().has_ground_truth)
    return Error{recording.string() + ": no ground truth (ground_truth.jsonl): harvest needs a rendered recording"};
  auto truth = vision::ReadGroundTruth(recording.string());
  if (!truth) return Error{truth.error()};
  const vision::Camera camera((*source)->recording().camera);
  vision::PipelineConfig c = config;
  c.ball.enabled = true;
  c.ball.colour_check = false;
  c.ball.cascade = false;
  c.ball_model = std::make_shared<const vision::BallModel>();  // accepts everything: only the candidates count here
  const auto total = static_cast<int>(truth->size());
  const int sampled = (total + o.every - 1) / o.every;
  const int per_frame = o.max_negatives > 0 ? std::max(1, (o.max_negatives + sampled - 1) / sampled) : 1000000;
  std::mt19937_64 rng(o.seed);
  HarvestSummary summary;
  std::vector<NewSample> added;
  for (int i = 0; i < total; i += o.every) {
    if (progress) progress(i, total);
    const vision::FrameTruth& t = (*truth)[static_cast<size_t>(i)];
    if (!(*source)->Seek(static_cast<size_t>(t.index))) return Error{recording.string() + ": frame " + std::to_string(t.index) + " has no image"};
    vision::Frame frame;
    const vision::ReadResult r = (*source)->Read(frame);
    if (r.status != vision::ReadStatus::kFrame) return Error{r.message};
    ++summary.frames;
    const SampleOrigin origin{(recording / (*source)->recording().frames[static_cast<size_t>(t.index)].file).string(), t.index};
    const cv::Rect image(0, 0, frame.bgr.cols, frame.bgr.rows);
    const std::vector<vision::BallCandidate> candidates = vision::RunStagesUpTo(camera, frame, c, vision::kSlotBalls).ball_candidates;
    for (const vision::TruthBall& b : t.balls) {
      if (o.max_positives > 0 && summary.positives >= o.max_positives) break;
      if (!b.projected || b.visible_fraction < o.min_visible || b.radius_px < o.min_radius_px) continue;
      if (!image.contains(cv::Point(static_cast<int>(b.center_px.x()), static_cast<int>(b.center_px.y())))) continue;
      // The box the ball stage would classify: its candidate on this ball when there is one (as
      // the GUI takes a clicked candidate), else the truth's.
      cv::Rect box = SquareAround(b.center_px, b.radius_px);
      double best = o.match_distance * b.radius_px;
      for (const vision::BallCandidate& cand : candidates) {
        const double d = (cand.center_px - b.center_px).norm();
        if (d <= best && std::abs(cand.radius_px / b.radius_px - 1.0) <= o.match_radius) {
          best = d;
          box = SquareAround(cand.center_px, cand.radius_px);
        }
      }
      added.push_back({SampleLabel::kPositive, CutSampleCrop(frame.bgr, box), box, origin});
      ++summary.positives;
    }
    if (o.max_negatives > 0 && summary.negatives >= o.max_negatives) continue;
    std::vector<vision::BallCandidate> negatives;
    for (const vision::BallCandidate& cand : candidates) {
      const bool near_a_ball = std::any_of(t.balls.begin(), t.balls.end(), [&](const vision::TruthBall& b) {
        return b.projected && (cand.center_px - b.center_px).norm() <= o.clearance * std::max(b.radius_px, cand.radius_px);
      });
      if (!near_a_ball && cand.radius_px >= 1) negatives.push_back(cand);
    }
    for (size_t k = negatives.size(); k > 1; --k) std::swap(negatives[k - 1], negatives[static_cast<size_t>(rng() % k)]);
    for (size_t k = 0; k < negatives.size() && static_cast<int>(k) < per_frame; ++k) {
      if (o.max_negatives > 0 && summary.negatives >= o.max_negatives) break;
      const cv::Rect box = SquareAround(negatives[k].center_px, negatives[k].radius_px);
      added.push_back({SampleLabel::kNegative, CutSampleCrop(frame.bgr, box), box, origin});
      ++summary.negatives;
    }
  }
  if (progress) progress(total, total);
  auto written = set.AddMany(added);
  if (!written) return Error{written.error()};
  return summary;
}

}  // namespace sv::calibration
