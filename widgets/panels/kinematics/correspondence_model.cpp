#include "widgets/panels/kinematics/correspondence_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QRegularExpression>
#include <cmath>

#include "widgets/panels/kinematics/kinematics_controller.h"

namespace sv::widgets {

CorrespondenceModel::CorrespondenceModel(KinematicsController* controller, QObject* parent)
    : QAbstractTableModel(parent), controller_(controller) {
  // The controller has already changed its rows when it says so: a reset keeps the views right
  // for inserts and removals alike (the selection is restored by the panel where it matters).
  connect(controller_, &KinematicsController::RowsInserted, this, [this] {
    beginResetModel();
    endResetModel();
  });
  connect(controller_, &KinematicsController::RowsRemoved, this, [this] {
    beginResetModel();
    endResetModel();
  });
  connect(controller_, &KinematicsController::RowsReset, this, [this] {
    beginResetModel();
    endResetModel();
  });
  connect(controller_, &KinematicsController::RowChanged, this,
          [this](int row) { emit dataChanged(index(row, 0), index(row, kColumnCount - 1)); });
  connect(controller_, &KinematicsController::ResidualsChanged, this, [this] {
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
  });
}

int CorrespondenceModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(controller_->correspondences().size());
}

bool CorrespondenceModel::ParsePair(const QString& text, double& a, double& b) {
  const QStringList parts = text.trimmed().split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
  if (parts.size() != 2) return false;
  bool ok_a = false, ok_b = false;
  a = parts[0].toDouble(&ok_a);
  b = parts[1].toDouble(&ok_b);
  return ok_a && ok_b && std::isfinite(a) && std::isfinite(b);
}

QVariant CorrespondenceModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const size_t row = static_cast<size_t>(index.row());
  const Correspondence& c = controller_->correspondences()[row];
  const bool has_residual = row < controller_->residuals().size() && controller_->residuals()[row].has_value();
  const double residual_px = has_residual ? *controller_->residuals()[row] : 0.0;
  const bool worst = controller_->worst_row() == index.row();
  if (role == Qt::DisplayRole || role == Qt::EditRole) {
    switch (index.column()) {
      case kNumber: return index.row() + 1;
      case kName: return KinematicsController::RowTitle(c);
      case kFrame: return c.frame_index >= 0 ? QVariant(static_cast<qlonglong>(c.frame_index)) : QVariant(tr("—"));
      case kPixel: return QStringLiteral("%1, %2").arg(c.pixel.x(), 0, 'f', 2).arg(c.pixel.y(), 0, 'f', 2);
      case kField: return QStringLiteral("%1, %2").arg(c.field_m.x(), 0, 'f', 3).arg(c.field_m.y(), 0, 'f', 3);
      case kResidual: return has_residual ? QVariant(QString::number(residual_px, 'f', 2)) : QVariant();
    }
  }
  if (role == Qt::ToolTipRole) {
    if (index.column() == kField && !c.pose_known) return tr("Imported: the point in the robot's ego frame (its pose on the field is not known)");
    if (index.column() == kFrame && !c.frame_name.empty()) return QString::fromStdString(c.frame_name);
    if (index.column() == kResidual) return tr("Distance from the clicked pixel to the field point projected with the result's offsets, px");
  }
  if (role == Qt::BackgroundRole && index.column() == kResidual && has_residual) {
    if (residual_px < 1.0) return QBrush(QColor(190, 235, 190));
    if (residual_px < 3.0) return QBrush(QColor(250, 225, 160));
    return QBrush(QColor(245, 170, 170));
  }
  if (role == Qt::FontRole && worst && has_residual) {
    QFont f;
    f.setBold(true);
    return f;
  }
  if (role == Qt::TextAlignmentRole && index.column() != kName) return int(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant CorrespondenceModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
  switch (section) {
    case kNumber: return tr("#");
    case kName: return tr("Name");
    case kFrame: return tr("Frame");
    case kPixel: return tr("Pixel (u, v)");
    case kField: return tr("Field point (x, y) m");
    case kResidual: return tr("Residual px");
  }
  return {};
}

Qt::ItemFlags CorrespondenceModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.column() == kName || index.column() == kPixel || index.column() == kField) f |= Qt::ItemIsEditable;
  return f;
}

bool CorrespondenceModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount()) return false;
  Correspondence c = controller_->correspondences()[static_cast<size_t>(index.row())];
  const QString text = value.toString();
  double a = 0, b = 0;
  switch (index.column()) {
    case kName:
      if (text.trimmed().isEmpty() || text == KinematicsController::RowTitle(c)) return false;
      c.name = text.trimmed().toStdString();
      c.feature.reset();  // renamed: no longer the feature's name (its point stays)
      break;
    case kPixel:
      if (!ParsePair(text, a, b)) return false;
      c.pixel = {a, b};
      break;
    case kField:
      if (!ParsePair(text, a, b)) return false;
      c.field_m = {a, b};
      if (c.feature && (c.feature->position_m - c.field_m).norm() > 1e-9) c.feature.reset();
      break;
    default: return false;
  }
  controller_->Edit(index.row(), std::move(c));
  return true;
}

}  // namespace sv::widgets
