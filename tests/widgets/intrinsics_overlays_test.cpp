// The Intrinsics panel's drawings over the image view, through the widgets (offscreen): after a
// calibration of views rendered through a known lens, the projection uncertainty across the image
// as a translucent heat map (a toggle; its scale stated in px; the library's uncertainty grid, larger
// in the image's corners than at its centre, where the board was) and the residuals of all views
// as arrows (a toggle); the UI thread does not stall while they are made and shown.
#include <QApplication>
#include <QTest>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "app/gui/main_window.h"
#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/intrinsics_test_support.h"
#include "tests/widgets/widgets_test_support.h"
#include "widgets/image/image_view.h"
#include "widgets/panels/intrinsics/intrinsics_panel.h"

namespace sv::app {
namespace {

namespace fs = std::filesystem;
using test::WaitFor;

TEST(IntrinsicsOverlays, HeatMapOfTheUncertaintyAndTheResidualArrowsOverTheImage) {
  test::ScratchDir dir;
  const fs::path folder = dir / "views";
  fs::create_directories(folder);
  {
    const calibration::BoardRenderer renderer(test::SmallLens(), calibration::BoardSpec{});
    const auto poses = calibration::PlanCalibrationPoses(renderer, 12, 7);
    for (size_t i = 0; i < poses.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "view_%02zu.png", i);
      cv::imwrite((folder / name).string(), renderer.Render(poses[i], static_cast<uint32_t>(i + 1)));
    }
  }
  MainWindow::Options o;
  o.remember = false;
  MainWindow window(o);
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.ShowPanel("intrinsics"));
  auto* panel = static_cast<widgets::IntrinsicsPanel*>(window.panel("intrinsics"));
  ASSERT_NE(panel, nullptr);
  widgets::IntrinsicsController* c = panel->controller();
  ASSERT_NE(panel->uncertainty_overlay(), nullptr);
  EXPECT_FALSE(panel->uncertainty_toggle()->isChecked());
  EXPECT_FALSE(panel->residuals_toggle()->isChecked());

  ASSERT_EQ(panel->OpenFolder(QString::fromStdString(folder.string())), QString());
  ASSERT_TRUE(WaitFor([&] { return !c->loading(); }, 60000));
  ASSERT_GE(c->views().size(), 10u);
  ASSERT_TRUE(WaitFor([&] { return window.live()->current() != nullptr && !window.view()->image().isNull(); }));
  test::StallProbe probe;
  probe.Start();
  panel->uncertainty_toggle()->click();  // before a calibration: nothing to draw yet
  EXPECT_FALSE(panel->uncertainty_overlay()->drawing());
  EXPECT_FALSE(panel->uncertainty_label()->text().isEmpty());
  const QImage before = window.view()->grab().toImage();
  QTest::mouseClick(panel->calibrate_button(), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return !c->calibrating(); }, 120000));
  ASSERT_TRUE(c->result().has_value()) << panel->message()->text().toStdString();
  QApplication::processEvents();
  probe.Stop();
  SV_EXPECT_STALL_LE(probe.longest_ms(), 50.0) << "the UI thread stalled while the heat map was made";

  // The heat map: from the library's grid, made in the calibration job, shown over the image.
  const auto& r = *c->result();
  const calibration::ProjectionUncertainty& u = r.calibration.uncertainty;
  ASSERT_GT(u.columns, 2);
  ASSERT_FALSE(r.uncertainty_heat.isNull());
  EXPECT_EQ(r.uncertainty_heat.size(), QSize(320, 240));
  EXPECT_GT(r.uncertainty_scale_px, 0.0);
  EXPECT_GE(r.uncertainty_scale_px, u.Mean());
  // Where the views' corners were (the centre) the projection is surer than in a corner of the image.
  const float centre = u.At(u.columns / 2, u.rows / 2), corner = u.At(0, 0);
  EXPECT_LT(centre, corner);
  EXPECT_NE(r.uncertainty_heat.pixel(160, 120), r.uncertainty_heat.pixel(0, 0)) << "another colour in the corner";
  EXPECT_GT(qAlpha(r.uncertainty_heat.pixel(160, 120)), 0);
  EXPECT_LT(qAlpha(r.uncertainty_heat.pixel(160, 120)), 255) << "translucent";
  ASSERT_TRUE(panel->uncertainty_overlay()->isVisible());
  EXPECT_TRUE(panel->uncertainty_overlay()->drawing());
  EXPECT_EQ(panel->uncertainty_overlay()->scale_px(), r.uncertainty_scale_px);
  EXPECT_TRUE(panel->uncertainty_overlay()->legend().contains(QStringLiteral("px")));
  EXPECT_TRUE(panel->uncertainty_label()->text().contains(QString::number(r.uncertainty_scale_px, 'g', 3) + QStringLiteral(" px")))
      << panel->uncertainty_label()->text().toStdString();
  // Drawn over the image: the view looks different where the heat map lies; off again, as before.
  const QImage with = window.view()->grab().toImage();
  const QPoint mid = window.view()->ToWidget(QPointF(160, 120)).toPoint();
  EXPECT_NE(with.pixel(mid), before.pixel(mid));
  panel->uncertainty_toggle()->click();
  EXPECT_FALSE(panel->uncertainty_overlay()->isVisible());
  EXPECT_FALSE(panel->uncertainty_label()->isVisible());
  // Not over the undistorted image (its pixels are elsewhere).
  panel->uncertainty_toggle()->click();
  EXPECT_TRUE(panel->uncertainty_overlay()->isVisible());
  panel->undistorted()->click();
  EXPECT_FALSE(panel->uncertainty_overlay()->isVisible());
  panel->undistorted()->click();
  EXPECT_TRUE(panel->uncertainty_overlay()->isVisible());

  // The residuals of all views as arrows over the image.
  const auto frame = window.live()->current();
  const size_t plain = c->Overlay(*frame).size();
  size_t points = 0;
  for (const auto& v : r.calibration.views) points += v.corners.size();
  panel->residuals_toggle()->click();
  EXPECT_TRUE(c->show_residuals());
  EXPECT_EQ(c->Overlay(*frame).size(), plain + points) << "one arrow per point of every view";
  EXPECT_EQ(c->ResidualArrows(cv::Size(640, 480)).size(), 0u) << "not over a frame of another size";
  // An arrow points from the measured corner towards the projection, kResidualScale long.
  const auto arrows = c->ResidualArrows(cv::Size(320, 240));
  const auto& res = r.calibration.residuals_px[0][0];
  const double len = widgets::IntrinsicsController::kResidualScale * std::hypot(res.x, res.y);
  if (len >= 1.0) {
    ASSERT_GE(arrows[0].points.size(), 2u);
    EXPECT_NEAR((arrows[0].points[1] - arrows[0].points[0]).norm(), len, 1e-6);
  }
  panel->residuals_toggle()->click();
  EXPECT_EQ(c->Overlay(*frame).size(), plain);
}

}  // namespace
}  // namespace sv::app
