#include "widgets/panels/intrinsics/view_table_model.h"

#include <QBrush>
#include <QColor>

#include "widgets/panels/intrinsics/intrinsics_controller.h"

namespace sv::widgets {

ViewTableModel::ViewTableModel(IntrinsicsController* controller, QObject* parent)
    : QAbstractTableModel(parent), controller_(controller) {}

int ViewTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(controller_->views().size());
}

int ViewTableModel::IdAt(int row) const {
  const auto& v = controller_->views();
  return row >= 0 && row < static_cast<int>(v.size()) ? v[static_cast<size_t>(row)]->id : -1;
}

void ViewTableModel::Refresh() {
  beginResetModel();
  endResetModel();
}

QVariant ViewTableModel::data(const QModelIndex& index, int role) const {
  const auto& views = controller_->views();
  if (!index.isValid() || index.row() >= static_cast<int>(views.size())) return {};
  const CapturedView& v = *views[static_cast<size_t>(index.row())];
  if (role == kIdRole) return v.id;
  const std::optional<double> rms = controller_->ViewRms(v.id);
  switch (index.column()) {
    case kView:
      if (role == Qt::DisplayRole) return QString::fromStdString(v.view.name);
      if (role == Qt::DecorationRole) return v.thumbnail;
      if (role == Qt::ToolTipRole) return QString::fromStdString(v.view.name);
      break;
    case kPoints:
      if (role == Qt::DisplayRole) return static_cast<int>(v.view.corners.size());
      if (role == Qt::TextAlignmentRole) return static_cast<int>(Qt::AlignRight | Qt::AlignVCenter);
      break;
    case kRms:
      if (role == Qt::DisplayRole) return rms ? QString::number(*rms, 'f', 3) : QStringLiteral("–");
      if (role == Qt::TextAlignmentRole) return static_cast<int>(Qt::AlignRight | Qt::AlignVCenter);
      if (role == Qt::ForegroundRole && rms)
        return QBrush(*rms < 0.5 ? QColor(0, 130, 0) : *rms < 1.0 ? QColor(200, 120, 0) : QColor(190, 0, 30));
      break;
    default: break;
  }
  return {};
}

QVariant ViewTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case kView: return tr("View");
    case kPoints: return tr("Points");
    case kRms: return tr("RMS px");
    default: return {};
  }
}

}  // namespace sv::widgets
