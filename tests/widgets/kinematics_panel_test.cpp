// The Kinematics panel driven through its widgets, as a user would (offscreen), on a recording
// rendered with a robot whose torso-camera offset is off by about 2 cm and 2 degrees: clicks in
// the image at the true pixels of field features (refined in the magnifier) and on the field
// diagram near them (snapped), on three frames with different head poses; both solvers find the
// offset within 1 cm and 0.3 deg; a 40 px mis-click is the worst residual and Ceres' robust loss
// keeps the bounds, deleting it gets squared loss back within them; the exported samples.json
// gives the same offsets with `soccer-vision-cli calibrate-kinematics`; the lines drawn with the
// result lie on the field; the UI thread keeps running through a long solve, which Cancel stops;
// "From field lines" gives what `calibrate-lines` gives (its rotation within 0.3 deg); undo; the
// question on close.
#include <QApplication>
#include <QMessageBox>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>
#include <iostream>

#include "app/gui/main_window.h"
#include "calibration/correspondence_file.h"
#include "calibration/synthetic_samples.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/kinematics_test_support.h"
#include "tests/widgets/widgets_test_support.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"
#include "vision/core/json.h"
#include "widgets/panels/kinematics/kinematics_panel.h"

namespace sv::app {
namespace {

namespace fs = std::filesystem;
using test::WaitFor;

class KinematicsPanelTest : public ::testing::Test {
 protected:
  void Open(const fs::path& input) {
    MainWindow::Options o;
    o.remember = false;
    window_ = std::make_unique<MainWindow>(o);
    window_->resize(1500, 950);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->OpenInput(QString::fromStdString(input.string()), false, /*playing=*/false));
    ASSERT_TRUE(WaitFor([&] { return live()->current() != nullptr; }));
    ASSERT_TRUE(window_->ShowPanel("kinematics"));
    panel_ = static_cast<widgets::KinematicsPanel*>(window_->panel("kinematics"));
    ASSERT_NE(panel_, nullptr);
    ASSERT_EQ(window_->view()->interaction(), widgets::ImageView::Interaction::kPick);
    panel_->magnifier()->SetZoom(16);
    QApplication::processEvents();
  }
  // The offset recording, calibrated from zero offsets (the recording's robot.yaml holds the truth).
  void OpenOffsetRecording() {
    Open(test::OffsetRecording().folder);
    ASSERT_EQ(controller()->OpenRobotConfig(test::OffsetRecording().nominal), QString());
    ASSERT_EQ(controller()->start().translation_m, Eigen::Vector3d::Zero());
  }
  widgets::LiveController* live() const { return window_->live(); }
  widgets::KinematicsController* controller() const { return panel_->controller(); }
  void SeekTo(size_t frame) {
    live()->Seek(static_cast<int64_t>(frame));
    ASSERT_TRUE(WaitFor([&] { return live()->current() && live()->current()->frame.index == static_cast<int64_t>(frame); }));
  }
  // One correspondence as a user makes it: a click in the image at `pixel`, a finer click in the
  // magnifier at it, and a click on the diagram a few cm from the feature (which it snaps to).
  void Click(const Eigen::Vector2d& pixel, const vision::FieldFeature& feature) {
    const size_t rows = controller()->correspondences().size();
    test::UserClick(window_->view(), window_->view()->ToWidget(QPointF(pixel.x(), pixel.y())).toPoint());
    ASSERT_TRUE(controller()->pending().has_value()) << panel_->message()->text().toStdString();
    EXPECT_LT((controller()->pending()->pixel - pixel).norm(), 1.5 / std::min(1.0, window_->view()->scale()));
    widgets::Magnifier* m = panel_->magnifier();
    test::UserClick(m, m->ToWidget(pixel).toPoint());
    EXPECT_LT((controller()->pending()->pixel - pixel).norm(), 1.0 / m->zoom()) << "the magnifier's finer click";
    widgets::FieldDiagram* d = panel_->diagram();
    test::UserClick(d, d->ToWidget(feature.position_m + Eigen::Vector2d(0.06, -0.05)).toPoint());
    ASSERT_EQ(controller()->correspondences().size(), rows + 1) << panel_->message()->text().toStdString();
    const widgets::Correspondence& c = controller()->correspondences()[rows];
    ASSERT_TRUE(c.feature.has_value()) << "snapped";
    EXPECT_EQ(c.feature->name(), feature.name());
    EXPECT_EQ(c.field_m, feature.position_m);
    EXPECT_EQ(c.frame_index, live()->current()->frame.index);
    EXPECT_FALSE(controller()->pending().has_value());
  }
  // Solves with the method (0 hill-climbing, 1 Ceres) and loss (0 squared, 1 Huber) chosen in the
  // panel's combo boxes; false when it did not finish or gave no result.
  bool Solve(int method, int loss) {
    panel_->method()->setCurrentIndex(method);
    panel_->loss()->setCurrentIndex(loss);
    test::UserClick(panel_->solve_button(), panel_->solve_button()->rect().center());
    if (!WaitFor([&] { return !controller()->busy(); }, 120000)) return false;
    return controller()->result() && controller()->result()->clicks;
  }
  std::unique_ptr<MainWindow> window_;
  widgets::KinematicsPanel* panel_ = nullptr;
};

void Report(const char* what, const calibration::KinematicCalibration& r, const vision::KinematicOffset& truth) {
  const test::OffsetErrors e = test::ErrorsOf(r.offset, truth);
  std::cout << "[ kinematics ] " << what << ": " << r.used_count() << " correspondences, translation error " << 1e3 * e.translation_m
            << " mm, rotation error " << e.rotation_deg << " deg (max axis), RMS " << r.rms_before_px << " -> " << r.rms_after_px
            << " px, " << r.iterations << " iterations, " << 1e3 * r.seconds << " ms\n";
}

TEST_F(KinematicsPanelTest, ClicksOnThreeFramesSolvedByBothMethodsGiveTheOffsetAndTheCliAgrees) {
  OpenOffsetRecording();
  const test::KinematicsScene& scene = test::OffsetRecording();
  const vision::KinematicOffset& truth = scene.truth.offset;
  const std::vector<size_t> frames = test::ThreeFrames(scene.rec());
  ASSERT_EQ(frames.size(), 3u) << "the test recording has no three frames with different head poses and four features each";
  // Where the features truly are (the test's own work, done before the UI thread is watched).
  std::vector<std::vector<test::VisibleFeature>> truly_visible;
  for (const size_t f : frames) truly_visible.push_back(test::VisibleFeatures(scene.rec(), f));
  test::StallProbe probe;
  probe.Start();
  for (size_t i = 0; i < frames.size(); ++i) {
    const size_t f = frames[i];
    SeekTo(f);
    EXPECT_TRUE(controller()->follow_frame_pose());
    EXPECT_EQ(controller()->PoseFor(*live()->current()).x_m, scene.rec().frames[f].robot_pose->x_m) << "the frame's own pose";
    const auto& visible = truly_visible[i];
    for (size_t k = 0; k < 4; ++k) Click(visible[k].pixel, visible[k].feature);
  }
  ASSERT_EQ(controller()->correspondences().size(), 12u);
  EXPECT_EQ(panel_->model()->rowCount(), 12);

  ASSERT_TRUE(Solve(0, 1)) << panel_->message()->text().toStdString();
  const calibration::KinematicCalibration hill = *controller()->result()->clicks;
  Report("GUI, hill-climbing, Huber 3 px", hill, truth);
  EXPECT_EQ(hill.method, calibration::KinematicMethod::kHillClimbing);
  EXPECT_LT(test::ErrorsOf(hill.offset, truth).translation_m, 0.01);
  EXPECT_LT(test::ErrorsOf(hill.offset, truth).rotation_deg, 0.3);
  EXPECT_GT(hill.rms_before_px, 5.0) << "zero offsets are visibly wrong";
  EXPECT_GT(panel_->chart()->Points().size(), 10u) << "the RMS of every round is charted";

  ASSERT_TRUE(Solve(1, 1));
  const calibration::KinematicCalibration ceres = *controller()->result()->clicks;
  Report("GUI, Ceres, Huber 3 px", ceres, truth);
  EXPECT_EQ(ceres.method, calibration::KinematicMethod::kCeres);
  EXPECT_LT(test::ErrorsOf(ceres.offset, truth).translation_m, 0.01);
  EXPECT_LT(test::ErrorsOf(ceres.offset, truth).rotation_deg, 0.3);
  ASSERT_TRUE(ceres.std_dev.has_value());
  EXPECT_TRUE(panel_->result_text()->text().contains(QStringLiteral("±"))) << "standard deviations shown";
  EXPECT_LT(ceres.rms_after_px, 1.0);

  // A mis-click: 40 px beside the true pixel of a feature on the first frame.
  SeekTo(frames[0]);
  const auto& visible = truly_visible[0];
  const test::VisibleFeature& miss = visible[4 % visible.size()];
  Click(miss.pixel + Eigen::Vector2d(40.0, 0.0), miss.feature);
  ASSERT_TRUE(Solve(1, 1));
  const calibration::KinematicCalibration robust = *controller()->result()->clicks;
  Report("GUI, Ceres, Huber 3 px, with a 40 px mis-click", robust, truth);
  EXPECT_EQ(controller()->worst_row(), 12) << "the mis-click has the largest residual";
  EXPECT_GT(*controller()->residuals()[12], 30.0);
  EXPECT_TRUE(panel_->result_text()->text().contains(QStringLiteral("#13"))) << panel_->result_text()->text().toStdString();
  EXPECT_EQ(panel_->model()->data(panel_->model()->index(12, widgets::CorrespondenceModel::kResidual), Qt::FontRole).value<QFont>().bold(), true);
  EXPECT_LT(test::ErrorsOf(robust.offset, truth).translation_m, 0.01);
  EXPECT_LT(test::ErrorsOf(robust.offset, truth).rotation_deg, 0.3);

  // Deleted (selected in the table, the Delete button), squared loss is within the bounds again.
  panel_->table()->selectRow(12);
  QTest::mouseClick(panel_->delete_button(), Qt::LeftButton);
  ASSERT_EQ(controller()->correspondences().size(), 12u);
  ASSERT_TRUE(Solve(1, 0));
  const calibration::KinematicCalibration squared = *controller()->result()->clicks;
  Report("GUI, Ceres, squared loss, mis-click deleted", squared, truth);
  EXPECT_LT(test::ErrorsOf(squared.offset, truth).translation_m, 0.01);
  EXPECT_LT(test::ErrorsOf(squared.offset, truth).rotation_deg, 0.3);
  probe.Stop();
  SV_EXPECT_STALL_LE(probe.longest_ms(), 50.0);
  std::cout << "[ stall    ] longest UI-thread stall " << probe.longest_ms() << " ms over the clicks and four solves\n";

  // The exported file gives the CLI the same offsets (same objective, same start), both methods.
  test::ScratchDir dir;
  ASSERT_EQ(controller()->Export(dir / "samples.json"), QString());
  EXPECT_FALSE(controller()->correspondences_modified());
  auto set = calibration::ReadCorrespondenceFile(dir / "samples.json");
  ASSERT_TRUE(set.ok()) << set.error();
  EXPECT_EQ(set->samples.size(), 12u);
  ASSERT_TRUE(set->robot.has_value());
  EXPECT_TRUE(fs::equivalent(dir / *set->robot, scene.nominal)) << "the robot config the solve started from";
  EXPECT_TRUE(fs::equivalent(dir / set->camera, scene.folder / "camera.yaml"));
  auto cli_offsets = [&](const std::string& method) {
    const test::CliRun run = test::RunCli({"calibrate-kinematics", "--samples", (dir / "samples.json").string(), "--method", method,
                                           "--huber", "0", "--json"});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    auto j = vision::Json::Parse(run.out);
    EXPECT_TRUE(j.ok()) << run.out;
    vision::KinematicOffset o;
    for (int i = 0; i < 3; ++i) {
      o.translation_m[i] = j->Find("translation_m")->as_array()[static_cast<size_t>(i)].as_number();
      o.rotation_rad[i] = j->Find("rotation_rad")->as_array()[static_cast<size_t>(i)].as_number();
    }
    return o;
  };
  const vision::KinematicOffset cli_ceres = cli_offsets("ceres");
  EXPECT_LT((cli_ceres.translation_m - squared.offset.translation_m).norm(), 1e-5);
  EXPECT_LT((cli_ceres.rotation_rad - squared.offset.rotation_rad).norm(), 1e-5);
  ASSERT_TRUE(Solve(0, 0));
  const vision::KinematicOffset gui_hill = controller()->result()->offset;
  const vision::KinematicOffset cli_hill = cli_offsets("hill");
  EXPECT_LT((cli_hill.translation_m - gui_hill.translation_m).norm(), 1e-5);
  EXPECT_LT((cli_hill.rotation_rad - gui_hill.rotation_rad).norm(), 1e-5);
  std::cout << "[ kinematics ] CLI on the exported file vs the GUI: Ceres "
            << 1e3 * (cli_ceres.translation_m - squared.offset.translation_m).norm() << " mm / "
            << (cli_ceres.rotation_rad - squared.offset.rotation_rad).norm() / test::kDeg << " deg apart, hill-climbing "
            << 1e3 * (cli_hill.translation_m - gui_hill.translation_m).norm() << " mm / "
            << (cli_hill.rotation_rad - gui_hill.rotation_rad).norm() / test::kDeg << " deg apart\n";

  // The offsets go into a robot config, atomically (no temporary file left), other keys kept.
  ASSERT_TRUE(controller()->offsets_unsaved());
  ASSERT_EQ(controller()->SaveOffsets(dir / "calibrated.yaml"), QString());
  auto saved = vision::ReadRobotConfig(dir / "calibrated.yaml");
  ASSERT_TRUE(saved.ok()) << saved.error();
  EXPECT_EQ(saved->offset.translation_m, gui_hill.translation_m);
  EXPECT_EQ(saved->description.name, vision::RobotDescription{}.name);
  EXPECT_FALSE(controller()->offsets_unsaved());
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 2u) << "samples.json and calibrated.yaml, nothing else";
}

TEST_F(KinematicsPanelTest, TheFieldDrawnWithTheResultLiesOnTheTrueFeaturesAlsoOnFramesWithoutClicks) {
  OpenOffsetRecording();
  const test::KinematicsScene& scene = test::OffsetRecording();
  const std::vector<size_t> frames = test::ThreeFrames(scene.rec());
  ASSERT_EQ(frames.size(), 3u);
  for (const size_t f : frames) {
    SeekTo(f);
    const auto visible = test::VisibleFeatures(scene.rec(), f);
    for (size_t k = 0; k < 3; ++k) Click(visible[k].pixel, visible[k].feature);
  }
  ASSERT_TRUE(Solve(1, 1));
  // A frame that gave no clicks, with features in view.
  size_t other = scene.rec().frames.size();
  for (size_t i = 0; i < scene.rec().frames.size() && other == scene.rec().frames.size(); ++i)
    if (std::find(frames.begin(), frames.end(), i) == frames.end() && test::VisibleFeatures(scene.rec(), i).size() >= 2) other = i;
  ASSERT_LT(other, scene.rec().frames.size());
  SeekTo(other);
  const auto shapes = controller()->Overlay(*live()->current());
  // Nearest distance from a true feature pixel to the polylines drawn in one colour.
  auto nearest = [&](const Eigen::Vector2d& px, int thickness) {
    double best = 1e9;
    for (const vision::OverlayShape& s : shapes)
      if (s.kind == vision::OverlayShape::Kind::kPolyline && s.thickness == thickness)
        for (size_t i = 0; i + 1 < s.points.size(); ++i) {
          const Eigen::Vector2d a = s.points[i], ab = s.points[i + 1] - a;
          const double t = std::clamp((px - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
          best = std::min(best, (a + t * ab - px).norm());
        }
    return best;
  };
  double before = 0, after = 0;
  const auto visible = test::VisibleFeatures(scene.rec(), other);
  for (const test::VisibleFeature& v : visible) {
    before = std::max(before, nearest(v.pixel, 1));  // the start offsets' lines (thin)
    after = std::max(after, nearest(v.pixel, 2));    // the result's (thick)
  }
  std::cout << "[ kinematics ] frame " << other << " (no clicks): " << visible.size()
            << " features, farthest from the projected lines: before " << before << " px, after " << after << " px\n";
  EXPECT_LT(after, 1.5) << "with the result, the field's lines pass through the true feature pixels";
  EXPECT_GT(before, 4.0) << "with zero offsets they do not";
  // The display draws them (the panel's overlay provider), and they can be switched off.
  const size_t with = shapes.size();
  controller()->SetShowBefore(false);
  EXPECT_LT(controller()->Overlay(*live()->current()).size(), with);
}

TEST_F(KinematicsPanelTest, ALongSolveNeverStallsTheUiThreadAndCancelStopsIt) {
  // 12000 synthetic correspondences (a known answer), imported from a correspondence file: the
  // hill-climber takes a second or so over them, on its worker thread.
  test::ScratchDir dir;
  const vision::CameraModel camera = test::OffsetRecording().rec().camera;
  ASSERT_TRUE(vision::WriteCameraFile(dir / "camera.yaml", camera).ok());
  calibration::SyntheticSampleOptions so;
  so.count = 12000;
  so.head_poses = 30;
  calibration::CorrespondenceSet set;
  set.camera = "camera.yaml";
  set.samples = calibration::MakeSyntheticSamples(camera, vision::RobotDescription{}, so);
  ASSERT_TRUE(calibration::WriteCorrespondenceFile(dir / "many.json", set).ok());
  Open(test::OffsetRecording().folder);
  ASSERT_EQ(controller()->Import(dir / "many.json"), QString());
  ASSERT_EQ(controller()->correspondences().size(), 12000u);
  EXPECT_FALSE(controller()->correspondences_modified());

  test::StallProbe probe;
  probe.Start();
  QElapsedTimer clock;
  clock.start();
  ASSERT_TRUE(Solve(0, 1)) << panel_->message()->text().toStdString();
  const double solve_ms = static_cast<double>(clock.elapsed());
  probe.Stop();
  const calibration::KinematicCalibration& r = *controller()->result()->clicks;
  EXPECT_GT(solve_ms, 300.0) << "long enough to mean something";
  EXPECT_GT(probe.ticks(), 30);
  SV_EXPECT_STALL_LE(probe.longest_ms(), 50.0) << "longest stall of the UI thread during a " << solve_ms << " ms solve";
  std::cout << "[ stall    ] longest UI-thread stall " << probe.longest_ms() << " ms during a " << solve_ms
            << " ms hill-climbing solve over 12000 correspondences (" << r.iterations << " rounds, chart updated live)\n";
  EXPECT_LT(test::ErrorsOf(r.offset, so.true_offset).translation_m, 0.01);
  EXPECT_GE(panel_->chart()->Points().size(), static_cast<size_t>(r.iterations)) << "a point per round, drawn as it came";

  // Cancel: the solve stops within a moment and says so; the UI shows the best offsets so far.
  QTest::mouseClick(panel_->solve_button(), Qt::LeftButton);
  ASSERT_TRUE(controller()->busy());
  EXPECT_TRUE(panel_->cancel_button()->isEnabled());
  EXPECT_FALSE(panel_->solve_button()->isEnabled());
  WaitFor([] { return false; }, 150);
  clock.restart();
  QTest::mouseClick(panel_->cancel_button(), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return !controller()->busy(); }, 5000));
  std::cout << "[ cancel   ] the solve stopped " << clock.elapsed() << " ms after Cancel\n";
  EXPECT_LT(clock.elapsed(), 1000);
  ASSERT_TRUE(controller()->result().has_value());
  EXPECT_EQ(controller()->result()->clicks->termination, calibration::SolverTermination::kCancelled);
  EXPECT_TRUE(panel_->solve_button()->isEnabled());
}

TEST_F(KinematicsPanelTest, FromFieldLinesFindsTheOffsetWithoutClicksAndCanStartTheClickedSolve) {
  OpenOffsetRecording();
  const vision::KinematicOffset& truth = test::OffsetRecording().truth.offset;
  QTest::mouseClick(panel_->lines_button(), Qt::LeftButton);
  ASSERT_TRUE(controller()->busy()) << panel_->message()->text().toStdString();
  ASSERT_TRUE(WaitFor([&] { return !controller()->busy(); }, 120000));
  ASSERT_TRUE(controller()->result().has_value()) << panel_->message()->text().toStdString();
  ASSERT_TRUE(controller()->result()->lines.has_value());
  const test::OffsetErrors e = test::ErrorsOf(controller()->result()->offset, truth);
  std::cout << "[ kinematics ] GUI, from field lines: " << controller()->result()->line_frames << " frames, "
            << controller()->result()->lines->matched << " segments matched, translation error " << 1e3 * e.translation_m
            << " mm, rotation error " << e.rotation_deg << " deg\n";
  EXPECT_EQ(controller()->result()->line_frames, 40);
  // The rotation is what field lines determine well; the translation (a few cm of camera
  // position) they determine poorly on this recording: the panel gives what `calibrate-lines`
  // gives on it, and the clicked solve is there to pin the translation down.
  EXPECT_LT(e.rotation_deg, 0.3);
  const test::CliRun cli = test::RunCli({"calibrate-lines", test::OffsetRecording().folder.string(), "--initial",
                                         test::OffsetRecording().nominal.string(), "--json"});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  auto j = vision::Json::Parse(cli.out);
  ASSERT_TRUE(j.ok()) << cli.out;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(controller()->result()->offset.translation_m[i], j->Find("translation_m")->as_array()[static_cast<size_t>(i)].as_number(), 1e-6);
    EXPECT_NEAR(controller()->result()->offset.rotation_rad[i], j->Find("rotation_rad")->as_array()[static_cast<size_t>(i)].as_number(), 1e-6);
  }
  // "Use as start": the next clicked solve starts there, and the "before" lines are drawn with it.
  QTest::mouseClick(panel_->use_as_start_button(), Qt::LeftButton);
  EXPECT_EQ(controller()->start().rotation_rad, controller()->result()->offset.rotation_rad);
}

TEST_F(KinematicsPanelTest, EditsAreUndoneWithEditUndoAndTheWindowAsksBeforeLosingThem) {
  OpenOffsetRecording();
  const test::KinematicsScene& scene = test::OffsetRecording();
  const size_t f = test::ThreeFrames(scene.rec())[0];
  SeekTo(f);
  const auto visible = test::VisibleFeatures(scene.rec(), f);
  Click(visible[0].pixel, visible[0].feature);
  Click(visible[1].pixel, visible[1].feature);
  ASSERT_EQ(controller()->correspondences().size(), 2u);
  EXPECT_TRUE(controller()->correspondences_modified());
  // An edit in the table (the pixel), then Ctrl+Z twice: the edit, then the second click go.
  const QModelIndex pixel = panel_->model()->index(1, widgets::CorrespondenceModel::kPixel);
  ASSERT_TRUE(panel_->model()->setData(pixel, QStringLiteral("100.5, 200.25"), Qt::EditRole));
  EXPECT_EQ(controller()->correspondences()[1].pixel, Eigen::Vector2d(100.5, 200.25));
  window_->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_LT((controller()->correspondences()[1].pixel - visible[1].pixel).norm(), 0.1) << "the edit is undone";
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(controller()->correspondences().size(), 1u) << "then the second click";
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(controller()->correspondences().size(), 2u) << "redo";

  // Closing with unexported correspondences asks; Cancel keeps the window, Discard closes it.
  {
    test::MessageBoxAnswerer cancel(QMessageBox::Cancel);
    EXPECT_FALSE(window_->close());
    EXPECT_EQ(cancel.answered(), 1);
  }
  EXPECT_TRUE(window_->isVisible());
  test::MessageBoxAnswerer discard(QMessageBox::Discard);
  EXPECT_TRUE(window_->close());
}

TEST_F(KinematicsPanelTest, AnExportedFileComesBackWithItsFramesAndFeatures) {
  OpenOffsetRecording();
  const test::KinematicsScene& scene = test::OffsetRecording();
  const size_t f = test::ThreeFrames(scene.rec())[1];
  SeekTo(f);
  const auto visible = test::VisibleFeatures(scene.rec(), f);
  for (size_t k = 0; k < 3; ++k) Click(visible[k].pixel, visible[k].feature);
  test::ScratchDir dir;
  ASSERT_EQ(controller()->Export(dir / "clicks.json"), QString());
  controller()->Clear();
  ASSERT_TRUE(controller()->correspondences().empty());
  ASSERT_EQ(controller()->Import(dir / "clicks.json"), QString());
  ASSERT_EQ(controller()->correspondences().size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const widgets::Correspondence& c = controller()->correspondences()[k];
    EXPECT_EQ(c.frame_index, static_cast<int64_t>(f));
    ASSERT_TRUE(c.feature.has_value());
    EXPECT_EQ(c.feature->name(), visible[k].feature.name());
    EXPECT_LT((c.pixel - visible[k].pixel).norm(), 0.1);
  }
  // "Go to frame" seeks there.
  SeekTo(0);
  panel_->table()->selectRow(2);
  EXPECT_TRUE(controller()->JumpTo(2));
  ASSERT_TRUE(WaitFor([&] { return live()->current()->frame.index == static_cast<int64_t>(f); }));
  // A file whose samples give T_torso_camera instead of head angles is refused, saying why.
  auto read = calibration::ReadCorrespondenceFile(dir / "clicks.json");
  ASSERT_TRUE(read.ok());
  calibration::CorrespondenceSet* set = &read.value();
  set->samples[1].head_yaw_rad.reset();
  set->samples[1].head_pitch_rad.reset();
  set->samples[1].torso_from_camera = Eigen::Isometry3d::Identity();
  set->camera = fs::absolute(dir / set->camera);
  set->robot = fs::absolute(dir / *set->robot);
  ASSERT_TRUE(calibration::WriteCorrespondenceFile(dir / "tc.json", *set).ok());
  const QString why = controller()->Import(dir / "tc.json");
  EXPECT_TRUE(why.contains(QStringLiteral("T_torso_camera"))) << why.toStdString();
  EXPECT_EQ(controller()->correspondences().size(), 3u) << "the set in the panel is kept";
}

}  // namespace
}  // namespace sv::app
