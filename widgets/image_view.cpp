#include "widgets/image_view.h"

#include <QMouseEvent>
#include <QPainter>

namespace sv::widgets {

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ImageView::SetImage(QImage image) {
  image_ = std::move(image);
  update();
}

QRectF ImageView::TargetRect() const {
  if (image_.isNull()) return {};
  const QSizeF s = QSizeF(image_.size()).scaled(size(), Qt::KeepAspectRatio);
  return QRectF(QPointF((width() - s.width()) / 2.0, (height() - s.height()) / 2.0), s);
}

std::optional<QPointF> ImageView::ToImage(const QPointF& p) const {
  const QRectF r = TargetRect();
  if (r.isEmpty() || !r.contains(p)) return std::nullopt;
  // Pixel centres at integers (OpenCV's convention).
  return QPointF((p.x() - r.left()) * image_.width() / r.width() - 0.5, (p.y() - r.top()) * image_.height() / r.height() - 0.5);
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  if (image_.isNull()) {
    painter.drawText(rect(), Qt::AlignCenter, tr("No image"));
    return;
  }
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(TargetRect(), image_);
}

void ImageView::mousePressEvent(QMouseEvent* event) {
  if (const auto px = ToImage(event->position())) emit PixelClicked(*px);
}

}  // namespace sv::widgets
