#pragma once
// FieldDiagram: the field to scale (the field model of the given dimensions: lines, circle, marks,
// goals), the robot's pose on it and the correspondences' field points. A left click is a field
// point (FieldClicked, in field metres; the controller snaps it); while the cursor moves, the
// feature a click would snap to is ringed and named. Dragging the robot moves it; dragging with
// Shift, or with the right button, turns it towards the cursor (PoseDragged, also while dragging).
// Field x points right, field y up (the opponent goal on the right, the left touch line on top).
#include <QPointF>
#include <QWidget>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vision/geometry/field_features.h"
#include "vision/geometry/field_model.h"

namespace sv::widgets {

class FieldDiagram : public QWidget {
  Q_OBJECT

 public:
  struct Point {
    Eigen::Vector2d field_m{0, 0};
    int number = 0;          // shown next to it (the table's row number)
    bool on_frame = false;   // clicked on the frame shown now (drawn bright)
    bool worst = false;      // the worst residual (drawn red)
  };

  explicit FieldDiagram(QWidget* parent = nullptr);
  void SetField(const vision::FieldDimensions& field, std::vector<vision::FieldFeature> features);
  void SetPose(const vision::FieldPose& pose, std::optional<double> head_yaw_rad = std::nullopt);
  void SetPoints(std::vector<Point> points);
  void SetSnapRadius(double radius_m) { snap_radius_m_ = radius_m; }
  // Whether a field click is awaited (a pending image click): features are drawn, the cursor is a cross.
  void SetAwaiting(bool awaiting);

  // Field metres <-> widget pixels.
  QPointF ToWidget(const Eigen::Vector2d& field_m) const;
  Eigen::Vector2d ToField(const QPointF& widget_px) const;
  double scale() const { return scale_; }  // px per m
  const std::optional<vision::FieldFeature>& hovered() const { return hovered_; }
  QSize sizeHint() const override { return {460, 330}; }
  QSize minimumSizeHint() const override { return {240, 170}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int width) const override;

 signals:
  void FieldClicked(QPointF field_m);
  void PoseDragged(double x_m, double y_m, double theta_rad);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void Layout();
  double extent_x() const { return field_.length_m + 2 * field_.border_strip_m; }
  double extent_y() const { return field_.width_m + 2 * field_.border_strip_m; }

  vision::FieldDimensions field_;
  std::vector<vision::FieldFeature> features_;
  vision::FieldPose pose_;
  std::optional<double> head_yaw_rad_;
  std::vector<Point> points_;
  double snap_radius_m_ = 0.3;
  bool awaiting_ = false;
  std::optional<vision::FieldFeature> hovered_;
  double scale_ = 40.0;
  QPointF origin_;  // widget position of the field origin
  enum class Drag { kNone, kClick, kMove, kTurn } drag_ = Drag::kNone;
  QPointF press_pos_;
  bool moved_ = false;
};

}  // namespace sv::widgets
