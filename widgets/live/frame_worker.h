#pragma once
// FrameWorker: the live thread (DESIGN.md, convention 8). It reads a FrameSource, runs the
// caller's Qt-free processing on each frame and writes the outcome into a mutex-guarded "latest"
// slot, then emits a cheap signal. The GUI takes the lock only to swap the result out, and draws
// outside it. Nothing here blocks the GUI: a reconnecting camera answers kRetryLater and the
// worker waits on its own thread, cancellably.
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "vision/io/frame_source.h"

namespace sv::widgets {

struct LiveResult {
  vision::Frame frame;
  cv::Mat annotated;      // what to show (the frame with overlays), BGR
  double process_ms = 0;  // time the processing callback took
  int64_t frames_read = 0;
};

class FrameWorker : public QObject {
  Q_OBJECT

 public:
  // Turns a frame into what the GUI shows; runs on the worker thread. Must not touch Qt widgets.
  // When it throws, the frame is shown unprocessed and the exception's message is a StatusChanged.
  using Process = std::function<cv::Mat(const vision::Frame&)>;

  FrameWorker(std::unique_ptr<vision::FrameSource> source, Process process, double max_fps = 30.0);
  ~FrameWorker() override;

  void Start();
  // Asks the thread to stop and joins it (returns within one frame or one retry slice).
  void Stop();
  bool running() const { return running_; }

  // The newest result since the last call, if any.
  std::optional<LiveResult> TakeLatest();

 signals:
  void ResultReady();
  void StatusChanged(QString status);  // "camera /dev/video0: reconnecting (...)", "end of recording"
  void Finished(QString why);

 private:
  void Run();

  std::unique_ptr<vision::FrameSource> source_;
  Process process_;
  double max_fps_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
  std::mutex mutex_;
  std::optional<LiveResult> latest_;
};

}  // namespace sv::widgets
