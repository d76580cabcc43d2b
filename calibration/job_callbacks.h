#pragma once
// Progress and cancel hooks of the long calibration jobs (DESIGN.md, convention 8). The GUI runs
// a job on a worker thread: both callbacks are invoked on that thread, so they must be cheap and
// thread-safe (post a message, read an atomic flag). Either may be left empty.
#include <functional>
#include <string>

namespace sv::calibration {

struct JobCallbacks {
  // fraction done in [0, 1], and a short stage name ("detecting corners", "solving", ...).
  std::function<void(double fraction, const std::string& stage)> progress;
  // Polled between steps; true stops the job at the next check point.
  std::function<bool()> cancel;

  void Report(double fraction, const std::string& stage) const {
    if (progress) progress(fraction, stage);
  }
  bool Cancelled() const { return cancel && cancel(); }
};

// The error message of a job that was stopped through JobCallbacks::cancel.
inline constexpr const char* kCancelledMessage = "cancelled";

}  // namespace sv::calibration
