#pragma once
// JobCallbacks inside a Ceres solve: reports progress per iteration (when given a stage name) and
// aborts the solve when the caller cancels, setting `cancelled` so the job can say why it stopped.
#include <algorithm>
#include <string>

#include <ceres/iteration_callback.h>

#include "calibration/job_callbacks.h"

namespace sv::calibration {

class CeresJobCallback : public ceres::IterationCallback {
 public:
  // With an empty stage, no progress is reported (the caller reports its own rounds).
  CeresJobCallback(const JobCallbacks& callbacks, bool& cancelled, std::string stage = {}, int expected_iterations = 50)
      : callbacks_(callbacks), cancelled_(cancelled), stage_(std::move(stage)), expected_(std::max(1, expected_iterations)) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (!stage_.empty()) callbacks_.Report(std::min(0.95, static_cast<double>(summary.iteration) / expected_), stage_);
    if (callbacks_.Cancelled()) {
      cancelled_ = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const JobCallbacks& callbacks_;
  bool& cancelled_;
  std::string stage_;
  int expected_;
};

}  // namespace sv::calibration
