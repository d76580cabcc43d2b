// Auto-capture in the Intrinsics panel. Through the widgets (offscreen): a rendered sequence of a
// 9x6 board through a known lens, a folder of images played as the live input one frame at a time,
// with the board held still, moved to a new pose and held still, then moved a little and brought
// back to that pose and held still again: exactly one capture per new pose, none while the board
// moves, none for the repeated pose; a board still over enough frames waits out the still time on
// the panel's clock; the checkbox is off by default and nothing is captured then.
// The decision alone (AutoCapture, Qt-free): the still window in detections and in seconds, new
// coverage and a new pose.
#include <QApplication>
#include <QElapsedTimer>
#include <QTest>
#include <gtest/gtest.h>

#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "app/gui/main_window.h"
#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/intrinsics_test_support.h"
#include "tests/widgets/widgets_test_support.h"
#include "widgets/panels/intrinsics/auto_capture.h"
#include "widgets/panels/intrinsics/intrinsics_panel.h"

namespace sv::app {
namespace {

namespace fs = std::filesystem;
using test::WaitFor;
using widgets::AutoCapture;
using widgets::AutoCaptureDecision;
using widgets::AutoCaptureOptions;

Eigen::Isometry3d Between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double f) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::Quaterniond(a.linear()).slerp(f, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  p.translation() = (1 - f) * a.translation() + f * b.translation();
  return p;
}

// What each frame of the sequence is: held still (at pose A or B) or moving.
struct Step {
  Eigen::Isometry3d pose;
  const char* what;
};

class IntrinsicsAutoCaptureTest : public test::IntrinsicsWindowTest {
 protected:
  // Renders the steps into a folder, frame_00.png ...
  fs::path Render(const std::vector<Step>& steps) {
    const fs::path folder = dir_ / "sequence";
    fs::create_directories(folder);
    const calibration::BoardRenderer renderer(test::SmallLens(), calibration::BoardSpec{});
    for (size_t i = 0; i < steps.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%02zu.png", i);
      cv::imwrite((folder / name).string(), renderer.Render(steps[i].pose, static_cast<uint32_t>(100 + i)));
    }
    return folder;
  }
  // Opens the folder paused and steps through it, waiting for each frame's detection to be
  // judged; returns the number of views after each frame.
  // `before_step(i)`, when given, runs before frame i (i > 0) is stepped to.
  std::vector<size_t> Play(const fs::path& folder, size_t frames, const std::function<void(size_t)>& before_step = {}) {
    std::vector<size_t> counts;
    EXPECT_TRUE(window_->OpenInput(QString::fromStdString(folder.string()), false, /*playing=*/false));
    EXPECT_TRUE(WaitFor([&] { return window_->live()->current() != nullptr; }));
    EXPECT_TRUE(window_->ShowPanel("intrinsics"));
    for (size_t i = 0; i < frames; ++i) {
      if (i > 0) {
        if (before_step) before_step(i);
        window_->live()->Step(1);
        EXPECT_TRUE(WaitFor([&] { return window_->live()->current() && window_->live()->current()->frame.index == static_cast<int64_t>(i); }))
            << "frame " << i;
      }
      EXPECT_TRUE(WaitFor([&] {
        const auto b = controller()->live_board();
        return b && b->frame && b->frame->frame.index == static_cast<int64_t>(i);
      })) << "the detection of frame " << i;
      if (controller()->auto_capture()) {  // and its judgement (queued after the detection)
        EXPECT_TRUE(WaitFor([&] {
          const auto& f = controller()->auto_judged_frame();
          return f && f->frame.index == static_cast<int64_t>(i);
        })) << "the judgement of frame " << i;
      }
      counts.push_back(controller()->views().size());
    }
    return counts;
  }

  test::ScratchDir dir_;
};

// A: the first planned pose; B another one, far from it in the image.
std::vector<Step> Sequence() {
  const calibration::BoardRenderer renderer(test::SmallLens(), calibration::BoardSpec{});
  const auto poses = calibration::PlanCalibrationPoses(renderer, 8, 7);
  const Eigen::Isometry3d a = poses.at(0), b = poses.at(1);
  std::vector<Step> s;
  for (int i = 0; i < 6; ++i) s.push_back({a, "still A"});
  for (double f : {0.2, 0.4, 0.6, 0.8}) s.push_back({Between(a, b, f), "moving"});
  for (int i = 0; i < 6; ++i) s.push_back({b, "still B"});
  for (double f : {0.85, 0.7, 0.85}) s.push_back({Between(a, b, f), "moving"});
  for (int i = 0; i < 6; ++i) s.push_back({b, "still B again"});
  return s;
}

TEST_F(IntrinsicsAutoCaptureTest, CapturesOncePerNewPoseNoneWhileMovingNoneForTheRepeatedPose) {
  const std::vector<Step> steps = Sequence();
  const fs::path folder = Render(steps);
  ASSERT_FALSE(panel_->auto_capture()->isChecked()) << "auto-capture is off by default";
  ASSERT_FALSE(controller()->auto_capture());
  panel_->auto_capture()->click();  // the dock may be scrolled: click() as a user's click
  ASSERT_TRUE(panel_->auto_capture()->isChecked());
  ASSERT_TRUE(controller()->auto_capture());
  // Still over 4 detections, whatever time they took (the frames are stepped one by one).
  AutoCaptureOptions o = controller()->auto_capture_options();
  o.still_detections = 4;
  o.still_seconds = 0.0;
  controller()->SetAutoCaptureOptions(o);
  int flashes = 0;
  QObject::connect(controller(), &widgets::IntrinsicsController::Captured, [&](int) { ++flashes; });

  const std::vector<size_t> counts = Play(folder, steps.size());
  ASSERT_EQ(counts.size(), steps.size());
  // Frame by frame: the count rises once in A's still run (at its 4th still frame), once in B's,
  // never while moving, never in B's second still run.
  for (size_t i = 0; i < steps.size(); ++i) {
    const size_t expected = i < 3 ? 0 : i < 13 ? 1 : 2;
    EXPECT_EQ(counts[i], expected) << "frame " << i << " (" << steps[i].what << ")";
  }
  ASSERT_EQ(controller()->views().size(), 2u);
  EXPECT_EQ(controller()->auto_captures(), 2);
  EXPECT_EQ(flashes, 2);
  EXPECT_EQ(controller()->views()[0]->frame_index, 3);
  EXPECT_EQ(controller()->views()[1]->frame_index, 13);
  EXPECT_TRUE(panel_->count_label()->text().contains(QStringLiteral("2"))) << panel_->count_label()->text().toStdString();
  EXPECT_EQ(controller()->auto_capture_state().state, AutoCaptureDecision::State::kKnown);
  EXPECT_FALSE(panel_->auto_status()->text().isEmpty());
  // Undoable like any capture.
  panel_->undo_stack()->undo();
  EXPECT_EQ(controller()->views().size(), 1u);
}

// The still time, on the panel's own clock: a board held still over enough detections is not
// taken before it has been still for still_seconds; the first detection after that takes it.
TEST_F(IntrinsicsAutoCaptureTest, WaitsTheStillTimeOnItsClockBeforeCapturing) {
  const std::vector<Step> steps = Sequence();
  const fs::path folder = Render(std::vector<Step>(steps.begin(), steps.begin() + 5));  // still A
  panel_->auto_capture()->click();
  AutoCaptureOptions o = controller()->auto_capture_options();
  o.still_detections = 2;
  o.still_seconds = 3.0;  // far longer than stepping three frames takes
  controller()->SetAutoCaptureOptions(o);
  QElapsedTimer clock;
  qint64 quick_ms = -1;
  const std::vector<size_t> counts = Play(folder, 5, [&](size_t i) {
    if (i == 1) clock.start();
    if (i == 3) {
      quick_ms = clock.elapsed();  // frames 1 and 2 stepped at once
      QTest::qWait(3200);          // then held still past the still time
    }
  });
  ASSERT_EQ(counts.size(), 5u);
  ASSERT_LT(quick_ms, 2500) << "stepping two frames took longer than the still time leaves room for";
  // Still over 2 detections from frame 1 on, but not for 3 s: nothing until frame 3, taken there.
  EXPECT_EQ(counts[0], 0u);
  EXPECT_EQ(counts[1], 0u);
  EXPECT_EQ(counts[2], 0u);
  EXPECT_EQ(counts[3], 1u);
  EXPECT_EQ(counts[4], 1u) << "held where it was taken: no second capture";
  ASSERT_EQ(controller()->views().size(), 1u);
  EXPECT_EQ(controller()->views()[0]->frame_index, 3);
}

TEST_F(IntrinsicsAutoCaptureTest, OffByDefaultCapturesNothing) {
  const std::vector<Step> steps = Sequence();
  const fs::path folder = Render(std::vector<Step>(steps.begin(), steps.begin() + 8));
  const std::vector<size_t> counts = Play(folder, 8);
  for (size_t c : counts) EXPECT_EQ(c, 0u);
}

// ---- the decision alone ----

calibration::BoardView Grid(double x0, double y0, double step, double jitter = 0.0, uint32_t seed = 1) {
  std::vector<cv::Point2f> corners;
  uint32_t r = seed;
  auto noise = [&] {
    r = r * 1664525u + 1013904223u;
    return jitter * ((r >> 8) / double(1 << 24) - 0.5);
  };
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 9; ++x)
      corners.emplace_back(static_cast<float>(x0 + x * step + noise()), static_cast<float>(y0 + y * step + noise()));
  return calibration::CompleteView("v", {640, 480}, std::move(corners));
}

TEST(IntrinsicsAutoCapture, StillOverDetectionsAndSecondsThenNewOnly) {
  AutoCaptureOptions o;
  o.still_detections = 3;
  o.still_seconds = 0.5;
  o.still_rms_px = 1.5;
  AutoCapture a(o);
  const calibration::BoardSpec board;
  calibration::Coverage none;
  auto observe = [&](const calibration::BoardView& v, double at, const calibration::Coverage& c) { return a.Observe(&v, at, board, c); };
  // 3 still detections in 0.2 s are not enough; still at 0.5 s they are.
  double t = 0.0;
  for (int i = 0; i < 3; ++i, t += 0.1) EXPECT_FALSE(observe(Grid(100, 100, 30, 0.5, i + 1), t, none).capture());
  EXPECT_EQ(a.last().state, AutoCaptureDecision::State::kMoving);
  AutoCaptureDecision d;
  for (int i = 3; i < 6 && !d.capture(); ++i, t += 0.1) d = observe(Grid(100, 100, 30, 0.5, i + 1), t, none);
  EXPECT_TRUE(d.capture());
  EXPECT_LT(d.motion_px, 1.5);
  EXPECT_GT(d.new_cells, 0);
  // The captured view's coverage: held there, it is known; moving, it is moving.
  const calibration::Coverage one = calibration::ComputeCoverage({Grid(100, 100, 30)}, board);
  for (int i = 0; i < 8; ++i, t += 0.1) EXPECT_FALSE(observe(Grid(100, 100, 30, 0.5, 50 + i), t, one).capture());
  EXPECT_EQ(a.last().state, AutoCaptureDecision::State::kKnown);
  EXPECT_EQ(a.last().new_cells, 0);
  EXPECT_LT(a.last().pose_change, 0.05);
  for (int i = 1; i <= 4; ++i, t += 0.1) {
    EXPECT_FALSE(observe(Grid(100 + 10 * i, 100, 30), t, one).capture());
    EXPECT_EQ(a.last().state, AutoCaptureDecision::State::kMoving);
  }
  // No board: the count starts again.
  EXPECT_EQ(a.Observe(nullptr, t, board, one).state, AutoCaptureDecision::State::kNoBoard);
  // Elsewhere (new cells), still for long enough: taken.
  bool taken = false;
  for (int i = 0; i < 8 && !taken; ++i, t += 0.1) taken = observe(Grid(330, 230, 30, 0.5, 80 + i), t, one).capture();
  EXPECT_TRUE(taken);
  // The parts.
  EXPECT_NEAR(*AutoCapture::MotionRms(Grid(0, 0, 10), Grid(3, 4, 10)), 5.0, 1e-5);
  EXPECT_EQ(AutoCapture::NewCells(Grid(100, 100, 30), one), 0);
  EXPECT_GT(AutoCapture::PoseChange(Grid(330, 230, 30), board, one), 0.2);
}

}  // namespace
}  // namespace sv::app
