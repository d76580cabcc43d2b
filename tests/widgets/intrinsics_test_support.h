#pragma once
// What the Intrinsics panel's tests share: a main window with the Intrinsics panel raised (their
// board views are rendered through test::SmallLens()).
#include <QApplication>
#include <QTest>
#include <gtest/gtest.h>
#include <memory>

#include "app/gui/main_window.h"
#include "tests/support/small_lens.h"
#include "widgets/panels/intrinsics/intrinsics_panel.h"

namespace sv::test {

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
