#pragma once
// A visitor for the detectors' option tables (VisitBallOptions, VisitGoalPostOptions, ...): checks
// each visited field against the range the table states (closed intervals) and keeps the first one
// out of it, as "key: must be in [lo, hi]". The options' Check() runs it, so Check() and the config
// file's key table (vision/pipeline/pipeline_config_keys.h) share one statement of each range.
#include <sstream>
#include <string>

#include <Eigen/Core>

namespace sv::vision {

class OptionRangeCheck {
 public:
  void Int(const char* key, int v, int lo, int hi, const char*) {
    if (bad_.empty() && (v < lo || v > hi)) Fail(key, lo, hi);
  }
  void Real(const char* key, double v, double lo, double hi, const char*) {
    if (bad_.empty() && !(v >= lo && v <= hi)) Fail(key, lo, hi);
  }
  void Bool(const char*, bool, const char*) {}
  void Vec3(const char*, const Eigen::Vector3d&, const char*) {}  // no range: checked by its owner
  bool ok() const { return bad_.empty(); }
  const std::string& why() const { return bad_; }

 private:
  template <typename T>
  void Fail(const char* key, T lo, T hi) {
    std::ostringstream s;
    s << key << ": must be in [" << lo << ", " << hi << "]";
    bad_ = s.str();
  }
  std::string bad_;
};

}  // namespace sv::vision
