// The Intrinsics panel driven through its widgets (offscreen): OpenCV's own sample folder
// (left01..left14.jpg of opencv-doc, 9x6) calibrated with plumb_bob gives OpenCV's reference; a
// folder of views rendered through a known lens shows its capture count and coverage, calibrates
// near the truth, the worst view is dropped by a click on its bar and Delete (and the panel
// calibrates again; undo brings it back), a cancelled calibration leaves the previous result, the
// camera file and ROS camera_info are saved and read back and the live view uses the camera at
// once; views captured from the live image with C and the button; the UI thread's longest stall
// during detection and during a calibration of 40 views.
#include "widgets/panels/intrinsics/intrinsics_panel.h"

#include <QApplication>
#include <QTest>
#include <gtest/gtest.h>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "app/gui/main_window.h"
#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "calibration/camera_difference.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/intrinsics_test_support.h"
#include "tests/widgets/widgets_test_support.h"
#include "vision/camera/camera_file.h"

namespace sv::app {
namespace {

namespace fs = std::filesystem;
using test::WaitFor;

// 40 views of a 9x6 chessboard (30 mm) rendered through test::SmallLens(), made once per test run.
const fs::path& RenderedViews() {
  struct Folder {
    fs::path path;
    ~Folder() {
      std::error_code ec;
      if (!path.empty()) fs::remove_all(path, ec);
    }
  };
  static Folder folder;
  if (!folder.path.empty()) return folder.path;
  folder.path = fs::temp_directory_path() / ("sv_intrinsics_views_" + std::to_string(::getpid()));
  fs::create_directories(folder.path);
  calibration::BoardSpec board;
  const calibration::BoardRenderer renderer(test::SmallLens(), board);
  const auto poses = calibration::PlanCalibrationPoses(renderer, 40, 7);
  for (size_t i = 0; i < poses.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "view_%02zu.png", i);
    cv::imwrite((folder.path / name).string(), renderer.Render(poses[i], static_cast<uint32_t>(i + 1)));
  }
  return folder.path;
}

// The first `count` rendered views in a folder of their own.
void CopyViews(const fs::path& to, size_t count) {
  fs::create_directories(to);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(RenderedViews())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (size_t i = 0; i < count && i < files.size(); ++i) fs::copy_file(files[i], to / files[i].filename());
}

class IntrinsicsPanelTest : public test::IntrinsicsWindowTest {
 protected:
  // Opens a folder through the panel and waits for its boards.
  void Load(const fs::path& folder) {
    ASSERT_EQ(panel_->OpenFolder(QString::fromStdString(folder.string())), QString());
    ASSERT_TRUE(WaitFor([&] { return !controller()->loading(); }, 60000));
  }
  // Clicks Calibrate and waits for the result.
  void Calibrate(int timeout_ms = 120000) {
    ASSERT_TRUE(panel_->calibrate_button()->isEnabled());
    QTest::mouseClick(panel_->calibrate_button(), Qt::LeftButton);
    ASSERT_TRUE(controller()->calibrating());
    ASSERT_TRUE(WaitFor([&] { return !controller()->calibrating(); }, timeout_ms));
    ASSERT_TRUE(controller()->result().has_value()) << panel_->message()->text().toStdString();
  }

  test::ScratchDir dir_;
};

TEST_F(IntrinsicsPanelTest, OpenCvSampleFolderWithPlumbBobGivesOpenCvsReference) {
  const fs::path data = "/usr/share/doc/opencv-doc/examples/data";
  if (!fs::exists(data / "left01.jpg")) GTEST_SKIP() << "OpenCV's sample images (opencv-doc) are not installed";
  // The 13 left*.jpg of the sample (left10 is not in it) in a folder of their own.
  const fs::path folder = dir_ / "left";
  fs::create_directories(folder);
  int copied = 0;
  for (int i = 1; i <= 14; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "left%02d.jpg", i);
    if (fs::exists(data / name)) {
      fs::copy_file(data / name, folder / name);
      ++copied;
    }
  }
  ASSERT_EQ(copied, 13);
  Load(folder);
  ASSERT_EQ(controller()->views().size(), 13u) << panel_->message()->text().toStdString();
  EXPECT_TRUE(panel_->count_label()->text().contains(QStringLiteral("13")));
  EXPECT_EQ(panel_->views_table()->model()->rowCount(), 13);
  panel_->model()->setCurrentIndex(1);  // plumb_bob
  Calibrate();
  const auto& c = controller()->result()->calibration;
  EXPECT_EQ(c.model, calibration::IntrinsicModel::kPlumbBob);
  EXPECT_NEAR(c.rms_px, 0.196, 0.01);
  EXPECT_NEAR(c.camera.fx(), 532.8, 0.001 * 532.8);
  EXPECT_TRUE(panel_->rms_label()->text().contains(QString::number(c.rms_px, 'f', 3)));
  // Every parameter with its standard deviation; k2 is not determined by these views.
  ASSERT_EQ(panel_->parameters_table()->rowCount(), 9);
  for (int r = 0; r < 9; ++r) EXPECT_FALSE(panel_->parameters_table()->item(r, 2)->text().isEmpty());
  EXPECT_TRUE(panel_->warnings_label()->text().contains(QStringLiteral("k2"))) << panel_->warnings_label()->text().toStdString();
  EXPECT_EQ(panel_->errors_plot()->bars(), 13u);
}

TEST_F(IntrinsicsPanelTest, RenderedFolderCalibrateDropTheWorstByItsBarCancelSaveAndReadBack) {
  const fs::path folder = dir_ / "views";
  CopyViews(folder, 14);
  Load(folder);
  ASSERT_EQ(controller()->views().size(), 14u) << panel_->message()->text().toStdString();
  EXPECT_TRUE(panel_->count_label()->text().contains(QStringLiteral("14")));
  // Coverage: the grid and the bars have what the views give, and a hint is shown.
  EXPECT_GT(controller()->coverage().covered_fraction, 0.5);
  EXPECT_GT(panel_->coverage_bar(0)->value(), 0);
  EXPECT_FALSE(panel_->hint_label()->text().isEmpty());
  // The folder is in the image view too, and the board is drawn over it.
  ASSERT_TRUE(WaitFor([&] { return window_->live()->current() != nullptr; }));
  ASSERT_TRUE(WaitFor([&] {
    const auto b = controller()->live_board();
    return b && b->frame == window_->live()->current() && b->detection.found();
  }));
  const auto shapes = controller()->Overlay(*window_->live()->current());
  EXPECT_GT(shapes.size(), 54u) << "corners, their order and the outline";

  Calibrate();
  const auto first = *controller()->result();
  const calibration::CameraDifference d = calibration::CompareCameras(test::SmallLens(), first.calibration.camera, 4,
                                                                        calibration::ConvexRegion([&] {
                                                                          std::vector<cv::Point2f> all;
                                                                          for (const auto& v : first.calibration.views)
                                                                            all.insert(all.end(), v.corners.begin(), v.corners.end());
                                                                          return all;
                                                                        }()));
  EXPECT_LT(d.max_px, 0.5) << "where the corners were seen";
  EXPECT_EQ(first.calibration.view_names.size(), 14u);

  // The worst view by its bar: a click selects it, Delete drops it and calibrates again.
  widgets::plots::BarPlot* bars = panel_->errors_plot();
  ASSERT_EQ(bars->bars(), 14u);
  size_t worst = 0;
  for (size_t i = 1; i < bars->bars(); ++i)
    if (bars->value(i) > bars->value(worst)) worst = i;
  const int worst_id = controller()->views()[worst]->id;
  QTest::mouseClick(bars->click_widget(), Qt::LeftButton, {}, bars->BarPoint(static_cast<int>(worst)));
  ASSERT_EQ(panel_->selected(), worst_id);
  EXPECT_EQ(bars->highlighted(), static_cast<int>(worst));
  QTest::mouseClick(panel_->delete_button(), Qt::LeftButton);
  EXPECT_EQ(controller()->views().size(), 13u);
  EXPECT_EQ(controller()->IndexOf(worst_id), -1);
  ASSERT_TRUE(controller()->calibrating()) << "Delete after a calibration calibrates again";
  ASSERT_TRUE(WaitFor([&] { return !controller()->calibrating(); }, 120000));
  ASSERT_EQ(controller()->result()->calibration.view_names.size(), 13u);
  EXPECT_LE(controller()->result()->calibration.rms_px, first.calibration.rms_px + 1e-9);
  EXPECT_EQ(bars->bars(), 13u);
  // Undo brings the view back.
  window_->activateWindow();
  panel_->undo_stack()->undo();
  EXPECT_EQ(controller()->views().size(), 14u);
  EXPECT_GE(controller()->IndexOf(worst_id), 0);
  panel_->undo_stack()->redo();
  EXPECT_EQ(controller()->views().size(), 13u);

  // A cancelled calibration leaves the previous result as it was.
  const double rms = controller()->result()->calibration.rms_px;
  const double fx = controller()->result()->calibration.camera.fx();
  panel_->model()->setCurrentIndex(1);  // plumb_bob: another result if it finished
  QTest::mouseClick(panel_->calibrate_button(), Qt::LeftButton);
  ASSERT_TRUE(panel_->cancel_button()->isEnabled());
  QTest::mouseClick(panel_->cancel_button(), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return !controller()->calibrating(); }, 60000));
  if (controller()->result()->calibration.model == calibration::IntrinsicModel::kPlumbBob)
    GTEST_SKIP() << "the calibration finished before the cancel was seen";
  EXPECT_EQ(controller()->result()->calibration.rms_px, rms);
  EXPECT_EQ(controller()->result()->calibration.camera.fx(), fx);
  EXPECT_TRUE(panel_->message()->text().contains(QStringLiteral("cancelled"))) << panel_->message()->text().toStdString();
  EXPECT_TRUE(panel_->calibrate_button()->isEnabled());

  // Save and read back; the live view has the camera at once. ROS camera_info too.
  const fs::path camera = dir_ / "camera.yaml";
  ASSERT_EQ(panel_->SaveCamera(QString::fromStdString(camera.string())), QString());
  const auto back = vision::ReadCameraFile(camera);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_NEAR(back.value().camera.fx(), fx, 1e-6 * fx);
  EXPECT_EQ(back.value().record.board_width, 9);
  EXPECT_EQ(back.value().record.per_view_reprojection_errors.size(), 13u);
  ASSERT_TRUE(window_->live()->camera().has_value());
  EXPECT_EQ(window_->live()->camera()->fx(), fx);
  const fs::path ros = dir_ / "camera_info.yaml";
  ASSERT_EQ(panel_->ExportRos(QString::fromStdString(ros.string())), QString());
  const auto ros_back = vision::ReadCameraFile(ros);
  ASSERT_TRUE(ros_back.ok()) << ros_back.error();
  EXPECT_EQ(ros_back.value().format, vision::CameraFileFormat::kRosCameraInfo);
  EXPECT_NEAR(ros_back.value().camera.fx(), fx, 1e-4 * fx);
  // Against the camera now loaded (the one just saved) a new calibration differs by nothing.
  panel_->model()->setCurrentIndex(0);
  Calibrate();
  ASSERT_TRUE(controller()->result()->difference.has_value());
  EXPECT_LT(controller()->result()->difference->max_px, 1e-3);
  EXPECT_FALSE(panel_->difference_label()->text().isEmpty());
}

TEST_F(IntrinsicsPanelTest, CapturesTheLiveBoardWithTheKeyAndTheButton) {
  const fs::path folder = dir_ / "live";
  CopyViews(folder, 3);
  ASSERT_TRUE(window_->OpenInput(QString::fromStdString(folder.string()), false, /*playing=*/false));
  ASSERT_TRUE(WaitFor([&] { return window_->live()->current() != nullptr; }));
  ASSERT_TRUE(window_->ShowPanel("intrinsics"));
  QTest::keyClick(window_.get(), Qt::Key_C);
  ASSERT_TRUE(WaitFor([&] { return controller()->views().size() == 1; })) << panel_->message()->text().toStdString();
  EXPECT_TRUE(panel_->count_label()->text().contains(QStringLiteral("1")));
  window_->live()->Step(1);
  ASSERT_TRUE(WaitFor([&] { return window_->live()->current()->frame.index == 1; }));
  QTest::mouseClick(panel_->capture_button(), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return controller()->views().size() == 2; })) << panel_->message()->text().toStdString();
  EXPECT_NE(controller()->views()[0]->view.name, controller()->views()[1]->view.name);
  EXPECT_EQ(controller()->views()[1]->frame_index, 1);
  // Delete (undoable) through the list.
  panel_->Select(controller()->views()[0]->id);
  QTest::mouseClick(panel_->delete_button(), Qt::LeftButton);
  EXPECT_EQ(controller()->views().size(), 1u);
  panel_->undo_stack()->undo();
  EXPECT_EQ(controller()->views().size(), 2u);
}

TEST_F(IntrinsicsPanelTest, UiThreadStaysResponsiveDuringDetectionAndA40ViewCalibration) {
  const fs::path& folder = RenderedViews();
  test::StallProbe probe;
  probe.Start();
  Load(folder);
  // Live detection while the folder plays in the image view.
  window_->live()->Play();
  const int64_t before = controller()->detector().detections();
  ASSERT_TRUE(WaitFor([&] { return controller()->detector().detections() >= before + 10; }, 30000));
  window_->live()->Pause();
  probe.Stop();
  ASSERT_EQ(controller()->views().size(), 40u) << panel_->message()->text().toStdString();
  EXPECT_GT(probe.ticks(), 50);
  SV_EXPECT_STALL_LE(probe.longest_ms(), 50.0) << "the UI thread stalled during detection";
  std::cout << "longest UI-thread stall during detection (40 files, then live): " << probe.longest_ms() << " ms\n";
  probe.Start();
  Calibrate();
  probe.Stop();
  EXPECT_EQ(controller()->result()->calibration.view_names.size(), 40u);
  SV_EXPECT_STALL_LE(probe.longest_ms(), 50.0) << "the UI thread stalled during the calibration of 40 views";
  std::cout << "longest UI-thread stall during the calibration of 40 views: " << probe.longest_ms() << " ms ("
            << controller()->result()->seconds << " s)\n";
}

}  // namespace
}  // namespace sv::app
