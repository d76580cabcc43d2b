#pragma once
// LiveFrame: one processed frame as the live worker hands it to the GUI: the frame, what the
// pipeline found in it, its trace (masks, edges, stage times) and where it stands in its source.
// Immutable once published (shared as std::shared_ptr<const LiveFrame>).
#include <cstdint>
#include <optional>
#include <string>

#include "vision/camera/camera.h"
#include "vision/io/frame.h"
#include "vision/percepts/detections.h"
#include "vision/pipeline/pipeline_trace.h"

namespace sv::widgets {

struct LiveFrame {
  vision::Frame frame;
  vision::Detections detections;
  vision::PipelineTrace trace;
  std::optional<vision::Camera> camera;  // the camera the pipeline used for this frame's size
  bool stand_in = false;                 // that camera is the pinhole stand-in (no calibration for this size)
  double process_ms = 0;                 // the Process call's wall time
  std::optional<int64_t> frame_count;    // frames in the source, when it is seekable
  uint64_t config_serial = 0;            // which config (LiveWorker::SetConfig) produced this
  uint64_t sequence = 0;                 // increases with every published result
  bool reprocessed = false;              // the same frame as the last result, processed again (a config change)
  std::string refused;                   // the pipeline refused the frame: why (the detections are then empty)
};

// What the worker is doing, for the transport bar and the status line.
struct LiveStatus {
  enum class Connection {
    kFile,          // a recording, a folder or a video: no connection to speak of
    kConnecting,    // a camera not opened yet
    kConnected,
    kReconnecting,  // a camera that was lost
    kFailed,        // the source cannot produce frames
  };
  bool playing = false;
  bool at_end = false;             // a file source reached its end (and does not loop)
  Connection connection = Connection::kFile;
  std::string message;             // the last noteworthy event ("frames/000012.png: cannot decode image")
  bool recording = false;
  int64_t recorded_frames = 0;
  std::string recording_folder;
  std::string recording_error;     // why recording stopped, if it failed
};

}  // namespace sv::widgets
