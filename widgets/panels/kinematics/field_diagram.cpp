#include "widgets/panels/kinematics/field_diagram.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <cmath>

#include "widgets/panels/kinematics/kinematics_controller.h"

namespace sv::widgets {
namespace {

constexpr double kRobotGrabPx = 14.0;  // how near the robot a press grabs it
constexpr double kClickSlopPx = 4.0;   // a press that moves less than this is a click

}  // namespace

FieldDiagram::FieldDiagram(QWidget* parent) : QWidget(parent), features_(vision::FieldFeatures(field_)) {
  setMouseTracking(true);
  setMinimumSize(minimumSizeHint());
  QSizePolicy p(QSizePolicy::Expanding, QSizePolicy::Preferred);
  p.setHeightForWidth(true);
  setSizePolicy(p);
}

int FieldDiagram::heightForWidth(int width) const { return static_cast<int>(std::lround(width * extent_y() / extent_x())); }

void FieldDiagram::SetField(const vision::FieldDimensions& field, std::vector<vision::FieldFeature> features) {
  field_ = field;
  features_ = std::move(features);
  hovered_.reset();
  Layout();
  updateGeometry();
  update();
}

void FieldDiagram::SetPose(const vision::FieldPose& pose, std::optional<double> head_yaw_rad) {
  pose_ = pose;
  head_yaw_rad_ = head_yaw_rad;
  update();
}

void FieldDiagram::SetPoints(std::vector<Point> points) {
  points_ = std::move(points);
  update();
}

void FieldDiagram::SetAwaiting(bool awaiting) {
  awaiting_ = awaiting;
  setCursor(awaiting ? Qt::CrossCursor : Qt::ArrowCursor);
  update();
}

void FieldDiagram::Layout() {
  const double s = std::min(width() / extent_x(), height() / extent_y());
  scale_ = s > 0 ? s : 1.0;
  origin_ = QPointF(width() / 2.0, height() / 2.0);
}

void FieldDiagram::resizeEvent(QResizeEvent* event) {
  Layout();
  QWidget::resizeEvent(event);
}

QPointF FieldDiagram::ToWidget(const Eigen::Vector2d& p) const { return {origin_.x() + p.x() * scale_, origin_.y() - p.y() * scale_}; }

Eigen::Vector2d FieldDiagram::ToField(const QPointF& w) const {
  return {(w.x() - origin_.x()) / scale_, (origin_.y() - w.y()) / scale_};
}

void FieldDiagram::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().window());
  const QRectF carpet(ToWidget({-extent_x() / 2, extent_y() / 2}), ToWidget({extent_x() / 2, -extent_y() / 2}));
  p.fillRect(carpet, QColor(46, 125, 50));
  const double line_px = std::max(1.0, field_.line_width_m * scale_);
  QPen white(Qt::white, line_px);
  p.setPen(white);
  for (const vision::FieldSegment& s : vision::FieldLines(field_)) p.drawLine(ToWidget(s.a), ToWidget(s.b));
  for (const vision::FieldSegment& s : vision::FieldMarks(field_)) p.drawLine(ToWidget(s.a), ToWidget(s.b));
  const double r = vision::CentreCircleRadius(field_) * scale_;
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(ToWidget({0, 0}), r, r);
  // Goals: the posts, and the net's outline behind the goal line.
  const std::vector<Eigen::Vector2d> posts = vision::GoalPostPositions(field_);
  p.setPen(QPen(QColor(220, 220, 220), 1, Qt::DashLine));
  for (size_t i = 0; i + 1 < posts.size(); i += 2) {
    const double back = posts[i].x() + (posts[i].x() < 0 ? -field_.goal_depth_m : field_.goal_depth_m);
    p.drawPolyline(QPolygonF({ToWidget(posts[i]), ToWidget({back, posts[i].y()}), ToWidget({back, posts[i + 1].y()}),
                              ToWidget(posts[i + 1])}));
  }
  p.setPen(Qt::NoPen);
  p.setBrush(Qt::white);
  const double post_r = std::max(2.5, field_.goal_post_diameter_m / 2 * scale_);
  for (const Eigen::Vector2d& g : posts) p.drawEllipse(ToWidget(g), post_r, post_r);

  // The features a click snaps to (while one is awaited), and the one under the cursor.
  if (awaiting_) {
    p.setBrush(QColor(255, 235, 59));
    for (const vision::FieldFeature& f : features_) p.drawEllipse(ToWidget(f.position_m), 2.5, 2.5);
  }
  if (hovered_) {
    p.setPen(QPen(QColor(255, 235, 59), 2));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(ToWidget(hovered_->position_m), 7, 7);
  }

  // The correspondences' field points.
  QFont small = font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
  p.setFont(small);
  for (const Point& pt : points_) {
    const QColor c = pt.worst ? QColor(229, 57, 53) : pt.on_frame ? QColor(0, 229, 255) : QColor(180, 200, 210);
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(c);
    const QPointF w = ToWidget(pt.field_m);
    p.drawEllipse(w, 4, 4);
    p.setPen(c);
    p.drawText(w + QPointF(5, -5), QString::number(pt.number));
  }

  // The robot: a disc with its heading, and the camera's heading (head yaw) dashed.
  const QPointF at = ToWidget({pose_.x_m, pose_.y_m});
  const double len = std::max(18.0, 0.5 * scale_);
  auto towards = [&](double theta, double l) { return at + QPointF(std::cos(theta) * l, -std::sin(theta) * l); };
  if (head_yaw_rad_) {
    p.setPen(QPen(QColor(255, 160, 0), 1.5, Qt::DashLine));
    p.drawLine(at, towards(pose_.theta_rad + *head_yaw_rad_, 2.2 * len));
  }
  p.setPen(QPen(Qt::black, 1));
  p.setBrush(QColor(255, 193, 7));
  p.drawEllipse(at, 7, 7);
  p.setPen(QPen(QColor(255, 193, 7), 3));
  p.drawLine(at, towards(pose_.theta_rad, len));

  if (hovered_) {
    p.setFont(font());
    const QString name = KinematicsController::FeatureTitle(*hovered_);
    const QRectF box(6, height() - 6 - p.fontMetrics().height() - 4, p.fontMetrics().horizontalAdvance(name) + 10,
                     p.fontMetrics().height() + 4);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 170));
    p.drawRect(box);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, name);
  }
}

void FieldDiagram::mousePressEvent(QMouseEvent* event) {
  press_pos_ = event->position();
  moved_ = false;
  const double to_robot = std::hypot(event->position().x() - ToWidget({pose_.x_m, pose_.y_m}).x(),
                                     event->position().y() - ToWidget({pose_.x_m, pose_.y_m}).y());
  const bool turn = event->button() == Qt::RightButton || (event->modifiers() & Qt::ShiftModifier);
  if (event->button() == Qt::LeftButton && !turn) drag_ = to_robot <= kRobotGrabPx ? Drag::kMove : Drag::kClick;
  else if (turn) drag_ = Drag::kTurn;
  else drag_ = Drag::kNone;
}

void FieldDiagram::mouseMoveEvent(QMouseEvent* event) {
  const Eigen::Vector2d f = ToField(event->position());
  if (drag_ != Drag::kNone && (event->position() - press_pos_).manhattanLength() > kClickSlopPx) moved_ = true;
  if (drag_ == Drag::kMove && moved_) {
    emit PoseDragged(f.x(), f.y(), pose_.theta_rad);
  } else if (drag_ == Drag::kTurn) {
    const double dx = f.x() - pose_.x_m, dy = f.y() - pose_.y_m;
    if (std::hypot(dx, dy) > 1e-3) emit PoseDragged(pose_.x_m, pose_.y_m, std::atan2(dy, dx));
  }
  const auto h = vision::SnapToFeature(features_, f, snap_radius_m_);
  const bool changed = h.has_value() != hovered_.has_value() || (h && hovered_ && h->name() != hovered_->name());
  hovered_ = h;
  if (changed) update();
}

void FieldDiagram::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::kClick && !moved_) {
    const Eigen::Vector2d f = ToField(event->position());
    emit FieldClicked(QPointF(f.x(), f.y()));
  }
  drag_ = Drag::kNone;
}

void FieldDiagram::leaveEvent(QEvent* event) {
  if (hovered_) {
    hovered_.reset();
    update();
  }
  QWidget::leaveEvent(event);
}

}  // namespace sv::widgets
