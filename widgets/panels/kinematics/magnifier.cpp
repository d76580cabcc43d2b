#include "widgets/panels/kinematics/magnifier.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace sv::widgets {

Magnifier::Magnifier(QWidget* parent) : QWidget(parent) {
  setMinimumSize(120, 120);
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  setCursor(Qt::CrossCursor);
}

void Magnifier::SetFrame(const cv::Mat& bgr) {
  bgr_ = bgr;
  update();
}

void Magnifier::SetCentre(const Eigen::Vector2d& frame_px) {
  centre_ = frame_px;
  update();
}

void Magnifier::SetMark(std::optional<Eigen::Vector2d> frame_px) {
  mark_ = frame_px;
  update();
}

void Magnifier::SetZoom(int zoom) {
  zoom_ = std::clamp(zoom, 2, 32);
  update();
}

QPointF Magnifier::ToWidget(const Eigen::Vector2d& p) const {
  return {width() / 2.0 + (p.x() - centre_.x()) * zoom_, height() / 2.0 + (p.y() - centre_.y()) * zoom_};
}

Eigen::Vector2d Magnifier::ToFrame(const QPointF& w) const {
  return {centre_.x() + (w.x() - width() / 2.0) / zoom_, centre_.y() + (w.y() - height() / 2.0) / zoom_};
}

void Magnifier::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::black);
  if (!bgr_.empty() && bgr_.type() == CV_8UC3) {
    // Every image pixel whose block reaches into the widget.
    const Eigen::Vector2d top_left = ToFrame(QPointF(0, 0)), bottom_right = ToFrame(QPointF(width(), height()));
    const int u0 = std::max(0, static_cast<int>(std::floor(top_left.x() + 0.5)));
    const int v0 = std::max(0, static_cast<int>(std::floor(top_left.y() + 0.5)));
    const int u1 = std::min(bgr_.cols - 1, static_cast<int>(std::ceil(bottom_right.x() + 0.5)));
    const int v1 = std::min(bgr_.rows - 1, static_cast<int>(std::ceil(bottom_right.y() + 0.5)));
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) {
        const cv::Vec3b c = bgr_.at<cv::Vec3b>(v, u);
        const QPointF corner = ToWidget({u - 0.5, v - 0.5});
        p.fillRect(QRectF(corner, QSizeF(zoom_, zoom_)), QColor(c[2], c[1], c[0]));
      }
  }
  p.setRenderHint(QPainter::Antialiasing);
  const QPointF mid(width() / 2.0, height() / 2.0);
  p.setPen(QPen(QColor(255, 255, 255, 160), 1));
  p.drawLine(QPointF(mid.x(), 0), QPointF(mid.x(), mid.y() - 6));
  p.drawLine(QPointF(mid.x(), mid.y() + 6), QPointF(mid.x(), height()));
  p.drawLine(QPointF(0, mid.y()), QPointF(mid.x() - 6, mid.y()));
  p.drawLine(QPointF(mid.x() + 6, mid.y()), QPointF(width(), mid.y()));
  if (mark_) {
    const QPointF m = ToWidget(*mark_);
    p.setPen(QPen(QColor(0, 255, 255), 2));
    p.drawEllipse(m, 5, 5);
    p.drawPoint(m);
  }
  p.setPen(QPen(palette().mid().color(), 1));
  p.drawRect(rect().adjusted(0, 0, -1, -1));
}

void Magnifier::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const Eigen::Vector2d f = ToFrame(event->position());
  emit Picked(QPointF(f.x(), f.y()));
}

}  // namespace sv::widgets
