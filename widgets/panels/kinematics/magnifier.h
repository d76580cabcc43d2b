#pragma once
// Magnifier: the frame around one pixel, enlarged (each image pixel a zoom x zoom block, pixel
// centres at integer coordinates as everywhere), with a crosshair at the centre and a ring at the
// marked point. It follows the cursor over the image; while a correspondence waits for its field
// point it holds still around the click, and a click in it moves the click to that sub-pixel
// (Picked, in frame pixels).
#include <QImage>
#include <QPointF>
#include <QWidget>
#include <optional>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace sv::widgets {

class Magnifier : public QWidget {
  Q_OBJECT

 public:
  explicit Magnifier(QWidget* parent = nullptr);
  void SetFrame(const cv::Mat& bgr);  // shared, not copied
  void SetCentre(const Eigen::Vector2d& frame_px);
  void SetMark(std::optional<Eigen::Vector2d> frame_px);
  void SetZoom(int zoom);  // widget px per image px; [2, 32]
  int zoom() const { return zoom_; }
  const Eigen::Vector2d& centre() const { return centre_; }
  // Frame pixel <-> widget position.
  QPointF ToWidget(const Eigen::Vector2d& frame_px) const;
  Eigen::Vector2d ToFrame(const QPointF& widget_px) const;
  QSize sizeHint() const override { return {176, 176}; }

 signals:
  void Picked(QPointF frame_px);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  cv::Mat bgr_;
  Eigen::Vector2d centre_{0, 0};
  std::optional<Eigen::Vector2d> mark_;
  int zoom_ = 8;
};

}  // namespace sv::widgets
