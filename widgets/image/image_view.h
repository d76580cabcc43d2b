#pragma once
// ImageView: shows one frame with the pipeline's overlay shapes painted over it (sharp at any
// zoom). Zoom with the wheel around the cursor, pan by dragging (middle or right button; the left
// too unless a panel picks pixels with it), fit to the window or 1:1. Reports the pixel under the
// cursor, and in picking mode left clicks and dragged rectangles in image pixels (with the keyboard
// modifiers, so Shift can mean "not this"). Pixel centres are at integer coordinates (OpenCV's
// convention).
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QWidget>
#include <cstdint>
#include <optional>
#include <vector>

#include "vision/pipeline/overlay.h"

namespace sv::widgets {

class ImageView : public QWidget {
  Q_OBJECT

 public:
  enum class Interaction { kPan, kPick };

  explicit ImageView(QWidget* parent = nullptr);

  void SetImage(QImage image);
  const QImage& image() const { return image_; }
  void SetShapes(std::vector<vision::OverlayShape> shapes);
  // The detection drawn emphasised (its layer and index); nullopt: none.
  void SetHighlight(std::optional<std::pair<vision::OverlayLayer, int>> highlight);
  void SetPlaceholder(const QString& text);  // shown while there is no image
  void SetInteraction(Interaction interaction);
  Interaction interaction() const { return interaction_; }

  void FitToWindow();
  void ActualSize();  // 1:1, centred on what is in the middle now
  void ZoomBy(double factor, QPointF widget_anchor);
  bool fit() const { return fit_; }
  double scale() const { return scale_; }  // widget px per image px
  // How often the image and its shapes were composed for painting (a repaint that changes neither
  // reuses the last composition).
  int compositions() const { return compositions_; }

  // Widget position <-> image pixel (nullopt outside the image).
  std::optional<QPointF> ToImage(const QPointF& widget_pos) const;
  QPointF ToWidget(const QPointF& image_px) const;
  QSize sizeHint() const override { return {800, 600}; }

 signals:
  void HoverPixel(std::optional<QPointF> pixel);
  void PixelClicked(QPointF pixel, Qt::KeyboardModifiers modifiers);
  void RectangleSelected(QRectF pixels, Qt::KeyboardModifiers modifiers);
  void ZoomChanged(double scale);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void ApplyFit();
  void PaintShapes(class QPainter& painter) const;
  void Compose() const;  // composed_ from the image, the shapes and the view

  QImage image_;
  mutable QImage drawn_;  // image_ as painted: reduced to scale_ (when below 1) and in RGB32
  mutable qint64 drawn_key_ = 0;
  mutable double drawn_scale_ = 0.0;
  // What composed_ shows: the image, the shapes (with the highlight), the view and the widget.
  struct ComposedKey {
    qint64 image = 0;
    uint64_t shapes = 0;
    double scale = 0.0;
    QPointF offset;
    QSize size;
    qreal dpr = 0.0;
    bool operator==(const ComposedKey&) const = default;
  };
  mutable QImage composed_;
  mutable ComposedKey composed_key_;
  mutable int compositions_ = 0;
  std::vector<vision::OverlayShape> shapes_;
  uint64_t shapes_generation_ = 0;  // counts changes of shapes_ and highlight_
  std::optional<std::pair<vision::OverlayLayer, int>> highlight_;
  QString placeholder_;
  Interaction interaction_ = Interaction::kPan;
  bool fit_ = true;
  double scale_ = 1.0;
  QPointF offset_;  // widget position of the image's top-left corner (pixel (0, 0)'s corner)
  // Mouse state.
  enum class Drag { kNone, kPan, kPick } drag_ = Drag::kNone;
  QPointF press_pos_, last_pos_;
  Qt::KeyboardModifiers press_modifiers_;
  bool dragged_ = false;
};

}  // namespace sv::widgets
