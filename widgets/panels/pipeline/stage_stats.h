#pragma once
// StageStats: the Pipeline panel's figures, Qt-free: the per-stage times of the last N frames, their
// min / median / max, the frame rate, and the same as CSV for the clipboard.
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace sv::widgets {

class StageStats {
 public:
  // `capacity`: how many frames are kept (>= 1).
  explicit StageStats(size_t capacity = 300);

  // One processed frame: each stage's time (ms, in table order, as PipelineTrace::stage_ms), the
  // whole Process call's time, and when the result arrived (s, any steady clock).
  void Add(const std::vector<std::pair<std::string, double>>& stage_ms, double total_ms, double arrived_s);
  void Clear();

  struct Row {
    std::string stage;  // a stage's name, or "total"
    double min = 0, median = 0, max = 0, last = 0;  // ms over the kept frames
  };
  // One row per stage, in table order, then "total"; empty before the first frame.
  std::vector<Row> Rows() const;
  // Frames per second over the kept frames' arrival times; 0 with fewer than two.
  double FrameRate() const;
  // "stage,min_ms,median_ms,max_ms,last_ms" and one line per row, then "frame_rate_hz,<value>".
  std::string Csv() const;

  const std::vector<std::string>& stage_names() const { return names_; }
  // The kept frames' times of stage `i` (stage_names() order; i == stage_names().size(): total), oldest first.
  std::vector<double> Series(size_t i) const;
  size_t frames() const { return frames_.size(); }
  size_t capacity() const { return capacity_; }

 private:
  struct Sample {
    std::vector<double> ms;  // per stage, then total
    double arrived_s = 0;
  };
  size_t capacity_;
  std::vector<std::string> names_;
  std::deque<Sample> frames_;
};

}  // namespace sv::widgets
