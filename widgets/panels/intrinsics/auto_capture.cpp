#include "widgets/panels/intrinsics/auto_capture.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::widgets {

bool AutoCaptureOptions::Check(std::string* why) const {
  if (!(still_rms_px > 0.0 && still_rms_px <= 100.0)) return vision::CheckFail(why, "still_rms_px: must be in (0, 100]");
  if (still_detections < 2 || still_detections > 1000) return vision::CheckFail(why, "still_detections: must be in [2, 1000]");
  if (!(still_seconds >= 0.0 && still_seconds <= 60.0)) return vision::CheckFail(why, "still_seconds: must be in [0, 60]");
  if (!(min_pose_change >= 0.0 && min_pose_change <= 4.0)) return vision::CheckFail(why, "min_pose_change: must be in [0, 4]");
  if (min_new_cells < 1 || min_new_cells > 4096) return vision::CheckFail(why, "min_new_cells: must be in [1, 4096]");
  return true;
}

AutoCapture::AutoCapture(const AutoCaptureOptions& options) { SetOptions(options); }

void AutoCapture::SetOptions(const AutoCaptureOptions& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  options_ = options;
  Reset();
}

void AutoCapture::Reset() {
  history_.clear();
  board_name_.clear();
  last_ = {};
}

std::optional<double> AutoCapture::MotionRms(const calibration::BoardView& a, const calibration::BoardView& b) {
  std::map<int, cv::Point2f> at;
  for (size_t i = 0; i < a.ids.size() && i < a.corners.size(); ++i) at[a.ids[i]] = a.corners[i];
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < b.ids.size() && i < b.corners.size(); ++i) {
    const auto it = at.find(b.ids[i]);
    if (it == at.end()) continue;
    const cv::Point2f d = b.corners[i] - it->second;
    sum += static_cast<double>(d.x) * d.x + static_cast<double>(d.y) * d.y;
    ++n;
  }
  if (n < 4) return std::nullopt;
  return std::sqrt(sum / n);
}

int AutoCapture::NewCells(const calibration::BoardView& view, const calibration::Coverage& coverage) {
  const cv::Size size = view.image_size;
  if (size.width <= 0 || size.height <= 0) return 0;
  const int cols = coverage.grid_columns, rows = coverage.grid_rows;
  const bool none = cols <= 0 || rows <= 0 || coverage.corners_per_cell.size() != static_cast<size_t>(cols) * rows;
  // With nothing captured every cell is empty: count them on a grid of ComputeCoverage's default.
  const int gc = none ? calibration::CoverageOptions{}.grid_columns : cols;
  const int gr = none ? calibration::CoverageOptions{}.grid_rows : rows;
  std::vector<char> hit(static_cast<size_t>(gc) * gr, 0);
  int added = 0;
  for (const cv::Point2f& k : view.corners) {
    // As ComputeCoverage bins them.
    const int c = std::clamp(static_cast<int>((k.x + 0.5) * gc / size.width), 0, gc - 1);
    const int r = std::clamp(static_cast<int>((k.y + 0.5) * gr / size.height), 0, gr - 1);
    const size_t i = static_cast<size_t>(r) * gc + c;
    if (hit[i]) continue;
    hit[i] = 1;
    if (none || coverage.corners_per_cell[i] == 0) ++added;
  }
  return added;
}

double AutoCapture::PoseChange(const calibration::BoardView& view, const calibration::BoardSpec& board,
                               const calibration::Coverage& coverage) {
  if (coverage.per_view.empty()) return 4.0;
  const calibration::ViewPoseMeasure m = calibration::MeasureViewPose(view, board);
  double nearest = 4.0;
  for (const auto& p : coverage.per_view)
    nearest = std::min(nearest, std::abs(m.x - p.x) + std::abs(m.y - p.y) + std::abs(m.size - p.size) + std::abs(m.skew - p.skew));
  return nearest;
}

AutoCaptureDecision AutoCapture::Observe(const calibration::BoardView* view, double t_s, const calibration::BoardSpec& board,
                                         const calibration::Coverage& coverage) {
  AutoCaptureDecision d;
  if (!view || view->corners.size() < 4) {
    history_.clear();
    last_ = d;
    return d;
  }
  const std::string name = board.Name();
  if (name != board_name_ || (!history_.empty() && history_.back().view.image_size != view->image_size)) {
    history_.clear();
    board_name_ = name;
  }
  history_.push_back({*view, t_s});
  // The window: the newest detections back over still_seconds, and at least still_detections.
  // The board has been still since the oldest detection within still_rms_px of the newest.
  const Seen& newest = history_.back();
  int still = 1;
  double motion = 0.0;
  bool reaches = false;  // the still run spans the window
  for (size_t k = history_.size() - 1; k-- > 0;) {
    const std::optional<double> m = MotionRms(history_[k].view, newest.view);
    if (!m || *m >= options_.still_rms_px) {
      motion = std::max(motion, m.value_or(1e9));
      // Older detections cannot be part of a still run any more.
      history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      break;
    }
    motion = std::max(motion, *m);
    ++still;
    if (still >= options_.still_detections && newest.t_s - history_[k].t_s >= options_.still_seconds) {
      reaches = true;
      break;
    }
  }
  if (still >= options_.still_detections && options_.still_seconds <= 0.0) reaches = true;
  // Keep what a later window may still need (bounded).
  if (history_.size() > 2000) history_.erase(history_.begin(), history_.end() - 2000);
  d.motion_px = motion;
  d.still_count = still;
  if (!reaches) {
    d.state = AutoCaptureDecision::State::kMoving;
    last_ = d;
    return d;
  }
  d.new_cells = NewCells(*view, coverage);
  d.pose_change = PoseChange(*view, board, coverage);
  const bool is_new = d.new_cells >= options_.min_new_cells || d.pose_change > options_.min_pose_change;
  d.state = is_new ? AutoCaptureDecision::State::kCapture : AutoCaptureDecision::State::kKnown;
  if (is_new) history_.clear();  // the next capture needs another still moment
  last_ = d;
  return d;
}

}  // namespace sv::widgets
