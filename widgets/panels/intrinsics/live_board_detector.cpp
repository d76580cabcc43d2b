#include "widgets/panels/intrinsics/live_board_detector.h"

#include <chrono>
#include <exception>

#include "widgets/core/queued_call.h"

namespace sv::widgets {

LiveBoardDetector::LiveBoardDetector(QObject* parent) : QObject(parent), thread_([this] { Run(); }) {}

LiveBoardDetector::~LiveBoardDetector() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LiveBoardDetector::Submit(std::shared_ptr<const LiveFrame> frame, const calibration::BoardSpec& board,
                               const calibration::DetectionOptions& options, std::optional<vision::CameraModel> lens) {
  if (!frame || frame->frame.bgr.empty()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending_) ++skipped_;
    pending_ = Job{std::move(frame), board, options, std::move(lens)};
  }
  wake_.notify_one();
}

std::shared_ptr<const LiveBoard> LiveBoardDetector::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

bool LiveBoardDetector::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return working_ || pending_.has_value();
}

int64_t LiveBoardDetector::detections() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return detections_;
}

int64_t LiveBoardDetector::skipped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return skipped_;
}

void LiveBoardDetector::Run() {
  std::optional<calibration::BoardSpec> pattern_board;
  std::unique_ptr<calibration::BoardPattern> pattern;
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      job = std::move(*pending_);
      pending_.reset();
      working_ = true;
    }
    auto out = std::make_shared<LiveBoard>();
    out->frame = job.frame;
    out->board = job.board;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      // The pattern (ChArUco's dictionary and board) is made again only when the board changes.
      if (!pattern || !pattern_board || pattern_board->Name() != job.board.Name() ||
          pattern_board->square_size_m != job.board.square_size_m || pattern_board->marker_size_m != job.board.marker_size_m ||
          pattern_board->dictionary != job.board.dictionary) {
        pattern = std::make_unique<calibration::BoardPattern>(job.board);
        pattern_board = job.board;
      }
      const vision::CameraModel* lens =
          job.lens && job.lens->image_size() == job.frame->frame.bgr.size() ? &*job.lens : nullptr;
      out->detection = calibration::DetectBoard(job.frame->frame.bgr, job.frame->frame.name, *pattern, job.options, std::nullopt, lens);
    } catch (const std::exception& e) {
      out->detection.status = calibration::ViewStatus::kNoBoard;
      out->detection.why = e.what();
    }
    out->detect_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = out;
      working_ = false;
      ++detections_;
    }
    // Queued to the UI thread; `this` lives there until the destructor has joined this thread.
    PostQueued(this, [this] { emit Detected(); });
  }
}

}  // namespace sv::widgets
