#pragma once
// FrameSource: where frames come from (an image folder, a video file, a live V4L2 camera).
// Read() never blocks for long and never throws on bad data: every outcome is a ReadResult the
// caller (the GUI's worker, the CLI loop) acts on.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "vision/io/frame.h"

namespace sv::vision {

enum class ReadStatus {
  kFrame,       // `frame` holds a new frame
  kEnd,         // the source is exhausted (files); nothing more will come
  kBadFrame,    // one frame could not be read (a corrupt image): `message` says which; read on
  kRetryLater,  // nothing now (a camera reconnecting): try again after `retry_after`
  kFailed,      // the source cannot produce frames (cannot open): `message` says why
};
const char* ToString(ReadStatus status);

struct ReadResult {
  ReadStatus status = ReadStatus::kFailed;
  std::string message;
  std::chrono::milliseconds retry_after{0};
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual ReadResult Read(Frame& frame) = 0;
  // "folder /path (120 images)", "camera /dev/video0": for status lines.
  virtual std::string Describe() const = 0;

  // Sources over files can be positioned (the GUI's seek slider and step back); live ones cannot.
  // The number of frames, when the source knows it and can Seek; nullopt for live sources.
  virtual std::optional<int64_t> FrameCount() const { return std::nullopt; }
  // The next Read returns frame `index` (0-based, < FrameCount()); false, and no change, when the
  // source cannot seek or the index is out of range.
  virtual bool Seek(int64_t /*index*/) { return false; }
  bool seekable() const { return FrameCount().has_value(); }
};

}  // namespace sv::vision
