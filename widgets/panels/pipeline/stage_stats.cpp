#include "widgets/panels/pipeline/stage_stats.h"

#include <algorithm>
#include <cstdio>

namespace sv::widgets {

StageStats::StageStats(size_t capacity) : capacity_(std::max<size_t>(1, capacity)) {}

void StageStats::Add(const std::vector<std::pair<std::string, double>>& stage_ms, double total_ms, double arrived_s) {
  std::vector<std::string> names;
  names.reserve(stage_ms.size());
  for (const auto& [name, ms] : stage_ms) names.push_back(name);
  if (names != names_) {  // another table (another pipeline): start again
    names_ = std::move(names);
    frames_.clear();
  }
  Sample s;
  s.ms.reserve(stage_ms.size() + 1);
  for (const auto& [name, ms] : stage_ms) s.ms.push_back(ms);
  s.ms.push_back(total_ms);
  s.arrived_s = arrived_s;
  frames_.push_back(std::move(s));
  while (frames_.size() > capacity_) frames_.pop_front();
}

void StageStats::Clear() {
  frames_.clear();
  names_.clear();
}

std::vector<double> StageStats::Series(size_t i) const {
  std::vector<double> out;
  out.reserve(frames_.size());
  for (const Sample& s : frames_)
    if (i < s.ms.size()) out.push_back(s.ms[i]);
  return out;
}

std::vector<StageStats::Row> StageStats::Rows() const {
  std::vector<Row> rows;
  if (frames_.empty()) return rows;
  for (size_t i = 0; i <= names_.size(); ++i) {
    std::vector<double> v = Series(i);
    Row r;
    r.stage = i < names_.size() ? names_[i] : "total";
    r.last = v.back();
    std::sort(v.begin(), v.end());
    r.min = v.front();
    r.max = v.back();
    const size_t n = v.size();
    r.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    rows.push_back(r);
  }
  return rows;
}

double StageStats::FrameRate() const {
  if (frames_.size() < 2) return 0;
  const double span = frames_.back().arrived_s - frames_.front().arrived_s;
  return span > 0 ? static_cast<double>(frames_.size() - 1) / span : 0;
}

std::string StageStats::Csv() const {
  std::string out = "stage,min_ms,median_ms,max_ms,last_ms\n";
  char line[256];
  for (const Row& r : Rows()) {
    std::snprintf(line, sizeof line, "%s,%.3f,%.3f,%.3f,%.3f\n", r.stage.c_str(), r.min, r.median, r.max, r.last);
    out += line;
  }
  std::snprintf(line, sizeof line, "frame_rate_hz,%.2f\n", FrameRate());
  out += line;
  return out;
}

}  // namespace sv::widgets
