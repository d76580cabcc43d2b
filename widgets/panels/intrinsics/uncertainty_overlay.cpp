#include "widgets/panels/intrinsics/uncertainty_overlay.h"

#include <QEvent>
#include <QLinearGradient>
#include <QPainter>

#include "widgets/image/image_view.h"
#include "widgets/panels/intrinsics/intrinsics_controller.h"

namespace sv::widgets {

UncertaintyOverlay::UncertaintyOverlay(ImageView* view) : QWidget(view), view_(view) {
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  setFocusPolicy(Qt::NoFocus);
  view->installEventFilter(this);
  Follow();
  hide();
}

void UncertaintyOverlay::SetHeat(QImage heat, cv::Size image, double scale_px, const QString& legend) {
  heat_ = std::move(heat);
  image_ = image;
  scale_px_ = scale_px;
  legend_ = legend;
  setVisible(wanted_ && !heat_.isNull());
  update();
}

void UncertaintyOverlay::SetWanted(bool on) {
  wanted_ = on;
  setVisible(wanted_ && !heat_.isNull());
  if (isVisible()) {
    Follow();
    raise();
  }
  update();
}

bool UncertaintyOverlay::drawing() const {
  return wanted_ && !heat_.isNull() && view_ && view_->image().width() == image_.width && view_->image().height() == image_.height;
}

void UncertaintyOverlay::Follow() {
  if (view_) setGeometry(view_->rect());
}

bool UncertaintyOverlay::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_ && event->type() == QEvent::Resize) Follow();
  return QWidget::eventFilter(watched, event);
}

void UncertaintyOverlay::paintEvent(QPaintEvent*) {
  if (!drawing()) return;
  QPainter p(this);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  // The frame's outer edges: pixel centres are at integer coordinates.
  const QRectF target = QRectF(view_->ToWidget(QPointF(-0.5, -0.5)), view_->ToWidget(QPointF(image_.width - 0.5, image_.height - 0.5)))
                            .normalized();
  p.drawImage(target, heat_);
  // The scale: a bar from 0 to scale_px, with the legend above it.
  const int bar_w = 160, bar_h = 12, margin = 10;
  const QRect bar(margin, height() - margin - bar_h, bar_w, bar_h);
  QLinearGradient g(bar.topLeft(), bar.topRight());
  for (int i = 0; i <= 8; ++i) {
    const QRgb c = IntrinsicsController::HeatColour(scale_px_ * i / 8.0, scale_px_);
    g.setColorAt(i / 8.0, QColor(qRed(c), qGreen(c), qBlue(c)));
  }
  const QFontMetrics fm(font());
  const QRect box = bar.adjusted(-6, -fm.height() - 8, std::max(0, fm.horizontalAdvance(legend_) - bar_w) + 6, 6);
  p.fillRect(box, QColor(0, 0, 0, 150));
  p.fillRect(bar, g);
  p.setPen(Qt::white);
  p.drawText(QPoint(bar.left(), bar.top() - 5), legend_);
}

}  // namespace sv::widgets
