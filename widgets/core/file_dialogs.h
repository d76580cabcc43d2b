#pragma once
// The GUI's file choosers: every "Open…", "Save…" and folder prompt goes through these, so a test
// can answer them (SetFileChooserForTesting) and drive the real menus and buttons with any path,
// bad ones included. Without a test chooser they are QFileDialog's static dialogs.
#include <QString>
#include <functional>

class QWidget;

namespace sv::widgets {

enum class FileDialogKind { kOpenFile, kSaveFile, kDirectory };

struct FileDialogRequest {
  FileDialogKind kind = FileDialogKind::kOpenFile;
  QString caption;  // the dialog's (translated) title
  QString start;    // the suggested file or folder
};

// Each returns the chosen path, or an empty string when the user cancelled.
QString ChooseFileToOpen(QWidget* parent, const QString& caption, const QString& start, const QString& filter);
QString ChooseFileToSave(QWidget* parent, const QString& caption, const QString& start, const QString& filter);
QString ChooseDirectory(QWidget* parent, const QString& caption, const QString& start = {});

// Replaces the dialogs with `chooser` (an empty function restores them). For tests only.
void SetFileChooserForTesting(std::function<QString(const FileDialogRequest&)> chooser);

}  // namespace sv::widgets
