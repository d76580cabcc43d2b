#include "widgets/panels/pipeline/pipeline_models.h"

namespace sv::widgets {

void StageTableModel::SetRows(std::vector<StageStats::Row> rows) {
  if (rows.size() != rows_.size()) {
    beginResetModel();
    rows_ = std::move(rows);
    endResetModel();
    return;
  }
  rows_ = std::move(rows);
  if (!rows_.empty()) emit dataChanged(index(0, 0), index(static_cast<int>(rows_.size()) - 1, 4));
}

int StageTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(rows_.size()); }

QVariant StageTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows_.size())) return {};
  const StageStats::Row& r = rows_[static_cast<size_t>(index.row())];
  if (role == Qt::TextAlignmentRole) return index.column() == 0 ? QVariant() : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case 0: return r.stage == "total" ? tr("total") : QString::fromStdString(r.stage);
    case 1: return QString::number(r.min, 'f', 2);
    case 2: return QString::number(r.median, 'f', 2);
    case 3: return QString::number(r.max, 'f', 2);
    case 4: return QString::number(r.last, 'f', 2);
  }
  return {};
}

QVariant StageTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole || orientation != Qt::Horizontal) return {};
  switch (section) {
    case 0: return tr("Stage");
    case 1: return tr("Min (ms)");
    case 2: return tr("Median (ms)");
    case 3: return tr("Max (ms)");
    case 4: return tr("Last (ms)");
  }
  return {};
}

void DetectionsModel::SetRows(std::vector<DetectionRow> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
}

const DetectionRow* DetectionsModel::Row(int row) const {
  return row >= 0 && row < static_cast<int>(rows_.size()) ? &rows_[static_cast<size_t>(row)] : nullptr;
}

int DetectionsModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(rows_.size()); }

QString DetectionsModel::LayerName(vision::OverlayLayer layer) {
  switch (layer) {
    case vision::OverlayLayer::kHorizon: return tr("horizon");
    case vision::OverlayLayer::kFieldBoundary: return tr("field boundary");
    case vision::OverlayLayer::kBall: return tr("ball");
    case vision::OverlayLayer::kLines: return tr("field line");
    case vision::OverlayLayer::kCircle: return tr("centre circle");
    case vision::OverlayLayer::kGoalPosts: return tr("goal post");
    case vision::OverlayLayer::kObstacles: return tr("obstacle");
  }
  return {};
}

QVariant DetectionsModel::data(const QModelIndex& index, int role) const {
  const DetectionRow* r = Row(index.row());
  if (!r) return {};
  if (role == Qt::TextAlignmentRole) return index.column() == 0 ? QVariant() : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case 0: return LayerName(r->layer);
    case 1: return QStringLiteral("%1, %2").arg(r->image_px.x(), 0, 'f', 0).arg(r->image_px.y(), 0, 'f', 0);
    case 2: return r->ego_m ? QStringLiteral("%1, %2").arg(r->ego_m->x(), 0, 'f', 2).arg(r->ego_m->y(), 0, 'f', 2) : QStringLiteral("–");
    case 3: return QString::number(r->probability, 'f', 2);
  }
  return {};
}

QVariant DetectionsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole || orientation != Qt::Horizontal) return {};
  switch (section) {
    case 0: return tr("Detection");
    case 1: return tr("Image (px)");
    case 2: return tr("Ground (m)");
    case 3: return tr("Probability");
  }
  return {};
}

}  // namespace sv::widgets
