#include "vision/io/reconnecting_source.h"

#include <algorithm>

#include "vision/core/check_fail.h"

namespace sv::vision {

bool ReconnectPolicy::Check(std::string* why) const {
  using std::chrono::milliseconds;
  if (initial_delay < milliseconds(0) || initial_delay > milliseconds(60000)) return CheckFail(why, "initial_delay: must be in [0, 60 s]");
  if (max_delay < initial_delay || max_delay > milliseconds(60000)) return CheckFail(why, "max_delay: must be in [initial_delay, 60 s]");
  if (!(factor >= 1.0 && factor <= 10.0)) return CheckFail(why, "factor: must be in [1, 10]");
  if (max_attempts < 0) return CheckFail(why, "max_attempts: must be >= 0");
  return true;
}

ReconnectingSource::ReconnectingSource(Opener opener, std::string description, ReconnectPolicy policy, Clock clock)
    : opener_(std::move(opener)),
      description_(std::move(description)),
      policy_(policy),
      clock_(std::move(clock)),
      delay_(policy.initial_delay) {
  std::string why;
  SV_REQUIRE(policy_.Check(&why), why);
  SV_REQUIRE(static_cast<bool>(opener_), "an opener is required");
  next_attempt_ = clock_();  // the first open is due at once
}

ReadResult ReconnectingSource::Waiting(std::chrono::steady_clock::time_point now) const {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(next_attempt_ - now);
  std::string msg = description_ + ": " + (ever_connected_ ? "reconnecting" : "connecting");
  if (!stats_.last_error.empty()) msg += " (last error: " + stats_.last_error + ")";
  return {ReadStatus::kRetryLater, msg, std::max(left, std::chrono::milliseconds(0))};
}

ReadResult ReconnectingSource::Read(Frame& frame) {
  const auto now = clock_();
  if (!source_) {
    if (now < next_attempt_) return Waiting(now);
    auto opened = opener_();
    if (!opened) {
      ++stats_.failed_attempts;
      ++consecutive_failures_;
      stats_.last_error = opened.error();
      if (policy_.max_attempts > 0 && consecutive_failures_ >= policy_.max_attempts)
        return {ReadStatus::kFailed,
                description_ + ": gave up after " + std::to_string(consecutive_failures_) + " attempts: " + stats_.last_error, {}};
      next_attempt_ = now + delay_;
      delay_ = std::min(policy_.max_delay,
                        std::chrono::milliseconds(static_cast<long long>(static_cast<double>(delay_.count()) * policy_.factor)));
      if (delay_.count() == 0) delay_ = std::min(policy_.max_delay, std::chrono::milliseconds(1));
      return Waiting(now);
    }
    source_ = std::move(opened).value();
    if (ever_connected_) ++stats_.reconnects;
    ever_connected_ = true;
    consecutive_failures_ = 0;
    delay_ = policy_.initial_delay;
    stats_.connected = true;
  }

  ReadResult r = source_->Read(frame);
  if (r.status == ReadStatus::kFrame) {
    frame.index = index_++;  // continuous across reconnects
    return r;
  }
  if (r.status == ReadStatus::kBadFrame || r.status == ReadStatus::kRetryLater) return r;
  // kEnd or kFailed from a live source: it is gone. Drop it and schedule a reconnect.
  source_.reset();
  stats_.connected = false;
  ++stats_.disconnects;
  stats_.last_error = r.message.empty() ? "the source ended" : r.message;
  next_attempt_ = now + policy_.initial_delay;
  delay_ = std::max(policy_.initial_delay, std::chrono::milliseconds(1));
  return {ReadStatus::kRetryLater, description_ + ": disconnected (" + stats_.last_error + "); reconnecting",
          policy_.initial_delay};
}

}  // namespace sv::vision
