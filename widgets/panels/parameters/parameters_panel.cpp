#include "widgets/panels/parameters/parameters_panel.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>

#include "widgets/config/config_document.h"

namespace sv::widgets {

ParametersPanel::ParametersPanel(const Workbench& bench, QWidget* parent) : Panel(parent), bench_(bench) {
  model_ = new ParametersModel(bench.config, this);
  delegate_ = new ParameterDelegate(this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setRecursiveFilteringEnabled(true);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  proxy_->setFilterKeyColumn(-1);
  filter_ = new QLineEdit(this);
  filter_->setClearButtonEnabled(true);
  tree_ = new QTreeView(this);
  tree_->setModel(proxy_);
  tree_->setItemDelegateForColumn(ParametersModel::kValue, delegate_);
  tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
  tree_->setAlternatingRowColors(true);
  tree_->setUniformRowHeights(true);
  tree_->header()->setSectionResizeMode(ParametersModel::kKey, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(ParametersModel::kValue, QHeaderView::Interactive);
  tree_->header()->resizeSection(ParametersModel::kValue, 110);
  tree_->header()->setSectionResizeMode(ParametersModel::kDefault, QHeaderView::ResizeToContents);
  tree_->header()->setStretchLastSection(true);
  tree_->expandAll();
  reset_one_ = new QPushButton(this);
  reset_all_ = new QPushButton(this);
  file_ = new QLabel(this);
  file_->setWordWrap(true);
  error_ = new QLabel(this);
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("color: #b00020"));

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(filter_, 1);
  buttons->addWidget(reset_one_);
  buttons->addWidget(reset_all_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(file_);
  layout->addLayout(buttons);
  layout->addWidget(tree_, 1);
  layout->addWidget(error_);

  connect(filter_, &QLineEdit::textChanged, this, &ParametersPanel::SetFilter);
  connect(reset_one_, &QPushButton::clicked, this, [this] {
    const QModelIndex i = proxy_->mapToSource(tree_->currentIndex());
    if (const vision::ParameterInfo* p = model_->Info(i)) {
      const QString why = bench_.config->ResetParameter(p->key);
      if (!why.isEmpty()) emit Message(why);
    }
  });
  connect(reset_all_, &QPushButton::clicked, this, [this] { bench_.config->ResetAll(); });
  connect(model_, &ParametersModel::EditRefused, this, [this](const QString& why) {
    error_->setText(why);
    emit Message(why);
  });
  connect(bench_.config, &ConfigDocument::Changed, this, [this] {
    error_->clear();
    UpdateFileLabel();
  });
  connect(bench_.config, &ConfigDocument::PathChanged, this, &ParametersPanel::UpdateFileLabel);
  connect(bench_.config, &ConfigDocument::ModifiedChanged, this, &ParametersPanel::UpdateFileLabel);
  Retranslate();
}

void ParametersPanel::SetFilter(const QString& text) {
  proxy_->setFilterFixedString(text);
  tree_->expandAll();
}

void ParametersPanel::UpdateFileLabel() {
  const QString path = bench_.config->path();
  const QString name = path.isEmpty() ? tr("(built-in defaults, not saved)") : QFileInfo(path).fileName();
  file_->setText(tr("Config: %1%2  |  changed from the defaults: %3")
                     .arg(name, bench_.config->modified() ? tr(" (modified)") : QString())
                     .arg(model_->ModifiedCount()));
  file_->setToolTip(path);
}

void ParametersPanel::Retranslate() {
  filter_->setPlaceholderText(tr("Filter parameters (key or meaning)"));
  reset_one_->setText(tr("Reset selected"));
  reset_one_->setToolTip(tr("Set the selected parameter back to its default"));
  reset_all_->setText(tr("Reset all"));
  reset_all_->setToolTip(tr("Set every parameter back to its default (one undo step)"));
  model_->headerDataChanged(Qt::Horizontal, 0, ParametersModel::kColumns - 1);
  UpdateFileLabel();
}

}  // namespace sv::widgets
