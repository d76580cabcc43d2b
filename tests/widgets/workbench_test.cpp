// The workbench driven through its widgets, as a user would (offscreen): tuning a colour with
// clicks, Shift+clicks and sliders, undo and redo, a parameter edit that changes the paused frame's
// detections, saving a config that the CLI then runs to the same detections, the transport, the
// UI thread's longest stall while the pipeline runs flat out, and the German interface.
#include <QDockWidget>
#include <QMenuBar>
#include <QScrollArea>
#include <QSpinBox>
#include <QTest>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <fstream>
#include <sstream>

#include "app/gui/main_window.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/widgets_test_support.h"
#include "vision/core/json.h"
#include "widgets/live/transport_bar.h"
#include "widgets/panels/colours/colours_panel.h"
#include "widgets/panels/parameters/parameters_panel.h"
#include "widgets/panels/pipeline/pipeline_panel.h"

namespace sv::app {
namespace {

using test::WaitFor;

class WorkbenchTest : public ::testing::Test {
 protected:
  void Open(const std::filesystem::path& input, const QString& config_path = {}) {
    MainWindow::Options o;
    o.remember = false;
    o.config_path = config_path;
    window_ = std::make_unique<MainWindow>(o);
    window_->resize(1300, 800);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->OpenInput(QString::fromStdString(input.string()), false, /*playing=*/false));
    ASSERT_TRUE(WaitFor([&] { return live()->current() != nullptr; }));
  }
  widgets::LiveController* live() const { return window_->live(); }
  // Waits until the shown frame was processed with the newest config.
  bool Settled() {
    return WaitFor([&] {
      const auto f = live()->current();
      return f && f->config_serial == live()->config_serial();
    });
  }
  cv::Mat Hsv() const {
    cv::Mat hsv;
    cv::cvtColor(live()->current()->frame.bgr, hsv, cv::COLOR_BGR2HSV);
    return hsv;
  }
  void Click(cv::Point px, Qt::KeyboardModifiers m = Qt::NoModifier) {
    QTest::mouseClick(window_->view(), Qt::LeftButton, m, window_->view()->ToWidget(QPointF(px.x, px.y)).toPoint());
  }
  std::unique_ptr<MainWindow> window_;
};

TEST_F(WorkbenchTest, ClicksGrowAndShiftClicksShrinkTheColourRangeAndTheMaskFollows) {
  Open(test::SmallRecording());
  ASSERT_TRUE(window_->ShowPanel("colours"));
  auto* colours = static_cast<widgets::ColoursPanel*>(window_->panel("colours"));
  ASSERT_EQ(colours->selected_class(), "green");  // field green selected at start
  ASSERT_EQ(window_->view()->interaction(), widgets::ImageView::Interaction::kPick);
  colours->radius()->setValue(0);  // exactly the clicked pixel
  const cv::Mat hsv = Hsv();
  const cv::Mat mask = live()->current()->trace.green_mask.clone();
  // A lit pixel outside the green range, away from the image's edges.
  cv::Point outside(-1, -1), inside(-1, -1);
  for (int y = 40; y < hsv.rows - 40 && (outside.x < 0 || inside.x < 0); y += 3)
    for (int x = 40; x < hsv.cols - 40; x += 3) {
      const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
      if (outside.x < 0 && !mask.at<uchar>(y, x) && p[2] > 60 && p[1] > 20) outside = {x, y};
      if (inside.x < 0 && mask.at<uchar>(y, x)) inside = {x, y};
    }
  ASSERT_GE(outside.x, 0);
  ASSERT_GE(inside.x, 0);
  const vision::HsvRange before = window_->config()->Range("green");
  ASSERT_FALSE(before.Contains(hsv.at<cv::Vec3b>(outside)));

  Click(outside);
  ASSERT_TRUE(Settled());
  const vision::HsvRange grown = window_->config()->Range("green");
  EXPECT_TRUE(grown.Contains(hsv.at<cv::Vec3b>(outside)));
  EXPECT_EQ(live()->current()->trace.green_mask.at<uchar>(outside), 255) << "the pipeline's mask follows the range";
  EXPECT_GT(window_->display()->changed_added(), 0);
  EXPECT_EQ(colours->tuning().Samples("green").positives.size(), 1u);

  Click(inside, Qt::ShiftModifier);
  ASSERT_TRUE(Settled());
  const vision::HsvRange shrunk = window_->config()->Range("green");
  EXPECT_FALSE(shrunk.Contains(hsv.at<cv::Vec3b>(inside)));
  EXPECT_TRUE(shrunk.Contains(hsv.at<cv::Vec3b>(outside))) << "the positive sample is kept";
  EXPECT_EQ(live()->current()->trace.green_mask.at<uchar>(inside), 0);
  EXPECT_GT(window_->display()->changed_removed(), 0);

  // Undo takes the range and the sample back together.
  window_->config()->undo_stack()->undo();
  ASSERT_TRUE(Settled());
  EXPECT_TRUE(window_->config()->Range("green").Contains(hsv.at<cv::Vec3b>(inside)));
  EXPECT_TRUE(colours->tuning().Samples("green").negatives.empty());
}

TEST_F(WorkbenchTest, ASliderEditUndoAndRedo) {
  Open(test::SmallRecording());
  ASSERT_TRUE(window_->ShowPanel("colours"));
  auto* colours = static_cast<widgets::ColoursPanel*>(window_->panel("colours"));
  const int h_min = window_->config()->Range("green").h_min;
  QSlider* s = colours->slider(0);
  s->setFocus();
  for (int i = 0; i < 5; ++i) QTest::keyClick(s, Qt::Key_Right);  // a drag is many small edits
  EXPECT_EQ(window_->config()->Range("green").h_min, h_min + 5);
  EXPECT_EQ(window_->config()->undo_stack()->count(), 1) << "one slider drag is one undo step";
  ASSERT_TRUE(Settled());
  const int green_after = cv::countNonZero(live()->current()->trace.green_mask);
  window_->config()->undo_stack()->undo();
  EXPECT_EQ(window_->config()->Range("green").h_min, h_min);
  EXPECT_EQ(s->value(), h_min) << "the slider follows the undo";
  ASSERT_TRUE(Settled());
  EXPECT_GE(cv::countNonZero(live()->current()->trace.green_mask), green_after);
  window_->config()->undo_stack()->redo();
  EXPECT_EQ(window_->config()->Range("green").h_min, h_min + 5);
  EXPECT_EQ(s->value(), h_min + 5);
}

TEST_F(WorkbenchTest, AParameterEditedInThePanelChangesThePausedFramesDetectionsAndTheSavedFileGivesTheCliTheSame) {
  test::ScratchDir dir;
  const QString config_path = QString::fromStdString((dir / "tuned.yaml").string());
  Open(test::SmallRecording(), config_path);
  // A frame with a field line that not every green check passed.
  int64_t frame = -1;
  for (int64_t i = 0; i < 8 && frame < 0; ++i) {
    live()->Seek(i);
    ASSERT_TRUE(WaitFor([&] { return live()->current()->frame.index == i; }));
    for (const auto& l : live()->current()->detections.lines)
      if (l.v_g < 20) frame = i;
  }
  ASSERT_GE(frame, 0) << "no frame with a field line not all of whose green checks pass in the test recording";
  int weakest_v_g = 1000;
  for (const auto& l : live()->current()->detections.lines) weakest_v_g = std::min(weakest_v_g, l.v_g);
  ASSERT_LT(weakest_v_g, 20);

  ASSERT_TRUE(window_->ShowPanel("parameters"));
  auto* params = static_cast<widgets::ParametersPanel*>(window_->panel("parameters"));
  const QModelIndex source = params->model()->IndexOf("field_lines.min_v_g");
  ASSERT_TRUE(source.isValid());
  const QModelIndex index = params->proxy()->mapFromSource(source);
  params->tree()->scrollTo(index);
  params->tree()->setCurrentIndex(index);
  params->tree()->edit(index);
  auto* editor = params->tree()->viewport()->findChild<QSpinBox*>();
  ASSERT_NE(editor, nullptr) << "the value column opens a spin box for an int";
  EXPECT_EQ(editor->maximum(), 100);
  editor->setValue(20);  // of 20: the green check now wants every point
  QTest::keyClick(editor, Qt::Key_Return);  // the delegate commits on the next turn of the event loop
  EXPECT_TRUE(WaitFor([&] { return window_->config()->config().field_lines.min_v_g == 20; }));
  ASSERT_TRUE(Settled());
  EXPECT_EQ(live()->current()->frame.index, frame);
  for (const auto& l : live()->current()->detections.lines) EXPECT_GE(l.v_g, 20) << "the paused frame was processed with the new value";
  EXPECT_TRUE(params->model()->data(source.siblingAtColumn(0), Qt::FontRole).value<QFont>().bold()) << "marked as changed";

  // Ctrl+S saves to the file the config came from, without asking.
  window_->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
  QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
  ASSERT_TRUE(std::filesystem::exists(dir / "tuned.yaml")) << window_->status_text().toStdString();
  EXPECT_FALSE(window_->config()->modified());
  auto back = vision::ReadPipelineConfig(dir / "tuned.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(vision::FormatPipelineConfig(back.value()), vision::FormatPipelineConfig(window_->config()->config()));

  // `detect --config` on that file gives the detections the GUI showed.
  const auto run = test::RunCli({"detect", test::SmallRecording().string(), "--out", (dir / "d.jsonl").string(), "--config",
                                 (dir / "tuned.yaml").string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream in(dir / "d.jsonl");
  std::string line;
  for (int64_t i = 0; i <= frame; ++i) ASSERT_TRUE(std::getline(in, line));
  auto cli = vision::Json::Parse(line);
  ASSERT_TRUE(cli.ok());
  vision::Json gui = vision::ToJson(live()->current()->detections);
  vision::Json cli_json = cli.value();
  gui.Set("stage_ms", vision::Json());  // the stages' times differ from run to run
  cli_json.Set("stage_ms", vision::Json());
  gui.Set("frame_name", vision::Json());
  cli_json.Set("frame_name", vision::Json());
  EXPECT_EQ(gui.Dump(), cli_json.Dump());
}

TEST_F(WorkbenchTest, TheTransportStepsAndSeeksToTheRightFrame) {
  Open(test::SmallRecording());
  window_->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
  auto at = [&](int64_t i) { return WaitFor([&] { return live()->current()->frame.index == i; }); };
  QTest::keyClick(window_.get(), Qt::Key_Right);
  ASSERT_TRUE(at(1)) << "Right steps forward";
  QTest::keyClick(window_.get(), Qt::Key_Right);
  ASSERT_TRUE(at(2));
  QTest::keyClick(window_.get(), Qt::Key_Left);
  ASSERT_TRUE(at(1)) << "Left steps back";
  window_->transport()->slider()->setValue(6);
  ASSERT_TRUE(at(6)) << "the slider seeks";
  EXPECT_TRUE(window_->transport()->position_label()->text().contains("7 / 8")) << window_->transport()->position_label()->text().toStdString();
  QTest::keyClick(window_.get(), Qt::Key_Space);
  ASSERT_TRUE(WaitFor([&] { return live()->status().playing; })) << "Space plays";
  QTest::keyClick(window_.get(), Qt::Key_Space);
  ASSERT_TRUE(WaitFor([&] { return !live()->status().playing; })) << "and pauses";
}

TEST_F(WorkbenchTest, TheUiThreadNeverStallsLongerThan50MsWhileThePipelineRunsFlatOut) {
  Open(test::DemoRecording());
  ASSERT_TRUE(window_->ShowPanel("pipeline"));  // its chart redraws too
  live()->SetSpeed(0);
  test::StallProbe probe;
  probe.Start();
  const int64_t shown = live()->frames_shown();
  live()->Play();
  test::WaitFor([] { return false; }, 4000);
#if defined(SV_SANITIZER_BUILD)
  // The instrumented pipeline is 10 to 20 times slower: the frames come, later.
  test::WaitFor([&] { return live()->frames_shown() - shown >= 20; }, 120000);
#endif
  probe.Stop();
  live()->Pause();
  const int64_t frames = live()->frames_shown() - shown;
  EXPECT_GE(frames, 20) << "the pipeline ran";
  EXPECT_GT(probe.ticks(), 200);
  SV_EXPECT_STALL_LE(probe.longest_ms(), 50.0) << "longest stall of the UI thread over " << frames << " frames";
  std::cout << "[ stall    ] longest UI-thread stall " << probe.longest_ms() << " ms over " << frames << " frames at full speed\n";
  auto* pipeline = static_cast<widgets::PipelinePanel*>(window_->panel("pipeline"));
  EXPECT_GT(pipeline->stats().frames(), 10u);
  EXPECT_TRUE(pipeline->Csv().startsWith("stage,min_ms"));
}

TEST_F(WorkbenchTest, SelectingADetectionHighlightsItAndOverlaysToggle) {
  Open(test::SmallRecording());
  ASSERT_TRUE(window_->ShowPanel("pipeline"));
  auto* pipeline = static_cast<widgets::PipelinePanel*>(window_->panel("pipeline"));
  ASSERT_TRUE(WaitFor([&] { return pipeline->detections().rowCount() > 0; }));
  pipeline->detections_view()->setCurrentIndex(pipeline->detections().index(0, 0));
  EXPECT_EQ(pipeline->detections().Row(0)->layer, vision::OverlayLayer::kFieldBoundary);
  vision::OverlayOptions o = window_->display()->overlay();
  o.field_boundary = false;
  window_->display()->SetOverlay(o);
  EXPECT_FALSE(window_->display()->overlay().field_boundary);
  window_->display()->SetMode(widgets::ViewMode::kUndistorted);
  EXPECT_EQ(window_->display()->composed().size(), QSize(640, 480));
  // A change of shapes alone keeps the undistorted picture as it was.
  const QImage undistorted = window_->display()->composed().copy();
  o.field_boundary = true;
  window_->display()->SetOverlay(o);
  EXPECT_EQ(window_->display()->composed(), undistorted);
  // A pixel of the undistorted view maps back into the frame near the centre unchanged.
  const auto centre = window_->display()->ToFramePixel(QPointF(320, 240));
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 320, 3);
  window_->display()->SetMode(widgets::ViewMode::kWhiteMask);
  window_->display()->SetMode(widgets::ViewMode::kEdges);
  EXPECT_FALSE(window_->display()->composed().isNull());

  // The same frame in the camera mode again: the picture is the frame's; with the Colours panel's
  // mask it is tinted, and once the mask is off it is the frame's again.
  window_->display()->SetMode(widgets::ViewMode::kCamera);
  const QImage plain = window_->display()->composed().copy();
  EXPECT_NE(plain, undistorted) << "the undistorted view is the frame undistorted";
  widgets::MaskOverlay mask;
  mask.colour_class = "green";
  mask.opacity = 0.8;
  window_->display()->SetMaskOverlay(mask);
  EXPECT_NE(window_->display()->composed(), plain) << "the green mask is tinted over the image";
  window_->display()->SetMaskOverlay(std::nullopt);
  EXPECT_EQ(window_->display()->composed(), plain) << "no tint left once the mask is off";
}

TEST_F(WorkbenchTest, TheInterfaceSpeaksGerman) {
  Open(test::SmallRecording());
  window_->SetLanguage("de");
  // Qt posts the LanguageChange events to the windows: they retranslate on the next turn.
  EXPECT_TRUE(WaitFor([&] { return window_->menuBar()->actions().at(0)->text() == QString("&Datei"); }));
  EXPECT_EQ(window_->panel("colours")->title(), QString("Farben"));
  auto* dock = window_->findChild<QDockWidget*>("dock_parameters");
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(dock->windowTitle(), QString("Parameter"));
  window_->SetLanguage("en");
  EXPECT_TRUE(WaitFor([&] { return window_->menuBar()->actions().at(0)->text() == QString("&File"); }));
  EXPECT_EQ(dock->windowTitle(), QString("Parameters"));
}

// A team member's laptop has 1366 px: a docked panel must leave the image most of the width, in
// either language (German words are longer).
TEST_F(WorkbenchTest, EveryPanelFitsBesideTheImageOnALaptopScreenInEitherLanguage) {
  Open(test::SmallRecording());
  for (const QString lang : {"en", "de"}) {
    window_->SetLanguage(lang);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);  // the panels retranslate
    QCoreApplication::processEvents();
    ASSERT_EQ(window_->panel("kinematics")->title(), lang == "de" ? QString("Kinematik") : QString("Kinematics"));
    for (const QString& id : window_->PanelIds()) {
      widgets::Panel* p = window_->panel(id);
      ASSERT_NE(p, nullptr);
      // The controls (inside the panel's scroll area, if it has one: a narrower dock clips them or
      // scrolls across).
      const auto* scroll = p->findChild<QScrollArea*>();
      const int width = (scroll && scroll->widget() ? scroll->widget() : p)->minimumSizeHint().width();
      EXPECT_LE(width, 480) << id.toStdString() << " in " << lang.toStdString();
      std::cout << "[ width    ] " << id.toStdString() << " (" << lang.toStdString() << "): at least " << width << " px\n";
    }
  }
  window_->SetLanguage("en");
}

}  // namespace
}  // namespace sv::app
