#pragma once
// ReconnectingSource keeps a live source alive across disconnects (paper: "the camera may
// disconnect and reconnect from the USB bus, such as possibly when the robot falls ... the image
// acquisition thread is designed in such a way that it can automatically detect a disconnect
// event and reconnect to the camera device").
//
// It wraps an opener. When the inner source fails (or reports its end) the source is dropped and
// re-opened with exponential back-off. Read() never sleeps: while waiting it answers kRetryLater
// with the time left, so the caller's thread stays responsive (and can be cancelled).
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "vision/core/result.h"
#include "vision/io/frame_source.h"

namespace sv::vision {

struct ReconnectPolicy {
  std::chrono::milliseconds initial_delay{100};  // wait after a disconnect before the first retry; [0, 60 s]
  std::chrono::milliseconds max_delay{2000};     // back-off cap; >= initial_delay, <= 60 s
  double factor = 2.0;                           // back-off growth per failed attempt; [1, 10]
  int max_attempts = 0;                          // consecutive failed opens before kFailed; 0: never give up
  bool Check(std::string* why = nullptr) const;
};

class ReconnectingSource final : public FrameSource {
 public:
  using Opener = std::function<Result<std::unique_ptr<FrameSource>>()>;
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  struct Stats {
    bool connected = false;
    int disconnects = 0;       // times a working source was lost
    int reconnects = 0;        // times it came back after a loss
    int failed_attempts = 0;   // opens that failed, in all
    std::string last_error;    // why the last open or read failed
  };

  ReconnectingSource(Opener opener, std::string description, ReconnectPolicy policy = {},
                     Clock clock = [] { return std::chrono::steady_clock::now(); });

  ReadResult Read(Frame& frame) override;
  std::string Describe() const override { return description_; }
  const Stats& stats() const { return stats_; }

 private:
  ReadResult Waiting(std::chrono::steady_clock::time_point now) const;

  Opener opener_;
  std::string description_;
  ReconnectPolicy policy_;
  Clock clock_;
  std::unique_ptr<FrameSource> source_;
  Stats stats_;
  std::chrono::milliseconds delay_;
  std::chrono::steady_clock::time_point next_attempt_{};
  int consecutive_failures_ = 0;
  bool ever_connected_ = false;
  int64_t index_ = 0;
};

}  // namespace sv::vision
