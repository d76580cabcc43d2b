#include "app/gui/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QInputDialog>
#include <QLibraryInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

#include "vision/camera/camera_file.h"
#include "widgets/core/error_text.h"
#include "widgets/core/input_keys_first.h"
#include "widgets/panels/colours/colours_panel.h"
#include "widgets/panels/intrinsics/intrinsics_panel.h"
#include "widgets/panels/kinematics/kinematics_panel.h"
#include "widgets/panels/parameters/parameters_panel.h"
#include "widgets/panels/pipeline/pipeline_panel.h"
#include "widgets/panels/samples/samples_panel.h"
#include "widgets/core/file_dialogs.h"

namespace sv::app {

using widgets::ViewMode;
using vision::OverlayLayer;

struct MainWindow::Actions {
  QMenu *file, *recent, *edit, *view, *overlays, *panels, *language, *playback;
  QAction *open_folder, *open_video, *open_camera, *open_demo, *open_camera_file, *open_config, *save_config, *save_config_as, *quit;
  QAction *undo, *redo;
  std::vector<QAction*> modes;  // ViewMode order
  QActionGroup* mode_group;
  std::vector<std::pair<OverlayLayer, QAction*>> overlays_on;
  QAction* labels;
  QAction *fit, *actual, *zoom_in, *zoom_out;
  QAction *english, *german;
  QAction *play, *back, *forward, *loop, *record;
};

namespace {

constexpr int kMaxRecent = 10;

QString LayerTitle(OverlayLayer layer) {
  switch (layer) {
    case OverlayLayer::kHorizon: return MainWindow::tr("Horizon");
    case OverlayLayer::kFieldBoundary: return MainWindow::tr("Field boundary");
    case OverlayLayer::kBall: return MainWindow::tr("Ball");
    case OverlayLayer::kLines: return MainWindow::tr("Field lines");
    case OverlayLayer::kCircle: return MainWindow::tr("Centre circle");
    case OverlayLayer::kGoalPosts: return MainWindow::tr("Goal posts");
    case OverlayLayer::kObstacles: return MainWindow::tr("Obstacles");
  }
  return {};
}

}  // namespace

MainWindow::MainWindow(Options options, QWidget* parent) : QMainWindow(parent), options_(std::move(options)), a_(new Actions{}) {
  setObjectName(QStringLiteral("MainWindow"));
  live_ = new widgets::LiveController(options_.camera, options_.config, this);
  config_ = new widgets::ConfigDocument(options_.config, options_.config_path, this);
  qApp->installEventFilter(new widgets::InputKeysFirst(this));
  undo_group_ = new QUndoGroup(this);
  undo_group_->addStack(config_->undo_stack());
  undo_group_->setActiveStack(config_->undo_stack());
  view_ = new widgets::ImageView(this);
  display_ = new widgets::DisplayController(live_, view_, this);
  transport_ = new widgets::TransportBar(live_, this);
  auto* centre = new QWidget(this);
  auto* cl = new QVBoxLayout(centre);
  cl->setContentsMargins(0, 0, 0, 0);
  cl->setSpacing(0);
  cl->addWidget(view_, 1);
  cl->addWidget(transport_);
  setCentralWidget(centre);
  status_ = new QLabel(this);
  basis_ = new QLabel(this);
  readout_ = new QLabel(this);
  readout_->setMinimumWidth(360);
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(basis_);
  statusBar()->addPermanentWidget(readout_);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);

  const widgets::Workbench bench{live_, config_, display_, view_};
  auto* pipeline = new widgets::PipelinePanel(bench, this);
  auto* colours = new widgets::ColoursPanel(bench, this);
  auto* parameters = new widgets::ParametersPanel(bench, this);
  auto* samples = new widgets::SamplesPanel(bench, this);
  auto* kinematics = new widgets::KinematicsPanel(bench, this);
  auto* intrinsics = new widgets::IntrinsicsPanel(bench, this);
  // One dock per panel, stacked as tabs on the first in this order (AddPanel).
  for (widgets::Panel* p : {static_cast<widgets::Panel*>(pipeline), static_cast<widgets::Panel*>(colours),
                            static_cast<widgets::Panel*>(parameters), static_cast<widgets::Panel*>(samples),
                            static_cast<widgets::Panel*>(kinematics), static_cast<widgets::Panel*>(intrinsics)})
    AddPanel(p);
  docks_[pipeline]->raise();
  resizeDocks({docks_[pipeline]}, {520}, Qt::Horizontal);
  connect(parameters, &widgets::ParametersPanel::Message, this, [this](const QString& m) { ShowMessage(m, true); });
  connect(samples, &widgets::SamplesPanel::Message, this, [this](const QString& m, bool warn) { ShowMessage(m, warn); });
  connect(intrinsics, &widgets::IntrinsicsPanel::Message, this, [this](const QString& m, bool warn) { ShowMessage(m, warn); });

  connect(config_, &widgets::ConfigDocument::Changed, live_, &widgets::LiveController::SetConfig);
  connect(config_, &widgets::ConfigDocument::ModifiedChanged, this, &MainWindow::UpdateTitle);
  connect(config_, &widgets::ConfigDocument::PathChanged, this, &MainWindow::UpdateTitle);
  connect(live_, &widgets::LiveController::FrameChanged, this, &MainWindow::OnFrame);
  connect(live_, &widgets::LiveController::InputChanged, this, [this] {
    ShowMessage(live_->description());
    UpdateTitle();
  });
  connect(live_, &widgets::LiveController::StatusChanged, this, [this] {
    const widgets::LiveStatus& s = live_->status();
    if (!s.recording_error.empty()) ShowMessage(tr("Recording stopped: %1").arg(QString::fromStdString(s.recording_error)), true);
    else if (!s.message.empty()) ShowMessage(QString::fromStdString(s.message));
    else if (s.at_end) ShowMessage(tr("End of %1").arg(live_->description()));
    if (a_->play) a_->play->setText(s.playing ? tr("&Pause") : tr("&Play"));
  });
  connect(live_, &widgets::LiveController::DemoProgress, this, [this](int done, int total) {
    view_->SetPlaceholder(tr("Rendering the demo recording (once; it is kept in %1): frame %2 of %3")
                              .arg(widgets::LiveController::DemoFolder()).arg(done).arg(total));
  });
  connect(live_, &widgets::LiveController::DemoFailed, this, [this](const QString& why) {
    ShowMessage(tr("Cannot open the demo recording: %1").arg(why), true);
  });
  connect(view_, &widgets::ImageView::HoverPixel, this, [this](std::optional<QPointF> px) {
    readout_->setText(px ? display_->ReadoutText(*px) : QString());
  });
  connect(view_, &widgets::ImageView::PixelClicked, this, [this](QPointF px, Qt::KeyboardModifiers m) {
    if (active_ && active_->picks_pixels()) active_->ImageClicked(px, m);
  });
  connect(view_, &widgets::ImageView::RectangleSelected, this, [this](QRectF r, Qt::KeyboardModifiers m) {
    if (active_ && active_->picks_pixels()) active_->ImageRectangle(r, m);
  });

  BuildMenus();
  resize(1400, 860);
  if (options_.remember) {
    QSettings s;
    if (!options_.camera_path.isEmpty()) s.setValue("files/camera", options_.camera_path);
    if (!options_.config_path.isEmpty()) s.setValue("files/config", options_.config_path);
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
    // A restored layout may have raised another panel: the active one follows the visible docks.
    for (widgets::Panel* p : panels_)
      if (!docks_[p]->visibleRegion().isEmpty() && p->picks_pixels()) active_ = p;
  }
  Retranslate();
  UpdateRecentMenu();
  view_->SetPlaceholder(tr("No input. Open a recording, a folder of images, a video or a camera from the File menu."));
}

MainWindow::~MainWindow() {
  // The children (documents, undo stacks, panels) still signal while they are destroyed, which
  // happens after this window's own members are gone: none of that may reach this window.
  for (QObject* sender : {static_cast<QObject*>(undo_group_), static_cast<QObject*>(live_), static_cast<QObject*>(config_),
                          static_cast<QObject*>(display_), static_cast<QObject*>(view_)})
    sender->disconnect(this);
  for (widgets::Panel* p : panels_) p->disconnect(this);
  for (auto& [panel, dock] : docks_) dock->disconnect(this);
}

void MainWindow::AddPanel(widgets::Panel* panel) {
  auto* dock = new QDockWidget(panel->title(), this);
  dock->setObjectName(QStringLiteral("dock_") + panel->id());
  dock->setWidget(panel);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  if (!panels_.empty()) tabifyDockWidget(docks_[panels_.front()], dock);
  panels_.push_back(panel);
  docks_[panel] = dock;
  connect(panel, &widgets::Panel::TitleChanged, dock, [dock, panel] { dock->setWindowTitle(panel->title()); });
  if (panel->undo_stack()) undo_group_->addStack(panel->undo_stack());
  connect(dock, &QDockWidget::visibilityChanged, this, [this, panel](bool visible) {
    panel->SetActive(visible);
    if (visible) undo_group_->setActiveStack(panel->undo_stack() ? panel->undo_stack() : config_->undo_stack());
    if (visible && panel->picks_pixels()) active_ = panel;
    else if (!visible && active_ == panel) active_ = nullptr;
    view_->SetInteraction(active_ && active_->picks_pixels() ? widgets::ImageView::Interaction::kPick
                                                             : widgets::ImageView::Interaction::kPan);
  });
}

widgets::Panel* MainWindow::panel(const QString& id) const {
  for (widgets::Panel* p : panels_)
    if (p->id() == id) return p;
  return nullptr;
}

QStringList MainWindow::PanelIds() const {
  QStringList ids;
  for (const widgets::Panel* p : panels_) ids << p->id();
  return ids;
}

bool MainWindow::ShowPanel(const QString& id) {
  widgets::Panel* p = panel(id);
  if (!p) return false;
  docks_[p]->show();
  docks_[p]->raise();
  return true;
}

void MainWindow::BuildMenus() {
  Actions& a = *a_;
  a.file = menuBar()->addMenu(QString());
  a.open_folder = a.file->addAction(QString(), this, [this] {
    const QString dir = widgets::ChooseDirectory(this, tr("Open a recording or a folder of images"));
    if (!dir.isEmpty()) OpenInput(dir);
  });
  a.open_folder->setShortcut(QKeySequence::Open);
  a.open_video = a.file->addAction(QString(), this, [this] {
    const QString f = widgets::ChooseFileToOpen(this, tr("Open a video"), {}, tr("Videos (*.avi *.mp4 *.mkv *.mov);;All files (*)"));
    if (!f.isEmpty()) OpenInput(f);
  });
  a.open_camera = a.file->addAction(QString(), this, [this] {
    bool ok = false;
    const QString dev = QInputDialog::getText(this, tr("Open a camera"), tr("Device (index or /dev path):"), QLineEdit::Normal, "0", &ok);
    if (ok && !dev.isEmpty()) OpenInput("camera:" + dev);
  });
  a.open_demo = a.file->addAction(QString(), this, [this] { OpenDemo(); });
  a.recent = a.file->addMenu(QString());
  a.file->addSeparator();
  a.open_camera_file = a.file->addAction(QString(), this, [this] {
    const QString f = widgets::ChooseFileToOpen(this, tr("Open a camera file"), {}, tr("Camera files (*.yaml *.yml);;All files (*)"));
    if (f.isEmpty()) return;
    auto cam = vision::ReadCameraFile(f.toStdString());
    if (!cam) {
      ShowMessage(widgets::ErrorText(cam), true, true);
      return;
    }
    options_.camera = cam->camera;
    options_.camera_path = f;
    live_->SetCamera(cam->camera);
    if (options_.remember) QSettings().setValue("files/camera", f);
    ShowMessage(tr("Camera %1: for inputs without their own camera, from the next input opened").arg(f));
  });
  a.file->addSeparator();
  a.open_config = a.file->addAction(QString(), this, [this] {
    if (!ConfirmDiscardConfig()) return;
    const QString f = widgets::ChooseFileToOpen(this, tr("Open a pipeline config"), QFileInfo(config_->path()).path(),
                                                   tr("Pipeline configs (*.yaml *.yml);;All files (*)"));
    if (f.isEmpty()) return;
    if (const QString why = config_->Open(f); !why.isEmpty()) {
      ShowMessage(why, true, true);
      return;
    }
    if (options_.remember) QSettings().setValue("files/config", f);
    ShowMessage(tr("Config %1 opened").arg(f));
  });
  a.open_config->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  a.save_config = a.file->addAction(QString(), this, [this] { SaveConfig(false); });
  a.save_config->setShortcut(QKeySequence::Save);
  a.save_config_as = a.file->addAction(QString(), this, [this] { SaveConfig(true); });
  a.save_config_as->setShortcut(QKeySequence::SaveAs);
  a.file->addSeparator();
  a.quit = a.file->addAction(QString(), this, &QWidget::close);
  // Names the tests find the actions by (not shown).
  a.open_folder->setObjectName(QStringLiteral("open_folder"));
  a.open_video->setObjectName(QStringLiteral("open_video"));
  a.open_camera_file->setObjectName(QStringLiteral("open_camera_file"));
  a.open_config->setObjectName(QStringLiteral("open_config"));
  a.save_config->setObjectName(QStringLiteral("save_config"));
  a.save_config_as->setObjectName(QStringLiteral("save_config_as"));
  a.quit->setShortcut(QKeySequence::Quit);

  a.edit = menuBar()->addMenu(QString());
  // Plain actions over the group (not createUndoAction), so their texts retranslate.
  a.undo = new QAction(this);
  a.undo->setShortcut(QKeySequence::Undo);
  connect(a.undo, &QAction::triggered, undo_group_, &QUndoGroup::undo);
  a.redo = new QAction(this);
  // The platform's redo keys, and both common ones on every platform (each once: a key bound twice
  // is ambiguous and does nothing).
  QList<QKeySequence> redo_keys = QKeySequence::keyBindings(QKeySequence::Redo);
  for (const QKeySequence& k : {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)})
    if (!redo_keys.contains(k)) redo_keys << k;
  a.redo->setShortcuts(redo_keys);
  connect(a.redo, &QAction::triggered, undo_group_, &QUndoGroup::redo);
  for (auto signal : {&QUndoGroup::canUndoChanged, &QUndoGroup::canRedoChanged})
    connect(undo_group_, signal, this, [this] { UpdateUndoTexts(); });
  for (auto signal : {&QUndoGroup::undoTextChanged, &QUndoGroup::redoTextChanged})
    connect(undo_group_, signal, this, [this] { UpdateUndoTexts(); });
  connect(undo_group_, &QUndoGroup::activeStackChanged, this, [this] { UpdateUndoTexts(); });
  a.edit->addAction(a.undo);
  a.edit->addAction(a.redo);

  a.view = menuBar()->addMenu(QString());
  a.mode_group = new QActionGroup(this);
  for (int m = 0; m < widgets::kViewModeCount; ++m) {
    QAction* act = a.view->addAction(QString());
    act->setCheckable(true);
    act->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + m)));
    act->setChecked(m == 0);
    a.mode_group->addAction(act);
    connect(act, &QAction::triggered, this, [this, m] { display_->SetMode(static_cast<ViewMode>(m)); });
    a.modes.push_back(act);
  }
  connect(display_, &widgets::DisplayController::ModeChanged, this, [this](ViewMode m) { a_->modes[static_cast<size_t>(m)]->setChecked(true); });
  a.overlays = a.view->addMenu(QString());
  for (int l = 0; l < vision::kOverlayLayerCount; ++l) {
    const auto layer = static_cast<OverlayLayer>(l);
    QAction* act = a.overlays->addAction(QString());
    act->setCheckable(true);
    act->setChecked(display_->overlay().Shows(layer));
    connect(act, &QAction::toggled, this, [this, layer](bool on) {
      vision::OverlayOptions o = display_->overlay();
      o.Set(layer, on);
      display_->SetOverlay(o);
    });
    a.overlays_on.emplace_back(layer, act);
  }
  a.overlays->addSeparator();
  a.labels = a.overlays->addAction(QString());
  a.labels->setCheckable(true);
  a.labels->setChecked(true);
  connect(a.labels, &QAction::toggled, this, [this](bool on) {
    vision::OverlayOptions o = display_->overlay();
    o.labels = on;
    display_->SetOverlay(o);
  });
  a.view->addSeparator();
  a.fit = a.view->addAction(QString(), view_, &widgets::ImageView::FitToWindow);
  a.fit->setShortcut(QKeySequence(Qt::Key_F));
  a.actual = a.view->addAction(QString(), view_, &widgets::ImageView::ActualSize);
  a.actual->setShortcut(QKeySequence(Qt::Key_1));
  a.zoom_in = a.view->addAction(QString(), this, [this] { view_->ZoomBy(1.25, QPointF(view_->width() / 2.0, view_->height() / 2.0)); });
  a.zoom_in->setShortcut(QKeySequence::ZoomIn);
  a.zoom_out = a.view->addAction(QString(), this, [this] { view_->ZoomBy(0.8, QPointF(view_->width() / 2.0, view_->height() / 2.0)); });
  a.zoom_out->setShortcut(QKeySequence::ZoomOut);
  a.view->addSeparator();
  a.panels = a.view->addMenu(QString());
  for (widgets::Panel* p : panels_) a.panels->addAction(docks_[p]->toggleViewAction());
  a.language = a.view->addMenu(QString());
  auto* lang_group = new QActionGroup(this);
  a.english = a.language->addAction(QStringLiteral("English"), this, [this] { SetLanguage("en"); });
  a.german = a.language->addAction(QStringLiteral("Deutsch"), this, [this] { SetLanguage("de"); });
  for (QAction* act : {a.english, a.german}) {
    act->setCheckable(true);
    lang_group->addAction(act);
  }
  a.english->setChecked(true);

  a.playback = menuBar()->addMenu(QString());
  a.play = a.playback->addAction(QString(), live_, &widgets::LiveController::TogglePlay);
  a.play->setShortcut(QKeySequence(Qt::Key_Space));
  a.back = a.playback->addAction(QString(), this, [this] { live_->Step(-1); });
  a.back->setShortcut(QKeySequence(Qt::Key_Left));
  a.forward = a.playback->addAction(QString(), this, [this] { live_->Step(1); });
  a.forward->setShortcut(QKeySequence(Qt::Key_Right));
  a.loop = a.playback->addAction(QString());
  a.loop->setCheckable(true);
  a.loop->setChecked(live_->loop());
  connect(a.loop, &QAction::toggled, live_, &widgets::LiveController::SetLoop);
  a.record = a.playback->addAction(QString(), this, [this] { transport_->ToggleRecording(); });
  a.record->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
}

void MainWindow::Retranslate() {
  Actions& a = *a_;
  a.file->setTitle(tr("&File"));
  a.open_folder->setText(tr("&Open recording or image folder..."));
  a.open_video->setText(tr("Open &video..."));
  a.open_camera->setText(tr("Open &camera..."));
  a.open_demo->setText(tr("Open the &demo recording"));
  a.recent->setTitle(tr("&Recent inputs"));
  a.open_camera_file->setText(tr("Use camera &file..."));
  a.open_config->setText(tr("Open pipeline &config..."));
  a.save_config->setText(tr("&Save pipeline config"));
  a.save_config_as->setText(tr("Save pipeline config &as..."));
  a.quit->setText(tr("&Quit"));
  a.edit->setTitle(tr("&Edit"));
  UpdateUndoTexts();
  a.view->setTitle(tr("&View"));
  for (int m = 0; m < widgets::kViewModeCount; ++m) a.modes[static_cast<size_t>(m)]->setText(widgets::DisplayController::ModeName(static_cast<ViewMode>(m)));
  a.overlays->setTitle(tr("&Overlays"));
  for (auto& [layer, act] : a.overlays_on) act->setText(LayerTitle(layer));
  a.labels->setText(tr("Probabilities"));
  a.fit->setText(tr("Zoom to &fit"));
  a.actual->setText(tr("&Actual size (1:1)"));
  a.zoom_in->setText(tr("Zoom &in"));
  a.zoom_out->setText(tr("Zoom o&ut"));
  a.panels->setTitle(tr("&Panels"));
  a.language->setTitle(tr("&Language"));
  a.playback->setTitle(tr("&Playback"));
  a.play->setText(live_->status().playing ? tr("&Pause") : tr("&Play"));
  a.back->setText(tr("Step &back"));
  a.forward->setText(tr("Step &forward"));
  a.loop->setText(tr("&Loop"));
  a.record->setText(tr("&Record the camera"));
  for (widgets::Panel* p : panels_) docks_[p]->setWindowTitle(p->title());
  UpdateRecentMenu();
  UpdateTitle();
}

void MainWindow::UpdateUndoTexts() {
  const QString u = undo_group_->undoText(), r = undo_group_->redoText();
  a_->undo->setText(u.isEmpty() ? tr("&Undo") : tr("&Undo: %1").arg(u));
  a_->redo->setText(r.isEmpty() ? tr("&Redo") : tr("&Redo: %1").arg(r));
  a_->undo->setEnabled(undo_group_->canUndo());
  a_->redo->setEnabled(undo_group_->canRedo());
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && a_->file) Retranslate();
  QMainWindow::changeEvent(event);
}

void MainWindow::SetLanguage(const QString& language) {
  QApplication::removeTranslator(&translator_);
  QApplication::removeTranslator(&qt_translator_);
  language_ = language == "de" ? QStringLiteral("de") : QStringLiteral("en");
  if (language_ == "de") {
    if (translator_.load(QStringLiteral(":/i18n/soccer_vision_de.qm"))) QApplication::installTranslator(&translator_);
    if (qt_translator_.load(QStringLiteral("qtbase_de"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
      QApplication::installTranslator(&qt_translator_);
  }
  a_->german->setChecked(language_ == "de");
  a_->english->setChecked(language_ != "de");
  if (options_.remember) QSettings().setValue("ui/language", language_);
  // Installing or removing a translator sends LanguageChange to every widget, which retranslate.
}

bool MainWindow::OpenInput(const QString& input, bool interactive, bool playing) {
  const QString why = live_->Open(input, playing);
  if (!why.isEmpty()) {
    ShowMessage(why, true, interactive);
    return false;
  }
  AddRecent(input);
  return true;
}

void MainWindow::OpenDemo(bool playing) {
  view_->SetPlaceholder(tr("Opening the demo recording..."));
  live_->OpenDemo(playing);
}

void MainWindow::AddRecent(const QString& input) {
  if (!options_.remember) return;
  QSettings s;
  QStringList recent = s.value("files/recent_inputs").toStringList();
  recent.removeAll(input);
  recent.prepend(input);
  while (recent.size() > kMaxRecent) recent.removeLast();
  s.setValue("files/recent_inputs", recent);
  UpdateRecentMenu();
}

void MainWindow::UpdateRecentMenu() {
  if (!a_->recent) return;
  a_->recent->clear();
  const QStringList recent = options_.remember ? QSettings().value("files/recent_inputs").toStringList() : QStringList();
  for (const QString& r : recent) a_->recent->addAction(r, this, [this, r] { OpenInput(r); });
  if (recent.isEmpty()) a_->recent->addAction(tr("(none yet)"))->setEnabled(false);
}

void MainWindow::ShowMessage(const QString& text, bool warn, bool interactive) {
  status_->setText(text);
  status_->setStyleSheet(warn ? QStringLiteral("color: #b00020") : QString());
  if (warn && interactive) QMessageBox::warning(this, tr("Soccer Vision"), text);
}

void MainWindow::UpdateTitle() {
  const QString file = config_->path().isEmpty() ? tr("default config") : QFileInfo(config_->path()).fileName();
  const QString input = live_->has_input() ? QFileInfo(live_->input()).fileName() : tr("no input");
  setWindowTitle(tr("Soccer Vision — %1 — %2%3").arg(input, file, config_->modified() ? QStringLiteral(" *") : QString()));
}

void MainWindow::OnFrame() {
  const auto f = live_->current();
  if (!f) return;
  // What the detections rest on, when it is less than a calibrated camera and a pose.
  QString basis;
  if (f->stand_in)
    basis += tr("no camera for %1x%2: a %3° pinhole stand-in").arg(f->frame.bgr.cols).arg(f->frame.bgr.rows).arg(widgets::LiveController::kStandInHfovDeg);
  if (!f->frame.has_pose) basis += (basis.isEmpty() ? QString() : QStringLiteral("  |  ")) + tr("no pose: image-space rules only");
  if (!f->refused.empty()) basis = tr("frame refused: %1").arg(QString::fromStdString(f->refused));
  basis_->setText(basis + (basis.isEmpty() ? QString() : QStringLiteral("  |  ")) + tr("%1 ms").arg(f->process_ms, 0, 'f', 1));
  emit FrameShown(live_->frames_shown());
}

bool MainWindow::SaveConfig(bool ask_name) {
  QString path = config_->path();
  if (ask_name || path.isEmpty()) {
    path = widgets::ChooseFileToSave(this, tr("Save the pipeline config"), path.isEmpty() ? QStringLiteral("pipeline.yaml") : path,
                                        tr("Pipeline configs (*.yaml *.yml)"));
    if (path.isEmpty()) return false;
  }
  if (const QString why = config_->SaveAs(path); !why.isEmpty()) {
    ShowMessage(why, true, true);
    return false;
  }
  if (options_.remember) QSettings().setValue("files/config", path);
  ShowMessage(tr("Config saved to %1").arg(path));
  return true;
}

bool MainWindow::ConfirmDiscardConfig() {
  if (!config_->modified()) return true;
  const auto answer = QMessageBox::question(this, tr("Unsaved config"), tr("The pipeline config has unsaved changes. Save them first?"),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return SaveConfig(false);
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!ConfirmDiscardConfig()) {
    event->ignore();
    return;
  }
  for (widgets::Panel* p : panels_)
    if (!p->ConfirmClose()) {
      event->ignore();
      return;
    }
  if (options_.remember) {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
  }
  live_->Close();
  event->accept();
}

}  // namespace sv::app
