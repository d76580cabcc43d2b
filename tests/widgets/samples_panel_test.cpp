// The Samples panel driven through its widgets: a dragged box around a ball adds a positive that is
// ten samples on disk, undo and redo move them out and back, Shift+click on a candidate adds a
// negative, and training through the panel hands the new model to the running pipeline.
#include "widgets/panels/samples/samples_panel.h"

#include <QTest>
#include <gtest/gtest.h>

#include "app/gui/main_window.h"
#include "calibration/ball/ball_harvest.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/widgets_test_support.h"
#include "vision/synth/ground_truth.h"

namespace sv::app {
namespace {

using test::WaitFor;

int CropFiles(const std::filesystem::path& set) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(set / "crops")) n += e.path().extension() == ".png";
  return n;
}

TEST(SamplesPanelTest, ADraggedBoxIsTenSamplesOnDiskTrainingHandsTheModelToThePipeline) {
  test::ScratchDir dir;
  MainWindow::Options o;
  o.remember = false;
  MainWindow w(o);
  w.resize(1300, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const auto truth = vision::ReadGroundTruth(test::SmallRecording().string());
  ASSERT_TRUE(truth.ok()) << truth.error();
  // A frame with a ball seen well.
  int64_t frame = -1;
  vision::TruthBall ball;
  for (const auto& t : truth.value())
    for (const auto& b : t.balls)
      if (frame < 0 && b.projected && b.visible_fraction > 0.9 && b.radius_px > 8) {
        frame = t.index;
        ball = b;
      }
  ASSERT_GE(frame, 0) << "no well-seen ball in the test recording";
  ASSERT_TRUE(w.OpenInput(QString::fromStdString(test::SmallRecording().string()), false, false));
  w.live()->Seek(frame);
  ASSERT_TRUE(WaitFor([&] { return w.live()->current() && w.live()->current()->frame.index == frame; }));
  ASSERT_TRUE(w.ShowPanel("samples"));
  auto* panel = static_cast<widgets::SamplesPanel*>(w.panel("samples"));
  ASSERT_TRUE(panel->OpenSet(QString::fromStdString((dir / "set").string())).isEmpty());
  ASSERT_EQ(w.view()->interaction(), widgets::ImageView::Interaction::kPick);

  // Drag a box around the ball.
  const QPointF c(ball.center_px.x(), ball.center_px.y());
  const QPointF r(ball.radius_px, ball.radius_px);
  const QPoint a = w.view()->ToWidget(c - r).toPoint(), b = w.view()->ToWidget(c + r).toPoint();
  QTest::mousePress(w.view(), Qt::LeftButton, Qt::NoModifier, a);
  QTest::mouseMove(w.view(), (a + b) / 2);
  QTest::mouseMove(w.view(), b);
  QTest::mouseRelease(w.view(), Qt::LeftButton, Qt::NoModifier, b);
  const calibration::SampleSet* set = panel->collector()->set();
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->Count(calibration::SampleLabel::kPositive), 10);
  EXPECT_EQ(set->Count(calibration::SampleLabel::kPositive, false), 1);
  EXPECT_EQ(CropFiles(dir / "set"), 10);
  EXPECT_EQ(panel->collector()->last_positive().size(), 10u);
  const auto* original = set->Find(panel->collector()->last_positive().front());
  ASSERT_NE(original, nullptr);
  EXPECT_NEAR(original->box.x + original->box.width / 2.0, c.x(), 3);
  EXPECT_NEAR(original->box.width, 2 * ball.radius_px, 4);

  // Undo takes the ten away, files included; redo brings them back.
  panel->undo_stack()->undo();
  EXPECT_EQ(set->Count(calibration::SampleLabel::kPositive), 0);
  EXPECT_EQ(CropFiles(dir / "set"), 0);
  panel->undo_stack()->redo();
  EXPECT_EQ(set->Count(calibration::SampleLabel::kPositive), 10);
  EXPECT_EQ(CropFiles(dir / "set"), 10);

  // Shift+click on a candidate that is no ball: a negative.
  const auto& cands = w.live()->current()->detections.ball_candidates;
  for (const auto& cand : cands)
    if ((cand.center_px - ball.center_px).norm() > 3 * ball.radius_px) {
      QTest::mouseClick(w.view(), Qt::LeftButton, Qt::ShiftModifier, w.view()->ToWidget(QPointF(cand.center_px.x(), cand.center_px.y())).toPoint());
      EXPECT_EQ(set->Count(calibration::SampleLabel::kNegative), 1);
      break;
    }

  // A small set to train on: the recording's balls and candidates, harvested into the same set.
  calibration::SampleSet& mutable_set = const_cast<calibration::SampleSet&>(*set);
  calibration::HarvestOptions h;
  ASSERT_TRUE(calibration::HarvestBallSamples(test::SmallRecording(), mutable_set, w.config()->config(), h).ok());
  ASSERT_TRUE(mutable_set.AugmentAll().ok());
  emit panel->collector()->Changed();
  ASSERT_GT(set->Count(calibration::SampleLabel::kNegative), 5);

  test::StallProbe probe;
  probe.Start();
  QTest::mouseClick(panel->train_button(), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return panel->collector()->last_training().has_value(); }, 120000));
  probe.Stop();
  const auto& t = *panel->collector()->last_training();
  ASSERT_EQ(t.status, calibration::BallTrainingResult::Status::kTrained) << t.message;
  SV_EXPECT_STALL_LE(probe.longest_ms(), 50.0) << "the UI thread stalled during training";
  // The running pipeline has the new model and processed the paused frame again with it.
  EXPECT_EQ(w.live()->config().ball_model, t.model);
  ASSERT_TRUE(WaitFor([&] { return w.live()->current()->config_serial == w.live()->config_serial(); }));
  EXPECT_EQ(w.live()->current()->frame.index, frame);
  // Undo in the config's history gives the pipeline its previous model back.
  w.config()->undo_stack()->undo();
  EXPECT_NE(w.live()->config().ball_model, t.model);
}

TEST(SamplesPanelTest, CancellingTrainingKeepsThePipelinesModel) {
  test::ScratchDir dir;
  MainWindow::Options o;
  o.remember = false;
  MainWindow w(o);
  w.show();
  ASSERT_TRUE(w.OpenInput(QString::fromStdString(test::SmallRecording().string()), false, false));
  ASSERT_TRUE(w.ShowPanel("samples"));
  auto* panel = static_cast<widgets::SamplesPanel*>(w.panel("samples"));
  ASSERT_TRUE(panel->OpenSet(QString::fromStdString((dir / "set").string())).isEmpty());
  calibration::SampleSet& set = const_cast<calibration::SampleSet&>(*panel->collector()->set());
  ASSERT_TRUE(calibration::HarvestBallSamples(test::SmallRecording(), set, w.config()->config(), {}).ok());
  ASSERT_TRUE(set.AugmentAll().ok());
  const auto before = w.live()->config().ball_model;
  panel->Train();
  panel->collector()->CancelTraining();
  ASSERT_TRUE(WaitFor([&] { return panel->collector()->last_training().has_value(); }, 120000));
  const auto status = panel->collector()->last_training()->status;
  if (status == calibration::BallTrainingResult::Status::kTrained) GTEST_SKIP() << "training finished before the cancel was seen";
  EXPECT_EQ(status, calibration::BallTrainingResult::Status::kCancelled);
  EXPECT_EQ(w.live()->config().ball_model, before);
  EXPECT_TRUE(panel->train_button()->isEnabled());
}

}  // namespace
}  // namespace sv::app
