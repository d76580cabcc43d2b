#pragma once
// The correspondence table (model/view over the controller's Correspondences): number, name,
// frame, pixel, field point, and the residual at the last result, coloured by size (green below
// 1 px, amber below 3 px, red above; the worst one bold). Name, pixel and field point are edited
// in place ("412.5, 301.0"); every edit is one step of the controller's undo history.
#include <QAbstractTableModel>

namespace sv::widgets {

class KinematicsController;

class CorrespondenceModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kNumber, kName, kFrame, kPixel, kField, kResidual, kColumnCount };
  explicit CorrespondenceModel(KinematicsController* controller, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : kColumnCount; }
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;

  // "a, b" -> two numbers (also "a b", "a; b"); false when it is not two numbers.
  static bool ParsePair(const QString& text, double& a, double& b);

 private:
  KinematicsController* controller_;
};

}  // namespace sv::widgets
