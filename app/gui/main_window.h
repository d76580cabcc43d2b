#pragma once
// The GUI's main window: assembles the workbench (the image view with the transport bar under
// it, one dock per panel) and its menus, and keeps the window's layout, recent inputs, the last
// camera and config files and the language in QSettings. Logic lives in the controllers and
// panels (widgets/), not here.
#include <QActionGroup>
#include <QLabel>
#include <QMainWindow>
#include <QPointer>
#include <QTranslator>
#include <QUndoGroup>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "vision/camera/camera_model.h"
#include "vision/pipeline/pipeline_config.h"
#include "widgets/config/config_document.h"
#include "widgets/image/image_view.h"
#include "widgets/live/display_controller.h"
#include "widgets/live/live_controller.h"
#include "widgets/live/transport_bar.h"
#include "widgets/panels/panel.h"

class QDockWidget;
class QMenu;

namespace sv::app {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  struct Options {
    std::optional<vision::CameraModel> camera;  // --camera
    QString camera_path;
    vision::PipelineConfig config;              // --config (or the defaults)
    QString config_path;
    bool remember = true;                       // read and write QSettings (off for tests and screenshots)
  };
  explicit MainWindow(Options options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens an input; a bad one is reported (status line, and a message box when interactive).
  bool OpenInput(const QString& input, bool interactive = true, bool playing = true);
  void OpenDemo(bool playing = true);
  // Raises the panel with this id ("pipeline", "colours", ...); false when there is none.
  bool ShowPanel(const QString& id);
  QStringList PanelIds() const;
  // Switches the language ("de", "en"); the window and panels retranslate at once.
  void SetLanguage(const QString& language);
  // Saves the config to its file, asking for a name when it has none; false when not saved.
  bool SaveConfig(bool ask_name = false);
  // Asks whether to save unsaved config edits; false when the user cancels.
  bool ConfirmDiscardConfig();

  widgets::LiveController* live() const { return live_; }
  widgets::ConfigDocument* config() const { return config_; }
  widgets::DisplayController* display() const { return display_; }
  widgets::ImageView* view() const { return view_; }
  widgets::TransportBar* transport() const { return transport_; }
  widgets::Panel* panel(const QString& id) const;
  QString status_text() const { return status_->text(); }

 signals:
  void FrameShown(qint64 count);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void BuildMenus();
  void Retranslate();
  // Puts the panel into a dock on the right, as a tab on the first panel's.
  void AddPanel(widgets::Panel* panel);
  void OnFrame();
  void UpdateRecentMenu();
  void AddRecent(const QString& input);
  void ShowMessage(const QString& text, bool warn = false, bool interactive = false);
  void UpdateTitle();
  void UpdateUndoTexts();

  Options options_;
  widgets::LiveController* live_ = nullptr;
  widgets::ConfigDocument* config_ = nullptr;
  widgets::ImageView* view_ = nullptr;
  widgets::DisplayController* display_ = nullptr;
  widgets::TransportBar* transport_ = nullptr;
  std::vector<widgets::Panel*> panels_;
  std::map<widgets::Panel*, QDockWidget*> docks_;
  QPointer<widgets::Panel> active_;  // the panel whose dock was raised last and picks pixels
  QUndoGroup* undo_group_ = nullptr;  // Edit → Undo follows the raised panel's stack, else the config's
  QLabel* status_ = nullptr;
  QLabel* basis_ = nullptr;
  QLabel* readout_ = nullptr;
  QTranslator translator_, qt_translator_;
  QString language_ = QStringLiteral("en");

  // Menus and actions, kept for Retranslate.
  struct Actions;
  std::unique_ptr<Actions> a_;
};

}  // namespace sv::app
