#include "widgets/core/file_dialogs.h"

#include <QFileDialog>

namespace sv::widgets {
namespace {

std::function<QString(const FileDialogRequest&)>& TestChooser() {
  static std::function<QString(const FileDialogRequest&)> chooser;
  return chooser;
}

}  // namespace

QString ChooseFileToOpen(QWidget* parent, const QString& caption, const QString& start, const QString& filter) {
  if (TestChooser()) return TestChooser()({FileDialogKind::kOpenFile, caption, start});
  return QFileDialog::getOpenFileName(parent, caption, start, filter);
}

QString ChooseFileToSave(QWidget* parent, const QString& caption, const QString& start, const QString& filter) {
  if (TestChooser()) return TestChooser()({FileDialogKind::kSaveFile, caption, start});
  return QFileDialog::getSaveFileName(parent, caption, start, filter);
}

QString ChooseDirectory(QWidget* parent, const QString& caption, const QString& start) {
  if (TestChooser()) return TestChooser()({FileDialogKind::kDirectory, caption, start});
  return QFileDialog::getExistingDirectory(parent, caption, start);
}

void SetFileChooserForTesting(std::function<QString(const FileDialogRequest&)> chooser) { TestChooser() = std::move(chooser); }

}  // namespace sv::widgets
