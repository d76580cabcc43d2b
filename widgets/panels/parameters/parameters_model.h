#pragma once
// ParametersModel: every pipeline parameter (pipeline_parameters.h) as a two-level tree, stage
// sections with their keys, over the ConfigDocument being edited. Columns: the key, its value
// (editable: a spin box fitting the type and range, a check box for on/off, "[x, y, z]" for
// vectors), its default, its meaning (also the tooltip). Keys whose value differs from the
// default are shown bold, and their section says how many. Edits go through the document, so they
// are undoable; a refused edit emits EditRefused with the reason.
#include <QAbstractItemModel>
#include <QStyledItemDelegate>
#include <vector>

#include "vision/pipeline/pipeline_parameters.h"

namespace sv::widgets {

class ConfigDocument;

class ParametersModel : public QAbstractItemModel {
  Q_OBJECT

 public:
  enum Column { kKey, kValue, kDefault, kMeaning, kColumns };
  enum Role { kKeyRole = Qt::UserRole + 1, kInfoRole };

  explicit ParametersModel(ConfigDocument* document, QObject* parent = nullptr);

  QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& = {}) const override { return kColumns; }
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  // The parameter a row shows; nullptr for a section row.
  const vision::ParameterInfo* Info(const QModelIndex& index) const;
  QModelIndex IndexOf(const std::string& key, int column = kValue) const;
  bool IsModified(const vision::ParameterInfo& p) const;
  int ModifiedCount() const;

 signals:
  void EditRefused(QString why);

 private:
  void Refresh();  // the document changed: the rows whose value did are told so

  ConfigDocument* doc_;
  vision::PipelineConfig shown_;  // the values the views were last told of
  struct Section {
    std::string name, meaning;
    std::vector<const vision::ParameterInfo*> params;
  };
  std::vector<Section> sections_;
};

// Editors fitting each parameter's type and range.
class ParameterDelegate : public QStyledItemDelegate {
  Q_OBJECT

 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
  void setEditorData(QWidget* editor, const QModelIndex& index) const override;
  void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;
};

}  // namespace sv::widgets
