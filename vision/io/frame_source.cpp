#include "vision/io/frame_source.h"

namespace sv::vision {

const char* ToString(ReadStatus status) {
  switch (status) {
    case ReadStatus::kFrame: return "frame";
    case ReadStatus::kEnd: return "end";
    case ReadStatus::kBadFrame: return "bad frame";
    case ReadStatus::kRetryLater: return "retry later";
    case ReadStatus::kFailed: return "failed";
  }
  return "?";
}

}  // namespace sv::vision
