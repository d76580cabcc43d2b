#include "widgets/live/frame_worker.h"

#include <chrono>
#include <exception>

namespace sv::widgets {

FrameWorker::FrameWorker(std::unique_ptr<vision::FrameSource> source, Process process, double max_fps)
    : source_(std::move(source)), process_(std::move(process)), max_fps_(max_fps) {}

FrameWorker::~FrameWorker() { Stop(); }

void FrameWorker::Start() {
  if (running_) return;
  stop_ = false;
  running_ = true;
  thread_ = std::thread([this] { Run(); });
}

void FrameWorker::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  running_ = false;
}

std::optional<LiveResult> FrameWorker::TakeLatest() {
  std::optional<LiveResult> out;
  std::lock_guard<std::mutex> lock(mutex_);
  out.swap(latest_);
  return out;
}

void FrameWorker::Run() {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration<double>(1.0 / max_fps_);
  int64_t frames = 0;
  QString why = tr("stopped");
  auto sleep_cancellably = [this](std::chrono::duration<double> d) {
    const auto until = Clock::now() + d;
    while (!stop_ && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  };
  while (!stop_) {
    const auto start = Clock::now();
    vision::Frame frame;
    const vision::ReadResult r = source_->Read(frame);
    if (r.status == vision::ReadStatus::kEnd) { why = tr("end of %1").arg(QString::fromStdString(source_->Describe())); break; }
    if (r.status == vision::ReadStatus::kFailed) { why = QString::fromStdString(r.message); break; }
    if (r.status == vision::ReadStatus::kRetryLater || r.status == vision::ReadStatus::kBadFrame) {
      emit StatusChanged(QString::fromStdString(r.message));
      sleep_cancellably(r.status == vision::ReadStatus::kRetryLater ? std::chrono::duration<double>(r.retry_after)
                                                                     : std::chrono::duration<double>(0.0));
      continue;
    }
    LiveResult result;
    const auto t0 = Clock::now();
    // A stage that refuses a frame (a pose that is not finite, say) must not end the thread, and
    // with it the program: the frame is shown as it is and the reason in the status line.
    try {
      result.annotated = process_ ? process_(frame) : frame.bgr;
    } catch (const std::exception& e) {
      result.annotated = frame.bgr;
      emit StatusChanged(QString::fromStdString(e.what()));
    }
    result.process_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    result.frame = std::move(frame);
    result.frames_read = ++frames;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = std::move(result);
    }
    emit ResultReady();
    sleep_cancellably(period - (Clock::now() - start));
  }
  running_ = false;
  emit Finished(why);
}

}  // namespace sv::widgets
