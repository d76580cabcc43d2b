#pragma once
// What the Intrinsics panel's tests share: the small lens their board views are rendered through,
// and a main window with the Intrinsics panel raised.
#include <QApplication>
#include <QTest>
#include <gtest/gtest.h>
#include <memory>

#include "app/gui/main_window.h"
#include "vision/camera/camera.h"
#include "widgets/panels/intrinsics/intrinsics_panel.h"

namespace sv::test {

// 320x240 (fast to render), rational distortion.
inline vision::CameraModel SmallRationalLens() {
  vision::CameraParameters p;
  p.image_size = {320, 240};
  p.fx = 210.0;
  p.fy = 209.3;
  p.cx = 161.2;
  p.cy = 118.9;
  p.model = vision::DistortionModel::kRational;
  p.distortion = {-0.28, 0.09, 0.0004, -0.0003, -0.012};
  return vision::CameraModel(p);
}

// A main window (no settings read or written) with the Intrinsics panel raised.
class IntrinsicsWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    app::MainWindow::Options o;
    o.remember = false;
    window_ = std::make_unique<app::MainWindow>(o);
    window_->resize(1500, 950);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->ShowPanel("intrinsics"));
    panel_ = static_cast<widgets::IntrinsicsPanel*>(window_->panel("intrinsics"));
    ASSERT_NE(panel_, nullptr);
    QApplication::processEvents();
  }
  void TearDown() override { window_.reset(); }
  widgets::IntrinsicsController* controller() const { return panel_->controller(); }

  std::unique_ptr<app::MainWindow> window_;
  widgets::IntrinsicsPanel* panel_ = nullptr;
};

}  // namespace sv::test
