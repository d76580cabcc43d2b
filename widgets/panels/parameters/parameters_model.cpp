#include "widgets/panels/parameters/parameters_model.h"

#include <QAbstractProxyModel>
#include <QDoubleSpinBox>
#include <QFont>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSpinBox>
#include <cmath>

#include "widgets/config/config_document.h"

namespace sv::widgets {
namespace {

constexpr quintptr kSectionId = 0;  // internal id of section rows; key rows carry section + 1

QVariant ToVariant(const vision::ParameterValue& v) {
  if (std::holds_alternative<int>(v)) return std::get<int>(v);
  if (std::holds_alternative<double>(v)) return std::get<double>(v);
  if (std::holds_alternative<bool>(v)) return std::get<bool>(v);
  return QString::fromStdString(vision::FormatParameterValue(v));
}

// "[x, y, z]" or "x y z".
std::optional<Eigen::Vector3d> ParseVec3(const QString& text) {
  const QStringList parts = QString(text).remove('[').remove(']').split(QRegularExpression("[,\\s]+"), Qt::SkipEmptyParts);
  if (parts.size() != 3) return std::nullopt;
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    bool ok = false;
    v[i] = parts[i].toDouble(&ok);
    if (!ok || !std::isfinite(v[i])) return std::nullopt;
  }
  return v;
}

int Decimals(const vision::ParameterInfo& p) {
  const double span = p.max - p.min;
  if (span <= 1) return 3;
  if (span <= 100) return 2;
  return 1;
}

}  // namespace

ParametersModel::ParametersModel(ConfigDocument* document, QObject* parent) : QAbstractItemModel(parent), doc_(document) {
  for (const vision::ParameterInfo& p : vision::PipelineParameters()) {
    if (sections_.empty() || sections_.back().name != p.section) sections_.push_back({p.section, p.section_meaning, {}});
    sections_.back().params.push_back(&p);
  }
  shown_ = doc_->config();
  connect(doc_, &ConfigDocument::Changed, this, &ParametersModel::Refresh);
}

void ParametersModel::Refresh() {
  // Only the rows whose value changed (and their sections): a view re-lays out every row it is
  // told of, tens of ms for all of them, and most changes touch one parameter or none (a new ball
  // model).
  const vision::PipelineConfig& now = doc_->config();
  for (int s = 0; s < static_cast<int>(sections_.size()); ++s) {
    const QModelIndex parent = index(s, 0);
    bool any = false;
    const auto& params = sections_[static_cast<size_t>(s)].params;
    for (int k = 0; k < static_cast<int>(params.size()); ++k) {
      const std::string& key = params[static_cast<size_t>(k)]->key;
      if (vision::SameParameterValue(vision::GetParameter(shown_, key).value(), vision::GetParameter(now, key).value())) continue;
      emit dataChanged(index(k, 0, parent), index(k, kColumns - 1, parent));
      any = true;
    }
    if (any) emit dataChanged(parent, index(s, kColumns - 1));
  }
  shown_ = now;
}

QModelIndex ParametersModel::index(int row, int column, const QModelIndex& parent) const {
  if (row < 0 || column < 0 || column >= kColumns) return {};
  if (!parent.isValid()) return row < static_cast<int>(sections_.size()) ? createIndex(row, column, kSectionId) : QModelIndex();
  if (parent.internalId() != kSectionId) return {};
  const auto& sec = sections_[static_cast<size_t>(parent.row())];
  if (row >= static_cast<int>(sec.params.size())) return {};
  return createIndex(row, column, static_cast<quintptr>(parent.row() + 1));
}

QModelIndex ParametersModel::parent(const QModelIndex& child) const {
  if (!child.isValid() || child.internalId() == kSectionId) return {};
  return createIndex(static_cast<int>(child.internalId() - 1), 0, kSectionId);
}

int ParametersModel::rowCount(const QModelIndex& parent) const {
  if (!parent.isValid()) return static_cast<int>(sections_.size());
  if (parent.internalId() != kSectionId || parent.column() != 0) return 0;
  return static_cast<int>(sections_[static_cast<size_t>(parent.row())].params.size());
}

const vision::ParameterInfo* ParametersModel::Info(const QModelIndex& index) const {
  if (!index.isValid() || index.internalId() == kSectionId) return nullptr;
  return sections_[static_cast<size_t>(index.internalId() - 1)].params[static_cast<size_t>(index.row())];
}

QModelIndex ParametersModel::IndexOf(const std::string& key, int column) const {
  for (size_t s = 0; s < sections_.size(); ++s)
    for (size_t k = 0; k < sections_[s].params.size(); ++k)
      if (sections_[s].params[k]->key == key) return createIndex(static_cast<int>(k), column, static_cast<quintptr>(s + 1));
  return {};
}

bool ParametersModel::IsModified(const vision::ParameterInfo& p) const {
  static const vision::PipelineConfig defaults;
  return !vision::SameParameterValue(vision::GetParameter(doc_->config(), p.key).value(), vision::GetParameter(defaults, p.key).value());
}

int ParametersModel::ModifiedCount() const {
  int n = 0;
  for (const vision::ParameterInfo& p : vision::PipelineParameters()) n += IsModified(p);
  return n;
}

QVariant ParametersModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const vision::ParameterInfo* p = Info(index);
  if (!p) {  // a section row
    const Section& s = sections_[static_cast<size_t>(index.row())];
    int changed = 0;
    for (const auto* q : s.params) changed += IsModified(*q);
    if (role == Qt::DisplayRole && index.column() == kKey)
      return changed ? tr("%1 (%2 changed)").arg(QString::fromStdString(s.name)).arg(changed) : QString::fromStdString(s.name);
    if (role == Qt::DisplayRole && index.column() == kMeaning) return QString::fromStdString(s.meaning);
    if (role == Qt::ToolTipRole) return QString::fromStdString(s.meaning);
    if (role == Qt::FontRole && changed) {
      QFont f;
      f.setBold(true);
      return f;
    }
    return {};
  }
  static const vision::PipelineConfig defaults;
  const vision::ParameterValue value = vision::GetParameter(doc_->config(), p->key).value();
  const bool modified = IsModified(*p);
  switch (role) {
    case Qt::DisplayRole:
      if (index.column() == kKey) return QString::fromStdString(p->name);
      if (index.column() == kValue) return p->type == vision::ParameterType::kBool ? QVariant() : QString::fromStdString(vision::FormatParameterValue(value));
      if (index.column() == kDefault) return QString::fromStdString(vision::FormatParameterValue(vision::GetParameter(defaults, p->key).value()));
      if (index.column() == kMeaning) return QString::fromStdString(p->meaning);
      return {};
    case Qt::EditRole:
      return index.column() == kValue ? ToVariant(value) : QVariant();
    case Qt::CheckStateRole:
      if (index.column() == kValue && p->type == vision::ParameterType::kBool) return std::get<bool>(value) ? Qt::Checked : Qt::Unchecked;
      return {};
    case Qt::ToolTipRole: {
      QString t = QString::fromStdString(p->key + ": " + p->meaning);
      if (p->type == vision::ParameterType::kInt || p->type == vision::ParameterType::kReal)
        t += tr("\nrange %1 .. %2").arg(p->min).arg(p->max);
      return t;
    }
    case Qt::FontRole:
      if (modified && (index.column() == kKey || index.column() == kValue)) {
        QFont f;
        f.setBold(true);
        return f;
      }
      return {};
    case kKeyRole:
      return QString::fromStdString(p->key);
    default:
      return {};
  }
}

bool ParametersModel::setData(const QModelIndex& index, const QVariant& v, int role) {
  const vision::ParameterInfo* p = Info(index);
  if (!p || index.column() != kValue) return false;
  vision::ParameterValue value;
  switch (p->type) {
    case vision::ParameterType::kBool:
      if (role == Qt::CheckStateRole) value = v.toInt() == Qt::Checked;
      else value = v.toBool();
      break;
    case vision::ParameterType::kInt: {
      bool ok = false;
      value = v.toInt(&ok);
      if (!ok) return false;
      break;
    }
    case vision::ParameterType::kReal: {
      bool ok = false;
      value = v.toDouble(&ok);
      if (!ok) return false;
      break;
    }
    case vision::ParameterType::kVec3: {
      const auto vec = ParseVec3(v.toString());
      if (!vec) {
        emit EditRefused(tr("%1: expected three numbers, e.g. [0.1, -0.2, 0.3]").arg(QString::fromStdString(p->key)));
        return false;
      }
      value = *vec;
      break;
    }
  }
  const QString why = doc_->SetParameter(p->key, value);
  if (!why.isEmpty()) {
    emit EditRefused(why);
    return false;
  }
  return true;
}

Qt::ItemFlags ParametersModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  const vision::ParameterInfo* p = Info(index);
  if (p && index.column() == kValue) f |= p->type == vision::ParameterType::kBool ? Qt::ItemIsUserCheckable : Qt::ItemIsEditable;
  return f;
}

QVariant ParametersModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kKey: return tr("Parameter");
    case kValue: return tr("Value");
    case kDefault: return tr("Default");
    case kMeaning: return tr("Meaning");
  }
  return {};
}

namespace {

// The parameter behind an index of the model or of a proxy over it (the panel's filter).
const vision::ParameterInfo* InfoThroughProxies(QModelIndex index) {
  while (const auto* proxy = qobject_cast<const QAbstractProxyModel*>(index.model())) index = proxy->mapToSource(index);
  const auto* model = qobject_cast<const ParametersModel*>(index.model());
  return model ? model->Info(index) : nullptr;
}

}  // namespace

QWidget* ParameterDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const {
  const vision::ParameterInfo* p = InfoThroughProxies(index);
  if (!p) return QStyledItemDelegate::createEditor(parent, option, index);
  switch (p->type) {
    case vision::ParameterType::kInt: {
      auto* e = new QSpinBox(parent);
      e->setRange(static_cast<int>(p->min), static_cast<int>(p->max));
      return e;
    }
    case vision::ParameterType::kReal: {
      auto* e = new QDoubleSpinBox(parent);
      e->setDecimals(std::max(Decimals(*p), 4));
      e->setRange(p->min, p->max);
      e->setSingleStep(std::pow(10.0, -Decimals(*p)));
      return e;
    }
    case vision::ParameterType::kVec3:
      return new QLineEdit(parent);
    case vision::ParameterType::kBool:
      return nullptr;
  }
  return nullptr;
}

void ParameterDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
  const QVariant v = index.data(Qt::EditRole);
  if (auto* s = qobject_cast<QSpinBox*>(editor)) s->setValue(v.toInt());
  else if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) d->setValue(v.toDouble());
  else if (auto* l = qobject_cast<QLineEdit*>(editor)) l->setText(v.toString());
  else QStyledItemDelegate::setEditorData(editor, index);
}

void ParameterDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const {
  if (auto* s = qobject_cast<QSpinBox*>(editor)) model->setData(index, s->value(), Qt::EditRole);
  else if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) model->setData(index, d->value(), Qt::EditRole);
  else if (auto* l = qobject_cast<QLineEdit*>(editor)) model->setData(index, l->text(), Qt::EditRole);
  else QStyledItemDelegate::setModelData(editor, model, index);
}

}  // namespace sv::widgets
