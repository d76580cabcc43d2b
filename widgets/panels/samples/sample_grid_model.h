#pragma once
// The sample set as a grid of thumbnails (model/view over SampleSet's entries), filtered by label:
// every sample, the positives (originals and their augmented versions), the original positives
// only, or the negatives. Thumbnails are read from the crops once and kept.
#include <QAbstractListModel>
#include <QPixmap>
#include <map>
#include <vector>

#include "calibration/ball/sample_set.h"

namespace sv::widgets {

class SampleCollector;

class SampleGridModel : public QAbstractListModel {
  Q_OBJECT

 public:
  enum class Filter { kAll, kPositives, kOriginalPositives, kNegatives };
  enum Role { kIdRole = Qt::UserRole + 1 };
  static constexpr int kThumbPx = 56;

  explicit SampleGridModel(const SampleCollector* collector, QObject* parent = nullptr);
  void SetFilter(Filter filter);
  Filter filter() const { return filter_; }
  void Refresh();  // the set changed

  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  int IdAt(int row) const;
  // The thumbnail of a sample (cached).
  QPixmap Thumbnail(int id) const;

 private:
  const SampleCollector* collector_;
  Filter filter_ = Filter::kAll;
  std::vector<int> ids_;
  mutable std::map<int, QPixmap> thumbs_;
};

}  // namespace sv::widgets
