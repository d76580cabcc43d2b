#include "widgets/panels/samples/sample_grid_model.h"

#include "widgets/core/image_conversion.h"
#include "widgets/panels/samples/sample_collector.h"

namespace sv::widgets {

SampleGridModel::SampleGridModel(const SampleCollector* collector, QObject* parent) : QAbstractListModel(parent), collector_(collector) {}

void SampleGridModel::SetFilter(Filter filter) {
  filter_ = filter;
  Refresh();
}

void SampleGridModel::Refresh() {
  beginResetModel();
  ids_.clear();
  if (const calibration::SampleSet* set = collector_->set()) {
    for (const calibration::SampleEntry& e : set->entries()) {
      const bool pos = e.label == calibration::SampleLabel::kPositive;
      const bool keep = filter_ == Filter::kAll || (filter_ == Filter::kPositives && pos) ||
                        (filter_ == Filter::kOriginalPositives && pos && !e.augmented) || (filter_ == Filter::kNegatives && !pos);
      if (keep) ids_.push_back(e.id);
    }
    // Thumbnails of samples that are gone are dropped (ids are never reused).
    for (auto it = thumbs_.begin(); it != thumbs_.end();) it = set->Find(it->first) ? std::next(it) : thumbs_.erase(it);
  }
  endResetModel();
}

int SampleGridModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(ids_.size()); }

int SampleGridModel::IdAt(int row) const { return row >= 0 && row < static_cast<int>(ids_.size()) ? ids_[static_cast<size_t>(row)] : -1; }

QPixmap SampleGridModel::Thumbnail(int id) const {
  if (auto it = thumbs_.find(id); it != thumbs_.end()) return it->second;
  QPixmap pix;
  const calibration::SampleSet* set = collector_->set();
  const calibration::SampleEntry* e = set ? set->Find(id) : nullptr;
  if (e) {
    auto crop = set->LoadCrop(*e);
    if (crop) pix = QPixmap::fromImage(ToQImage(crop.value()).scaled(kThumbPx, kThumbPx, Qt::KeepAspectRatio, Qt::SmoothTransformation));
  }
  thumbs_[id] = pix;
  return pix;
}

QVariant SampleGridModel::data(const QModelIndex& index, int role) const {
  const int id = IdAt(index.row());
  const calibration::SampleSet* set = collector_->set();
  const calibration::SampleEntry* e = set && id >= 0 ? set->Find(id) : nullptr;
  if (!e) return {};
  switch (role) {
    case Qt::DecorationRole: return Thumbnail(id);
    case Qt::DisplayRole: return QStringLiteral("%1%2").arg(e->label == calibration::SampleLabel::kPositive ? "+" : "−").arg(id);
    case Qt::ToolTipRole:
      return tr("Sample %1: %2%3\nfrom %4, frame %5, box %6 x %7 at %8, %9")
          .arg(id)
          .arg(e->label == calibration::SampleLabel::kPositive ? tr("ball") : tr("not a ball"))
          .arg(e->augmented ? tr(" (augmented: %1 of %2)").arg(QString::fromStdString(e->transform)).arg(e->parent) : QString())
          .arg(QString::fromStdString(e->origin.source))
          .arg(e->origin.frame)
          .arg(e->box.width)
          .arg(e->box.height)
          .arg(e->box.x)
          .arg(e->box.y);
    case kIdRole: return id;
    default: return {};
  }
}

}  // namespace sv::widgets
