#pragma once
// Table models of the Pipeline panel (model/view over Qt-free values): the per-stage times
// (StageStats) and the current frame's detections (DetectionRows).
#include <QAbstractTableModel>
#include <vector>

#include "widgets/panels/pipeline/detection_rows.h"
#include "widgets/panels/pipeline/stage_stats.h"

namespace sv::widgets {

class StageTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  using QAbstractTableModel::QAbstractTableModel;
  void SetRows(std::vector<StageStats::Row> rows);
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : 5; }
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<StageStats::Row> rows_;
};

class DetectionsModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  using QAbstractTableModel::QAbstractTableModel;
  void SetRows(std::vector<DetectionRow> rows);
  const DetectionRow* Row(int row) const;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : 4; }
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  static QString LayerName(vision::OverlayLayer layer);

 private:
  std::vector<DetectionRow> rows_;
};

}  // namespace sv::widgets
