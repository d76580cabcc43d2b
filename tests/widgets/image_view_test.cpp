// The image view: the wheel zooms around the cursor (the pixel under it stays put), dragging pans,
// fit and 1:1, clicks and dragged rectangles in image pixels in picking mode, and shapes painted.
#include "widgets/image/image_view.h"

#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <gtest/gtest.h>

namespace sv::widgets {
namespace {

class ImageViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    view_.resize(800, 600);
    QImage image(640, 480, QImage::Format_RGB888);
    image.fill(Qt::darkGreen);
    view_.SetImage(image);
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
  }
  ImageView view_;
};

TEST_F(ImageViewTest, FitsTheWindowAndShowsOneToOne) {
  EXPECT_TRUE(view_.fit());
  EXPECT_NEAR(view_.scale(), 1.25, 1e-9);  // 800 x 600 holds 640 x 480 at 1.25
  view_.ActualSize();
  EXPECT_NEAR(view_.scale(), 1.0, 1e-9);
  EXPECT_FALSE(view_.fit());
  view_.FitToWindow();
  EXPECT_NEAR(view_.scale(), 1.25, 1e-9);
}

TEST_F(ImageViewTest, TheWheelZoomsAroundTheCursor) {
  const QPointF cursor(200, 150);
  const auto before = view_.ToImage(cursor);
  ASSERT_TRUE(before.has_value());
  QWheelEvent wheel(cursor, view_.mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view_, &wheel);
  EXPECT_NEAR(view_.scale(), 1.25 * 1.25 * 1.25, 1e-9);  // two notches
  const auto after = view_.ToImage(cursor);
  ASSERT_TRUE(after.has_value());
  EXPECT_NEAR(after->x(), before->x(), 1e-6);
  EXPECT_NEAR(after->y(), before->y(), 1e-6);
}

TEST_F(ImageViewTest, DraggingPansAndPickingReportsPixelsAndRectangles) {
  const QPointF p = view_.ToWidget(QPointF(100, 100));
  QTest::mousePress(&view_, Qt::RightButton, Qt::NoModifier, p.toPoint());
  QTest::mouseMove(&view_, (p + QPointF(50, 20)).toPoint());
  QTest::mouseRelease(&view_, Qt::RightButton, Qt::NoModifier, (p + QPointF(50, 20)).toPoint());
  const QPointF moved = view_.ToWidget(QPointF(100, 100));
  EXPECT_NEAR(moved.x() - p.x(), 50, 1.0);
  EXPECT_NEAR(moved.y() - p.y(), 20, 1.0);

  view_.SetInteraction(ImageView::Interaction::kPick);
  QSignalSpy clicked(&view_, &ImageView::PixelClicked);
  QSignalSpy rect(&view_, &ImageView::RectangleSelected);
  QTest::mouseClick(&view_, Qt::LeftButton, Qt::ShiftModifier, view_.ToWidget(QPointF(320, 240)).toPoint());
  ASSERT_EQ(clicked.count(), 1);
  const QPointF px = clicked.at(0).at(0).toPointF();
  EXPECT_NEAR(px.x(), 320, 1.0);
  EXPECT_NEAR(px.y(), 240, 1.0);
  EXPECT_EQ(clicked.at(0).at(1).value<Qt::KeyboardModifiers>(), Qt::ShiftModifier);
  const QPoint a = view_.ToWidget(QPointF(10, 10)).toPoint(), b = view_.ToWidget(QPointF(60, 40)).toPoint();
  QTest::mousePress(&view_, Qt::LeftButton, Qt::NoModifier, a);
  QTest::mouseMove(&view_, b);
  QTest::mouseRelease(&view_, Qt::LeftButton, Qt::NoModifier, b);
  ASSERT_EQ(rect.count(), 1);
  const QRectF r = rect.at(0).at(0).toRectF();
  EXPECT_NEAR(r.left(), 10, 1.0);
  EXPECT_NEAR(r.bottom(), 40, 1.0);
  EXPECT_EQ(clicked.count(), 1) << "a drag is no click";
}

TEST_F(ImageViewTest, ShapesArePaintedOverTheImage) {
  vision::OverlayShape s;
  s.kind = vision::OverlayShape::Kind::kSegment;
  s.points = {Eigen::Vector2d(100, 100), Eigen::Vector2d(500, 100)};
  s.bgr = cv::Scalar(0, 0, 255);
  s.thickness = 3;
  view_.SetShapes({s});
  const QImage grabbed = view_.grab().toImage();
  const QPoint on = view_.ToWidget(QPointF(300, 100)).toPoint();
  const QColor c = grabbed.pixelColor(on);
  EXPECT_GT(c.red(), 200) << "red segment painted";
  EXPECT_LT(c.green(), 80);
  const QColor off = grabbed.pixelColor(view_.ToWidget(QPointF(300, 300)).toPoint());
  EXPECT_LT(off.red(), 50);
}

// The image and its shapes are composed once; repaints that change neither (the rest of the window
// repainting, the same shapes set again by a refresh) reuse the composition, and a change of
// shapes, highlight or zoom composes again.
TEST_F(ImageViewTest, RepaintsReuseTheCompositionUntilTheImageShapesOrViewChange) {
  vision::OverlayShape s;
  s.kind = vision::OverlayShape::Kind::kSegment;
  s.layer = vision::OverlayLayer::kLines;
  s.index = 0;
  s.points = {Eigen::Vector2d(100, 100), Eigen::Vector2d(500, 100)};
  s.bgr = cv::Scalar(0, 0, 255);
  s.thickness = 3;
  view_.SetShapes({s});
  view_.grab();
  const int composed = view_.compositions();
  view_.grab();
  view_.SetShapes({s});  // the same shapes again
  view_.grab();
  EXPECT_EQ(view_.compositions(), composed);

  s.points[1] = Eigen::Vector2d(500, 300);
  view_.SetShapes({s});
  const QImage moved = view_.grab().toImage();
  EXPECT_EQ(view_.compositions(), composed + 1);
  EXPECT_GT(moved.pixelColor(view_.ToWidget(QPointF(300, 200)).toPoint()).red(), 200) << "the moved segment is painted";
  view_.SetHighlight(std::make_pair(vision::OverlayLayer::kLines, 0));
  view_.grab();
  EXPECT_EQ(view_.compositions(), composed + 2);
  view_.ActualSize();
  view_.grab();
  EXPECT_EQ(view_.compositions(), composed + 3);
  QImage other(640, 480, QImage::Format_RGB888);
  other.fill(Qt::darkBlue);
  view_.SetImage(other);
  const QImage blue = view_.grab().toImage();
  EXPECT_EQ(view_.compositions(), composed + 4);
  EXPECT_GT(blue.pixelColor(view_.ToWidget(QPointF(300, 400)).toPoint()).blue(), 100) << "the new image is shown";
}

}  // namespace
}  // namespace sv::widgets
