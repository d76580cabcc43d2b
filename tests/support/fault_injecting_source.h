#pragma once
// A FrameSource that fails on command: for testing what sits on top of a camera (reconnects,
// the GUI's worker) without a camera. Frames are small solid images numbered by `serial`.
#include <memory>
#include <string>

#include "vision/io/frame_source.h"

namespace sv::test {

struct FaultPlan {
  int frames_before_disconnect = -1;  // deliver this many frames, then fail (-1: never)
  int bad_frame_every = 0;            // every n-th read is a kBadFrame (0: never)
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
