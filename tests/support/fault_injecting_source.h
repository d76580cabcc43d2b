#pragma once
// A FrameSource that fails on command: for testing what sits on top of a camera (reconnects,
// the GUI's worker) without a camera. Frames are solid images numbered by `serial`.
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "vision/io/frame_source.h"

namespace sv::test {

struct FaultPlan {
  int frames_before_disconnect = -1;  // deliver this many frames, then fail (-1: never)
  int bad_frame_every = 0;            // every n-th read is a kBadFrame (0: never)
  int empty_frame_every = 0;          // every n-th read delivers a frame with no pixels (0: never)
  cv::Size size{4, 4};                // the frames' size...
  int frames_before_resize = -1;      // ...until this many were delivered (-1: never), then
  cv::Size size_after_resize{8, 6};   // this one
};

class FaultInjectingSource final : public vision::FrameSource {
 public:
  FaultInjectingSource(FaultPlan plan, int* serial) : plan_(plan), serial_(serial) {}
  vision::ReadResult Read(vision::Frame& frame) override;
  std::string Describe() const override { return "fault-injecting source"; }

 private:
  FaultPlan plan_;
  int* serial_;  // global frame counter shared by all instances, so tests see continuity
  int delivered_ = 0;
  int reads_ = 0;
};

}  // namespace sv::test
