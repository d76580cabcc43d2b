#include "widgets/image/image_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace sv::widgets {
namespace {

constexpr double kMinScale = 0.05, kMaxScale = 64.0;
constexpr double kDragThresholdPx = 4.0;

QColor FromBgr(const cv::Scalar& bgr) {
  return QColor(static_cast<int>(bgr[2]), static_cast<int>(bgr[1]), static_cast<int>(bgr[0]));
}

}  // namespace

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void ImageView::SetImage(QImage image) {
  if (!image_.isNull() && image.cacheKey() == image_.cacheKey()) return;
  const bool size_changed = image.size() != image_.size();
  image_ = std::move(image);
  if (size_changed && fit_) ApplyFit();
  update();
}

void ImageView::SetShapes(std::vector<vision::OverlayShape> shapes) {
  if (shapes == shapes_) return;
  shapes_ = std::move(shapes);
  ++shapes_generation_;
  update();
}

void ImageView::SetHighlight(std::optional<std::pair<vision::OverlayLayer, int>> highlight) {
  if (highlight == highlight_) return;
  highlight_ = highlight;
  ++shapes_generation_;
  update();
}

void ImageView::SetPlaceholder(const QString& text) {
  placeholder_ = text;
  update();
}

void ImageView::SetInteraction(Interaction interaction) {
  interaction_ = interaction;
  setCursor(interaction == Interaction::kPick ? Qt::CrossCursor : Qt::ArrowCursor);
}

void ImageView::ApplyFit() {
  if (image_.isNull()) return;
  scale_ = std::min(width() / static_cast<double>(image_.width()), height() / static_cast<double>(image_.height()));
  scale_ = std::clamp(scale_, kMinScale, kMaxScale);
  offset_ = QPointF((width() - scale_ * image_.width()) / 2.0, (height() - scale_ * image_.height()) / 2.0);
  emit ZoomChanged(scale_);
}

void ImageView::FitToWindow() {
  fit_ = true;
  ApplyFit();
  update();
}

void ImageView::ActualSize() {
  const QPointF centre(width() / 2.0, height() / 2.0);
  ZoomBy(1.0 / scale_, centre);
}

void ImageView::ZoomBy(double factor, QPointF anchor) {
  if (image_.isNull()) return;
  const double next = std::clamp(scale_ * factor, kMinScale, kMaxScale);
  // Keep the image point under the anchor where it is.
  const QPointF image_point = (anchor - offset_) / scale_;
  scale_ = next;
  offset_ = anchor - image_point * scale_;
  fit_ = false;
  emit ZoomChanged(scale_);
  update();
}

std::optional<QPointF> ImageView::ToImage(const QPointF& p) const {
  if (image_.isNull()) return std::nullopt;
  const QPointF corner = (p - offset_) / scale_;
  if (corner.x() < 0 || corner.y() < 0 || corner.x() >= image_.width() || corner.y() >= image_.height()) return std::nullopt;
  return corner - QPointF(0.5, 0.5);
}

QPointF ImageView::ToWidget(const QPointF& px) const { return offset_ + (px + QPointF(0.5, 0.5)) * scale_; }

void ImageView::resizeEvent(QResizeEvent*) {
  if (fit_) ApplyFit();
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  if (image_.isNull()) {
    painter.fillRect(rect(), QColor(40, 40, 40));
    painter.setPen(Qt::lightGray);
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_.isEmpty() ? tr("No image") : placeholder_);
    return;
  }
  // The image with its shapes is composed once per image, shapes, highlight and view, so the many
  // repaints that change none of them (a button or a label elsewhere in the window, the cursor)
  // cost one copy instead of scaling the image and stroking every shape again.
  const ComposedKey key{image_.cacheKey(), shapes_generation_, scale_, offset_, size(), devicePixelRatioF()};
  if (composed_.isNull() || !(composed_key_ == key)) {
    Compose();
    composed_key_ = key;
  }
  painter.drawImage(QPointF(0, 0), composed_);
  if (drag_ == Drag::kPick && dragged_) {
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(Qt::white, 1, Qt::DashLine));
    painter.setBrush(QColor(255, 255, 255, 40));
    painter.drawRect(QRectF(press_pos_, last_pos_).normalized());
  }
}

void ImageView::Compose() const {
  ++compositions_;
  const qreal dpr = devicePixelRatioF();
  if (composed_.size() != size() * dpr) {
    composed_ = QImage(size() * dpr, QImage::Format_RGB32);
    composed_.setDevicePixelRatio(dpr);
  }
  QPainter painter(&composed_);
  painter.setFont(font());  // labels in the widget's font, as if painted on it
  painter.fillRect(rect(), QColor(40, 40, 40));
  // Pixels stay crisp squares when enlarged (so single pixels can be picked); smooth when reduced.
  // The copy drawn is made once per image and zoom, in the window's own 32-bit format.
  const QRectF target(offset_, QSizeF(image_.width() * scale_, image_.height() * scale_));
  const double drawn_scale = std::min(scale_, 1.0);
  if (drawn_.isNull() || drawn_key_ != image_.cacheKey() || drawn_scale_ != drawn_scale) {
    const QImage sized = scale_ < 1.0 ? image_.scaled(std::max(1, qRound(target.width())), std::max(1, qRound(target.height())),
                                                      Qt::IgnoreAspectRatio, Qt::SmoothTransformation)
                                      : image_;
    drawn_ = sized.convertToFormat(QImage::Format_RGB32);
    drawn_key_ = image_.cacheKey();
    drawn_scale_ = drawn_scale;
  }
  painter.drawImage(target, drawn_);
  painter.setRenderHint(QPainter::Antialiasing);
  PaintShapes(painter);
}

void ImageView::PaintShapes(QPainter& painter) const {
  using Kind = vision::OverlayShape::Kind;
  auto w = [this](const Eigen::Vector2d& p) { return ToWidget(QPointF(p.x(), p.y())); };
  // Shape sizes are in image pixels at 1:1; they grow with the zoom, but never below that size.
  const double grow = std::max(1.0, scale_);
  for (int pass = 0; pass < 2; ++pass) {
    for (const vision::OverlayShape& s : shapes_) {
      const bool lit = highlight_ && highlight_->first == s.layer && highlight_->second == s.index;
      if (s.points.empty() || (pass == 1) != lit) continue;  // the highlighted detection on top
      const QColor colour = FromBgr(s.bgr);
      const double width = std::max(1.0, s.thickness * std::min(grow, 3.0)) + (lit ? 2.0 : 0.0);
      if (lit) {  // a white halo under the highlighted shapes
        painter.setPen(QPen(Qt::white, width + 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.setBrush(Qt::NoBrush);
      }
      for (int layer = lit ? 0 : 1; layer < 2; ++layer) {
        if (layer == 1) painter.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        switch (s.kind) {
          case Kind::kPolyline:
          case Kind::kPolygon: {
            QPolygonF poly;
            for (const auto& p : s.points) poly << w(p);
            painter.setBrush(Qt::NoBrush);
            if (s.kind == Kind::kPolygon) painter.drawPolygon(poly);
            else painter.drawPolyline(poly);
            break;
          }
          case Kind::kCircle:
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(w(s.points[0]), s.radius_px * scale_, s.radius_px * scale_);
            break;
          case Kind::kDisc:
            painter.setBrush(layer == 1 ? QBrush(colour) : QBrush(Qt::white));
            painter.drawEllipse(w(s.points[0]), s.radius_px * grow, s.radius_px * grow);
            break;
          case Kind::kCross: {
            const QPointF c = w(s.points[0]);
            const double h = s.size_px * grow / 2;
            painter.drawLine(c - QPointF(h, 0), c + QPointF(h, 0));
            painter.drawLine(c - QPointF(0, h), c + QPointF(0, h));
            break;
          }
          case Kind::kTriangle: {
            const QPointF c = w(s.points[0]);
            const double h = s.size_px * grow / 2;
            painter.setBrush(Qt::NoBrush);
            painter.drawPolygon(QPolygonF({c + QPointF(0, -h), c + QPointF(h, h), c + QPointF(-h, h)}));
            break;
          }
          case Kind::kRectangle:
            if (s.points.size() >= 2) {
              painter.setBrush(Qt::NoBrush);
              painter.drawRect(QRectF(w(s.points[0]), w(s.points[1])).normalized());
            }
            break;
          case Kind::kSegment:
            if (s.points.size() >= 2) painter.drawLine(w(s.points[0]), w(s.points[1]));
            break;
          case Kind::kLabel: {
            if (layer == 0) break;
            const QPointF at = w(s.points[0]) + QPointF(5, -5);
            QFont f = painter.font();
            f.setPointSizeF(std::max(7.0, f.pointSizeF() * (lit ? 1.2 : 0.9)));
            painter.setFont(f);
            const QString text = QString::fromStdString(s.text);
            // A dark outline from four offset copies, then the text: a tenth of the cost of
            // stroking the glyphs' outlines, which dominated repaints with many labels.
            painter.setPen(Qt::black);
            for (const QPointF d : {QPointF(-1, 0), QPointF(1, 0), QPointF(0, -1), QPointF(0, 1)}) painter.drawText(at + d, text);
            painter.setPen(colour);
            painter.drawText(at, text);
            break;
          }
        }
      }
    }
  }
}

void ImageView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0) return;
  ZoomBy(std::pow(1.25, notches), event->position());
  event->accept();
}

void ImageView::mousePressEvent(QMouseEvent* event) {
  press_pos_ = last_pos_ = event->position();
  press_modifiers_ = event->modifiers();
  dragged_ = false;
  if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton ||
      (event->button() == Qt::LeftButton && interaction_ == Interaction::kPan)) {
    drag_ = Drag::kPan;
    setCursor(Qt::ClosedHandCursor);
  } else if (event->button() == Qt::LeftButton) {
    drag_ = Drag::kPick;
  }
}

void ImageView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF p = event->position();
  if (drag_ != Drag::kNone && (p - press_pos_).manhattanLength() > kDragThresholdPx) dragged_ = true;
  if (drag_ == Drag::kPan && dragged_) {
    offset_ += p - last_pos_;
    fit_ = false;
    update();
  } else if (drag_ == Drag::kPick && dragged_) {
    update();
  }
  last_pos_ = p;
  emit HoverPixel(ToImage(p));
}

void ImageView::mouseReleaseEvent(QMouseEvent* event) {
  const Drag drag = std::exchange(drag_, Drag::kNone);
  SetInteraction(interaction_);  // restore the cursor
  if (drag != Drag::kPick) return;
  if (!dragged_) {
    if (const auto px = ToImage(event->position())) emit PixelClicked(*px, press_modifiers_);
    return;
  }
  // A dragged rectangle, clipped to the image, in pixel coordinates.
  auto clamp_px = [this](const QPointF& w) {
    const QPointF c = (w - offset_) / scale_;
    return QPointF(std::clamp(c.x(), 0.0, static_cast<double>(image_.width())), std::clamp(c.y(), 0.0, static_cast<double>(image_.height())));
  };
  const QRectF r = QRectF(clamp_px(press_pos_), clamp_px(event->position())).normalized();
  update();
  if (r.width() >= 1 && r.height() >= 1) emit RectangleSelected(r.translated(-0.5, -0.5), press_modifiers_);
}

void ImageView::leaveEvent(QEvent*) { emit HoverPixel(std::nullopt); }

}  // namespace sv::widgets
