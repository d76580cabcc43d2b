#pragma once
// LiveBoardDetector: finds the calibration board in the live frames on a worker thread of its own,
// so the UI thread never waits for a detection (DESIGN.md, convention 8). Submit() hands it the
// newest frame; a frame that arrives while one is being detected replaces the one waiting, so a
// live view that the detector cannot keep up with skips detection frames, never the display. The
// result goes into a mutex-guarded slot and the UI thread is told by a queued call (Detected).
#include <QObject>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "calibration/board_detector.h"
#include "calibration/board_pattern.h"
#include "vision/camera/camera_model.h"
#include "widgets/live/live_frame.h"

namespace sv::widgets {

// One live frame's detection.
struct LiveBoard {
  std::shared_ptr<const LiveFrame> frame;  // the frame it was found in
  calibration::ViewDetection detection;
  calibration::BoardSpec board;            // the board it looked for
  double detect_ms = 0.0;
};

class LiveBoardDetector : public QObject {
  Q_OBJECT

 public:
  explicit LiveBoardDetector(QObject* parent = nullptr);
  ~LiveBoardDetector() override;

  // Detects `board` in the frame (replacing a frame still waiting). `lens`: a camera of the
  // frame's size to locate ChArUco corners through, or none.
  void Submit(std::shared_ptr<const LiveFrame> frame, const calibration::BoardSpec& board,
              const calibration::DetectionOptions& options, std::optional<vision::CameraModel> lens);
  // The newest detection (UI thread).
  std::shared_ptr<const LiveBoard> latest() const;
  bool busy() const;  // a frame waits or is being detected
  int64_t detections() const;  // detections run so far
  int64_t skipped() const;     // frames replaced before their detection began

 signals:
  void Detected();

 private:
  struct Job {
    std::shared_ptr<const LiveFrame> frame;
    calibration::BoardSpec board;
    calibration::DetectionOptions options;
    std::optional<vision::CameraModel> lens;
  };
  void Run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool working_ = false;
  bool stop_ = false;
  std::shared_ptr<const LiveBoard> latest_;
  int64_t detections_ = 0, skipped_ = 0;
  std::thread thread_;
};

}  // namespace sv::widgets
