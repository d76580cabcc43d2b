// The GUI's live thread: a processing step that throws on a frame is reported in the status line
// and the frame is still shown; the thread goes on to the next frame and ends normally.
#include "widgets/live/frame_worker.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include <QCoreApplication>
#include <gtest/gtest.h>

namespace sv::widgets {
namespace {

// Two 4x4 frames, then the end.
class TwoFrames : public vision::FrameSource {
 public:
  vision::ReadResult Read(vision::Frame& frame) override {
    if (read_ == 2) return {vision::ReadStatus::kEnd, "", {}};
    frame.bgr = cv::Mat(4, 4, CV_8UC3, cv::Scalar(10, 20, 30));
    frame.index = read_++;
    frame.name = "frame " + std::to_string(frame.index);
    return {vision::ReadStatus::kFrame, "", {}};
  }
  std::string Describe() const override { return "two frames"; }

 private:
  int read_ = 0;
};

TEST(FrameWorkerTest, AFrameThatTheProcessingRefusesIsShownAndItsReasonReported) {
  int argc = 1;
  char name[] = "frame_worker_test";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  std::vector<int64_t> processed;
  FrameWorker worker(
      std::make_unique<TwoFrames>(),
      [&](const vision::Frame& f) -> cv::Mat {
        processed.push_back(f.index);
        if (f.index == 0) throw std::runtime_error(f.name + ": the camera pose is not finite");
        return cv::Mat(4, 4, CV_8UC3, cv::Scalar(0, 0, 255));
      },
      1000.0);
  std::mutex m;
  std::vector<QString> statuses;
  std::atomic<bool> finished{false};
  QObject::connect(&worker, &FrameWorker::StatusChanged, [&](const QString& s) {
    std::lock_guard<std::mutex> lock(m);
    statuses.push_back(s);
  });
  QObject::connect(&worker, &FrameWorker::Finished, [&](const QString&) { finished = true; });
  worker.Start();
  for (int k = 0; k < 500 && !finished; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  worker.Stop();
  ASSERT_TRUE(finished) << "the worker did not reach the end of the source";
  EXPECT_EQ(processed, (std::vector<int64_t>{0, 1}));  // it went on after the refused frame
  {
    std::lock_guard<std::mutex> lock(m);
    ASSERT_FALSE(statuses.empty());
    EXPECT_TRUE(statuses.front().contains("frame 0: the camera pose is not finite")) << statuses.front().toStdString();
  }
  const auto latest = worker.TakeLatest();
  ASSERT_TRUE(latest.has_value());
  EXPECT_EQ(latest->frames_read, 2);
  EXPECT_EQ(latest->annotated.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));  // the second frame, processed
}

}  // namespace
}  // namespace sv::widgets
