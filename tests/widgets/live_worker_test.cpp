// The live thread and its controller, without a window: the transport lands on the right frames,
// a config change while paused re-processes the same frame, a refused frame is shown with its
// reason, a camera's connection state is reported, and a live source can be recorded.
#include "widgets/live/live_worker.h"

#include <gtest/gtest.h>

#include "tests/support/fault_injecting_source.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/widgets_test_support.h"
#include "vision/io/recording.h"
#include "widgets/live/live_controller.h"

namespace sv::widgets {
namespace {

using test::WaitFor;

// Waits for the controller's current frame to be `index` (and, if given, of config `serial`).
bool LandsOn(LiveController& live, int64_t index, std::optional<uint64_t> serial = std::nullopt) {
  return WaitFor([&] {
    const auto f = live.current();
    return f && f->frame.index == index && (!serial || f->config_serial == *serial);
  });
}

TEST(LiveControllerTest, StepAndSeekLandOnTheRightFrame) {
  LiveController live(std::nullopt, {});
  ASSERT_TRUE(live.Open(QString::fromStdString(test::SmallRecording().string()), /*playing=*/false).isEmpty());
  ASSERT_TRUE(LandsOn(live, 0)) << "opened paused, the first frame is shown";
  EXPECT_EQ(live.frame_count(), 8);
  live.Step(1);
  ASSERT_TRUE(LandsOn(live, 1));
  live.Step(1);
  ASSERT_TRUE(LandsOn(live, 2));
  live.Step(-1);
  ASSERT_TRUE(LandsOn(live, 1));
  live.Seek(6);
  ASSERT_TRUE(LandsOn(live, 6));
  live.Seek(100);  // clamped to the last frame
  ASSERT_TRUE(LandsOn(live, 7));
  live.SetLoop(false);
  live.Step(1);  // at the end without loop: stays
  test::WaitFor([] { return false; }, 200);
  EXPECT_EQ(live.current()->frame.index, 7);
  live.SetLoop(true);
  live.Step(1);  // with loop: wraps to the start
  ASSERT_TRUE(LandsOn(live, 0));
  live.Step(-1);
  ASSERT_TRUE(LandsOn(live, 7));
  EXPECT_FALSE(live.status().playing);
}

TEST(LiveControllerTest, PlayingRunsThroughAndStopsAtTheEndWithoutLoop) {
  LiveController live(std::nullopt, {});
  live.SetLoop(false);
  live.SetSpeed(0);  // as fast as it goes
  ASSERT_TRUE(live.Open(QString::fromStdString(test::SmallRecording().string())).isEmpty());
  ASSERT_TRUE(WaitFor([&] { return live.status().at_end; }, 30000));
  EXPECT_FALSE(live.status().playing);
  EXPECT_EQ(live.current()->frame.index, 7);
  EXPECT_GE(live.frames_shown(), 2);  // results are coalesced when the UI is slower, never queued up
}

TEST(LiveControllerTest, AConfigChangeWhilePausedProcessesTheSameFrameAgain) {
  LiveController live(std::nullopt, {});
  ASSERT_TRUE(live.Open(QString::fromStdString(test::SmallRecording().string()), false).isEmpty());
  live.Seek(3);
  ASSERT_TRUE(LandsOn(live, 3));
  const int green_before = cv::countNonZero(live.current()->trace.green_mask);
  ASSERT_GT(green_before, 1000);
  vision::PipelineConfig c;
  c.green.h_min = 89;  // almost no hue left
  live.SetConfig(c);
  ASSERT_TRUE(LandsOn(live, 3, live.config_serial()));
  const auto f = live.current();
  EXPECT_TRUE(f->reprocessed);
  EXPECT_LT(cv::countNonZero(f->trace.green_mask), green_before / 10);
  EXPECT_FALSE(f->trace.stage_ms.empty());
}

// Frames with a pose that is not finite: the pipeline refuses them.
class NanPoseSource : public vision::FrameSource {
 public:
  vision::ReadResult Read(vision::Frame& f) override {
    if (n_ == 3) return {vision::ReadStatus::kEnd, "", {}};
    f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 120, 40));
    f.index = n_++;
    f.name = "nan#" + std::to_string(f.index);
    f.has_pose = true;
    f.ego_from_camera.matrix()(0, 3) = f.index == 1 ? std::nan("") : 0.0;
    return {vision::ReadStatus::kFrame, "", {}};
  }
  std::string Describe() const override { return "nan source"; }

 private:
  int n_ = 0;
};

TEST(LiveWorkerTest, AFrameThePipelineRefusesIsShownWithTheReasonAndTheThreadGoesOn) {
  vision::OpenedInput in;
  in.source = std::make_unique<NanPoseSource>();
  in.kind = vision::InputKind::kVideo;
  LiveWorker worker(std::move(in), vision::DefaultWideAngleCamera(), {}, 1.2);
  std::vector<std::shared_ptr<const LiveFrame>> seen;
  std::mutex m;
  std::atomic<bool> ended{false};
  LiveWorker::Callbacks cb;
  cb.result_ready = [&] {
    std::lock_guard<std::mutex> lock(m);
    if (auto f = worker.TakeLatest()) seen.push_back(f);
  };
  cb.status_changed = [&](const LiveStatus& s) { if (s.at_end) ended = true; };
  worker.SetSpeed(0);
  worker.Start(cb, true);
  ASSERT_TRUE(WaitFor([&] { return ended.load(); }));
  worker.RequestStop();
  worker.Join();
  std::lock_guard<std::mutex> lock(m);
  ASSERT_FALSE(seen.empty());
  bool refused = false, later = false;
  for (const auto& f : seen) {
    if (f->frame.index == 1) {
      refused = true;
      EXPECT_NE(f->refused.find("nan#1: the camera pose is not finite"), std::string::npos) << f->refused;
    }
    if (f->frame.index == 2) later = f->refused.empty();
  }
  EXPECT_TRUE(refused);
  EXPECT_TRUE(later) << "the frame after the refused one was processed";
}

TEST(LiveWorkerTest, ACameraReportsConnectingConnectedAndReconnecting) {
  int serial = 0;
  vision::ReconnectPolicy policy;
  policy.initial_delay = std::chrono::milliseconds(20);
  policy.max_delay = std::chrono::milliseconds(40);
  int opens = 0;
  vision::OpenedInput in;
  in.kind = vision::InputKind::kCamera;
  in.device = "/dev/video-test";
  in.source = std::make_unique<vision::ReconnectingSource>(
      [&]() -> vision::Result<std::unique_ptr<vision::FrameSource>> {
        if (++opens == 1) return vision::Error("not plugged in yet");
        test::FaultPlan plan;
        plan.frames_before_disconnect = 5;
        return std::unique_ptr<vision::FrameSource>(std::make_unique<test::FaultInjectingSource>(plan, &serial));
      },
      "camera /dev/video-test", policy);
  LiveWorker worker(std::move(in), std::nullopt, {}, 1.2);
  std::mutex m;
  std::vector<LiveStatus::Connection> states;
  LiveWorker::Callbacks cb;
  cb.result_ready = [&] { worker.TakeLatest(); };
  cb.status_changed = [&](const LiveStatus& s) {
    std::lock_guard<std::mutex> lock(m);
    if (states.empty() || states.back() != s.connection) states.push_back(s.connection);
  };
  EXPECT_EQ(worker.status().connection, LiveStatus::Connection::kConnecting);
  worker.Start(cb, true);
  ASSERT_TRUE(WaitFor([&] {
    std::lock_guard<std::mutex> lock(m);
    return std::count(states.begin(), states.end(), LiveStatus::Connection::kConnected) >= 2;
  }));
  worker.RequestStop();
  worker.Join();
  std::lock_guard<std::mutex> lock(m);
  using C = LiveStatus::Connection;
  ASSERT_GE(states.size(), 3u);
  EXPECT_EQ(states[0], C::kConnecting);
  EXPECT_EQ(states[1], C::kConnected);
  EXPECT_EQ(states[2], C::kReconnecting);
  EXPECT_NE(worker.status().message.find("/dev/video-test"), std::string::npos);
}

TEST(LiveWorkerTest, RecordingALiveSourceWritesARecordingFolder) {
  test::ScratchDir dir;
  int serial = 0;
  vision::OpenedInput in;
  in.kind = vision::InputKind::kCamera;
  in.source = std::make_unique<test::FaultInjectingSource>(test::FaultPlan{}, &serial);
  LiveWorker worker(std::move(in), std::nullopt, {}, 1.2);
  std::atomic<int64_t> recorded{0};
  LiveWorker::Callbacks cb;
  cb.result_ready = [&] { worker.TakeLatest(); };
  cb.status_changed = [&](const LiveStatus& s) { recorded = s.recorded_frames; };
  worker.StartRecording(dir / "rec");
  worker.Start(cb, true);
  ASSERT_TRUE(WaitFor([&] { return recorded >= 5; }));
  worker.StopRecording();
  ASSERT_TRUE(WaitFor([&] { return !worker.status().recording; }));
  worker.RequestStop();
  worker.Join();
  auto rec = vision::ReadRecording(dir / "rec");
  ASSERT_TRUE(rec.ok()) << rec.error();
  ASSERT_GE(rec->frames.size(), 5u);
  EXPECT_EQ(rec->camera.image_size(), cv::Size(4, 4));  // the stand-in of the frames' size
  for (size_t i = 1; i < rec->frames.size(); ++i) EXPECT_GT(rec->frames[i].stamp_s, rec->frames[i - 1].stamp_s);
  // A folder that already holds a recording is refused, and the reason reported.
  vision::OpenedInput again;
  again.kind = vision::InputKind::kCamera;
  again.source = std::make_unique<test::FaultInjectingSource>(test::FaultPlan{}, &serial);
  LiveWorker second(std::move(again), std::nullopt, {}, 1.2);
  std::atomic<bool> failed{false};
  LiveWorker::Callbacks cb2;
  cb2.result_ready = [&] { second.TakeLatest(); };
  cb2.status_changed = [&](const LiveStatus& s) { if (!s.recording_error.empty()) failed = true; };
  second.StartRecording(dir / "rec");
  second.Start(cb2, true);
  ASSERT_TRUE(WaitFor([&] { return failed.load(); }));
  EXPECT_NE(second.status().recording_error.find("already holds a recording"), std::string::npos);
}

}  // namespace
}  // namespace sv::widgets
