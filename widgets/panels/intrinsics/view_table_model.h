#pragma once
// The captured views as a table (model/view over the controller's views): the view (its
// thumbnail with the points drawn, and its name), its points, and its RMS reprojection error at
// the last calibration (coloured: green below 0.5 px, amber below 1 px, red above).
#include <QAbstractTableModel>

namespace sv::widgets {

class IntrinsicsController;

class ViewTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kView, kPoints, kRms, kColumnCount };
  enum Role { kIdRole = Qt::UserRole + 1 };
  explicit ViewTableModel(IntrinsicsController* controller, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : kColumnCount; }
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  int IdAt(int row) const;
  void Refresh();  // the views or their errors changed

 private:
  IntrinsicsController* controller_;
};

}  // namespace sv::widgets
