#include "tests/support/fault_injecting_source.h"

namespace sv::test {

vision::ReadResult FaultInjectingSource::Read(vision::Frame& frame) {
  ++reads_;
  if (plan_.frames_before_disconnect >= 0 && delivered_ >= plan_.frames_before_disconnect)
    return {vision::ReadStatus::kFailed, "injected disconnect", {}};
  if (plan_.bad_frame_every > 0 && reads_ % plan_.bad_frame_every == 0)
    return {vision::ReadStatus::kBadFrame, "injected bad frame", {}};
  const bool empty = plan_.empty_frame_every > 0 && reads_ % plan_.empty_frame_every == 0;
  const bool resized = plan_.frames_before_resize >= 0 && delivered_ >= plan_.frames_before_resize;
  ++delivered_;
  const int serial = (*serial_)++;
  frame.bgr = empty ? cv::Mat() : cv::Mat(resized ? plan_.size_after_resize : plan_.size, CV_8UC3, cv::Scalar(serial % 256, 0, 0));
  frame.stamp_s = serial * 0.033;
  frame.name = "fault#" + std::to_string(serial);
  return {vision::ReadStatus::kFrame, "", {}};
}

}  // namespace sv::test
