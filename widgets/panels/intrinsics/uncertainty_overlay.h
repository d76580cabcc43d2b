#pragma once
// UncertaintyOverlay: the projection uncertainty heat map laid translucently over the image view
// (a child widget of the ImageView, transparent for the mouse, following its zoom and pan: it is
// painted whenever the view is), with its colour scale in a corner. The heat image covers the whole
// frame of `image` px; it is shown only while the view shows a frame of that size.
#include <QImage>
#include <QPointer>
#include <QString>
#include <QWidget>
#include <opencv2/core/types.hpp>

namespace sv::widgets {

class ImageView;

class UncertaintyOverlay : public QWidget {
  Q_OBJECT

 public:
  explicit UncertaintyOverlay(ImageView* view);
  // The heat map of a frame of `image` px, the top of its scale and the legend's text (translated).
  void SetHeat(QImage heat, cv::Size image, double scale_px, const QString& legend);
  void SetWanted(bool on);  // the toggle (and the panel active, the camera image shown)
  const QImage& heat() const { return heat_; }
  double scale_px() const { return scale_px_; }
  const QString& legend() const { return legend_; }
  // Whether it draws now: wanted, a heat map, and the view shows a frame of its size.
  bool drawing() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;

 private:
  void Follow();

  QPointer<ImageView> view_;
  QImage heat_;
  cv::Size image_;
  double scale_px_ = 0.0;
  QString legend_;
  bool wanted_ = false;
};

}  // namespace sv::widgets
