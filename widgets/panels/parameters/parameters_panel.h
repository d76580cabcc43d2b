#pragma once
// The Parameters panel: every pipeline parameter the config knows, grouped by stage, each with an
// editor fitting its type and range and its meaning as tooltip; keys that differ from the default
// are bold; reset the selected key or all; a filter; the config's file and whether it is saved.
// Opening and saving the config are the main window's File actions (they ask before losing edits).
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTreeView>

#include "widgets/panels/panel.h"
#include "widgets/panels/parameters/parameters_model.h"

namespace sv::widgets {

class ParametersPanel : public Panel {
  Q_OBJECT

 public:
  explicit ParametersPanel(const Workbench& bench, QWidget* parent = nullptr);
  QString id() const override { return QStringLiteral("parameters"); }
  QString title() const override { return tr("Parameters"); }
  void Retranslate() override;

  ParametersModel* model() { return model_; }
  QTreeView* tree() const { return tree_; }
  QSortFilterProxyModel* proxy() { return proxy_; }
  void SetFilter(const QString& text);

 signals:
  void Message(QString text);  // a refused edit, for the status line

 private:
  void UpdateFileLabel();

  Workbench bench_;
  // Children of the panel, made before and so destroyed after the view that uses them.
  ParametersModel* model_ = nullptr;
  ParameterDelegate* delegate_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QTreeView* tree_ = nullptr;
  QPushButton* reset_one_ = nullptr;
  QPushButton* reset_all_ = nullptr;
  QLabel* file_ = nullptr;
  QLabel* error_ = nullptr;
};

}  // namespace sv::widgets
