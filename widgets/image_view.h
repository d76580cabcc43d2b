#pragma once
// ImageView: shows one frame scaled to fit, keeping its aspect ratio, and maps widget positions
// back to image pixels (for clicking field points and sampling colours).
#include <QImage>
#include <QPointF>
#include <QWidget>
#include <optional>

namespace sv::widgets {

class ImageView : public QWidget {
  Q_OBJECT

 public:
  explicit ImageView(QWidget* parent = nullptr);

  void SetImage(QImage image);
  const QImage& image() const { return image_; }
  // The image pixel under a widget position; nullopt outside the image.
  std::optional<QPointF> ToImage(const QPointF& widget_pos) const;
  QSize sizeHint() const override { return {640, 480}; }

 signals:
  void PixelClicked(QPointF pixel);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  QRectF TargetRect() const;
  QImage image_;
};

}  // namespace sv::widgets
