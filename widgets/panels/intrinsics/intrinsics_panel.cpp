#include "widgets/panels/intrinsics/intrinsics_panel.h"

#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QPainter>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/live/display_controller.h"
#include "widgets/live/live_controller.h"
#include "widgets/core/file_dialogs.h"

namespace sv::widgets {
namespace {

const QString kOverlayOwner = QStringLiteral("intrinsics");
constexpr int kPreviewPx = 360;

calibration::BoardKind KindAt(int i) {
  switch (i) {
    case 1: return calibration::BoardKind::kCircles;
    case 2: return calibration::BoardKind::kAsymmetricCircles;
    case 3: return calibration::BoardKind::kCharuco;
    default: return calibration::BoardKind::kChessboard;
  }
}

int IndexOf(calibration::BoardKind k) {
  switch (k) {
    case calibration::BoardKind::kCircles: return 1;
    case calibration::BoardKind::kAsymmetricCircles: return 2;
    case calibration::BoardKind::kCharuco: return 3;
    default: return 0;
  }
}

calibration::IntrinsicModel ModelAt(int i) {
  return i == 1 ? calibration::IntrinsicModel::kPlumbBob
                : i == 2 ? calibration::IntrinsicModel::kFisheye : calibration::IntrinsicModel::kRational;
}

}  // namespace

IntrinsicsPanel::IntrinsicsPanel(const Workbench& bench, QWidget* parent) : Panel(parent), bench_(bench) {
  controller_ = new IntrinsicsController(bench.live, this);
  model_views_ = new ViewTableModel(controller_, this);

  // Source.
  source_title_ = new QLabel(this);
  source_title_->setWordWrap(true);
  source_ = new QLabel(this);
  source_->setWordWrap(true);
  open_ = new QPushButton(this);
  open_->setObjectName(QStringLiteral("open_board_images"));  // found by the tests
  detect_live_ = new QCheckBox(this);
  detect_live_->setChecked(true);
  live_status_ = new QLabel(this);
  live_status_->setWordWrap(true);
  auto_capture_ = new QCheckBox(this);
  auto_capture_->setChecked(false);
  auto_status_ = new QLabel(this);
  auto_status_->setWordWrap(true);
  // Board.
  kind_label_ = new QLabel(this);
  kind_ = new QComboBox(this);
  for (int i = 0; i < 4; ++i) kind_->addItem(QString());
  size_label_ = new QLabel(this);
  cols_ = new QSpinBox(this);
  cols_->setRange(2, 64);
  rows_ = new QSpinBox(this);
  rows_->setRange(2, 64);
  square_label_ = new QLabel(this);
  square_ = new QDoubleSpinBox(this);
  square_->setRange(1.0, 1000.0);
  square_->setDecimals(2);
  square_->setSuffix(QStringLiteral(" mm"));
  marker_label_ = new QLabel(this);
  marker_ = new QDoubleSpinBox(this);
  marker_->setRange(0.5, 999.0);
  marker_->setDecimals(2);
  marker_->setSuffix(QStringLiteral(" mm"));
  marker_->setValue(22.0);
  dictionary_ = new QComboBox(this);
  for (const std::string& n : calibration::ArucoDictionaryNames()) dictionary_->addItem(QString::fromStdString(n));
  // Capture and views.
  capture_ = new QPushButton(this);
  count_ = new QLabel(this);
  count_->setAutoFillBackground(true);
  table_ = new QTableView(this);
  table_->setModel(model_views_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setIconSize(QSize(IntrinsicsController::kThumbPx, IntrinsicsController::kThumbPx * 3 / 4));
  table_->verticalHeader()->setDefaultSectionSize(IntrinsicsController::kThumbPx * 3 / 4 + 6);
  table_->horizontalHeader()->setSectionResizeMode(ViewTableModel::kView, QHeaderView::Stretch);
  table_->setMinimumHeight(200);
  delete_ = new QPushButton(this);
  delete_->setShortcut(QKeySequence::Delete);
  clear_ = new QPushButton(this);
  preview_ = new QLabel(this);
  preview_->setAlignment(Qt::AlignCenter);
  preview_->setMinimumHeight(120);
  // Coverage.
  coverage_title_ = new QLabel(this);
  coverage_title_->setWordWrap(true);
  grid_ = new CoverageGrid(this);
  for (size_t i = 0; i < bars_.size(); ++i) {
    bar_labels_[i] = new QLabel(this);
    bars_[i] = new QProgressBar(this);
    bars_[i]->setRange(0, 100);
    bars_[i]->setValue(0);
  }
  hint_ = new QLabel(this);
  hint_->setWordWrap(true);
  // Calibration.
  model_label_ = new QLabel(this);
  model_ = new QComboBox(this);
  for (int i = 0; i < 3; ++i) model_->addItem(QString());
  fix_aspect_ = new QCheckBox(this);
  zero_tangential_ = new QCheckBox(this);
  calibrate_ = new QPushButton(this);
  cancel_ = new QPushButton(this);
  cancel_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  warnings_ = new QLabel(this);
  warnings_->setWordWrap(true);
  warnings_->setStyleSheet(QStringLiteral("color: #b00020"));
  parameters_ = new QTableWidget(0, 3, this);
  parameters_->verticalHeader()->setVisible(false);
  parameters_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  parameters_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  parameters_->setMinimumHeight(160);
  errors_title_ = new QLabel(this);
  errors_title_->setWordWrap(true);
  errors_ = new plots::BarPlot(QString(), this);
  errors_->setMinimumHeight(160);
  difference_ = new QLabel(this);
  difference_->setWordWrap(true);
  save_ = new QPushButton(this);
  save_->setObjectName(QStringLiteral("save_camera_file"));  // found by the tests
  export_ros_ = new QPushButton(this);
  undistort_ = new QCheckBox(this);
  heat_map_ = new QCheckBox(this);
  heat_scale_ = new QLabel(this);
  heat_scale_->setWordWrap(true);
  residuals_ = new QCheckBox(this);
  if (bench_.view) {
    heat_overlay_ = new UncertaintyOverlay(bench_.view);
    connect(this, &QObject::destroyed, heat_overlay_.data(), &QObject::deleteLater);
  }
  message_ = new QLabel(this);
  message_->setWordWrap(true);

  auto* content = new QWidget;
  auto* l = new QVBoxLayout(content);
  l->addWidget(source_title_);
  auto* src = new QHBoxLayout;
  src->addWidget(source_, 1);
  src->addWidget(open_);
  l->addLayout(src);
  l->addWidget(detect_live_);
  l->addWidget(live_status_);
  l->addWidget(auto_capture_);
  l->addWidget(auto_status_);
  auto* board = new QGridLayout;
  board->addWidget(kind_label_, 0, 0);
  board->addWidget(kind_, 0, 1, 1, 3);
  board->addWidget(size_label_, 1, 0);
  board->addWidget(cols_, 1, 1);
  board->addWidget(new QLabel(QStringLiteral("×"), this), 1, 2);
  board->addWidget(rows_, 1, 3);
  board->addWidget(square_label_, 2, 0);
  board->addWidget(square_, 2, 1, 1, 3);
  board->addWidget(marker_label_, 3, 0);
  board->addWidget(marker_, 3, 1);
  board->addWidget(dictionary_, 3, 2, 1, 2);
  l->addLayout(board);
  auto* cap = new QHBoxLayout;
  cap->addWidget(capture_);
  cap->addWidget(count_, 1);
  l->addLayout(cap);
  l->addWidget(table_, 2);
  auto* del = new QHBoxLayout;
  del->addStretch(1);
  del->addWidget(delete_);
  del->addWidget(clear_);
  l->addLayout(del);
  l->addWidget(preview_);
  l->addWidget(coverage_title_);
  l->addWidget(grid_);
  auto* bars = new QGridLayout;
  for (size_t i = 0; i < bars_.size(); ++i) {
    bars->addWidget(bar_labels_[i], static_cast<int>(i), 0);
    bars->addWidget(bars_[i], static_cast<int>(i), 1);
  }
  l->addLayout(bars);
  l->addWidget(hint_);
  auto* model_row = new QHBoxLayout;
  model_row->addWidget(model_label_);
  model_row->addWidget(model_, 1);
  l->addLayout(model_row);
  auto* flags = new QHBoxLayout;
  flags->addWidget(fix_aspect_);
  flags->addWidget(zero_tangential_);
  flags->addStretch(1);
  l->addLayout(flags);
  auto* run = new QHBoxLayout;
  run->addWidget(calibrate_);
  run->addWidget(cancel_);
  run->addWidget(progress_, 1);
  l->addLayout(run);
  l->addWidget(summary_);
  l->addWidget(warnings_);
  l->addWidget(parameters_);
  l->addWidget(errors_title_);
  l->addWidget(errors_, 1);
  l->addWidget(difference_);
  auto* files = new QHBoxLayout;
  files->addWidget(save_);
  files->addWidget(export_ros_);
  files->addStretch(1);
  l->addLayout(files);
  l->addWidget(undistort_);
  l->addWidget(heat_map_);
  l->addWidget(heat_scale_);
  l->addWidget(residuals_);
  l->addWidget(message_);
  SetScrollingContent(content);

  if (bench_.live) connect(bench_.live, &LiveController::InputChanged, this, &IntrinsicsPanel::UpdateSource);
  c_key_ = new QShortcut(QKeySequence(Qt::Key_C), this->window());
  c_key_->setContext(Qt::ApplicationShortcut);
  c_key_->setEnabled(false);
  auto capture = [this] {
    if (const QString why = controller_->Capture(); !why.isEmpty()) Say(why, true);
  };
  connect(c_key_, &QShortcut::activated, this, capture);
  connect(capture_, &QPushButton::clicked, this, capture);
  connect(open_, &QPushButton::clicked, this, [this] {
    const QString dir = widgets::ChooseDirectory(this, tr("Open a folder of board images"));
    if (dir.isEmpty()) return;
    if (const QString why = OpenFolder(dir); !why.isEmpty()) Say(why, true);
  });
  connect(detect_live_, &QCheckBox::toggled, this, [this](bool on) { controller_->SetLiveDetection(active_ && on); });
  connect(auto_capture_, &QCheckBox::toggled, controller_, &IntrinsicsController::SetAutoCapture);
  connect(controller_, &IntrinsicsController::AutoCaptureJudged, this, &IntrinsicsPanel::OnAutoCapture);
  for (QSpinBox* s : {cols_, rows_}) connect(s, &QSpinBox::valueChanged, this, &IntrinsicsPanel::ApplyBoard);
  for (QDoubleSpinBox* s : {square_, marker_}) connect(s, &QDoubleSpinBox::valueChanged, this, &IntrinsicsPanel::ApplyBoard);
  connect(kind_, &QComboBox::currentIndexChanged, this, &IntrinsicsPanel::ApplyBoard);
  connect(dictionary_, &QComboBox::currentIndexChanged, this, &IntrinsicsPanel::ApplyBoard);
  connect(delete_, &QPushButton::clicked, this, &IntrinsicsPanel::DeleteSelected);
  connect(clear_, &QPushButton::clicked, controller_, &IntrinsicsController::Clear);
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &IntrinsicsPanel::ShowSelected);
  connect(errors_, &plots::BarPlot::BarClicked, this, [this](int bar) {
    if (bar >= 0 && bar < static_cast<int>(bar_ids_.size())) Select(bar_ids_[static_cast<size_t>(bar)]);
  });
  connect(calibrate_, &QPushButton::clicked, this, [this] {
    calibration::IntrinsicOptions& o = controller_->options();
    o.model = ModelAt(model_->currentIndex());
    o.fix_aspect_ratio = fix_aspect_->isChecked();
    o.zero_tangential = zero_tangential_->isChecked();
    if (const QString why = controller_->Calibrate(); !why.isEmpty()) Say(why, true);
  });
  connect(model_, &QComboBox::currentIndexChanged, this, [this](int i) {
    const bool fisheye = ModelAt(i) == calibration::IntrinsicModel::kFisheye;
    fix_aspect_->setEnabled(!fisheye);
    zero_tangential_->setEnabled(!fisheye);
  });
  connect(cancel_, &QPushButton::clicked, controller_, &IntrinsicsController::Cancel);
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString f = widgets::ChooseFileToSave(this, tr("Save the camera file"), QStringLiteral("camera.yaml"), tr("Camera files (*.yaml *.yml)"));
    if (!f.isEmpty()) SaveCamera(f);
  });
  connect(export_ros_, &QPushButton::clicked, this, [this] {
    const QString f = widgets::ChooseFileToSave(this, tr("Export ROS camera_info"), QStringLiteral("camera_info.yaml"), tr("ROS camera_info (*.yaml)"));
    if (!f.isEmpty()) ExportRos(f);
  });
  connect(heat_map_, &QCheckBox::toggled, this, &IntrinsicsPanel::UpdateImageOverlays);
  connect(residuals_, &QCheckBox::toggled, this, &IntrinsicsPanel::UpdateImageOverlays);
  connect(undistort_, &QCheckBox::toggled, this, [this](bool on) {
    if (bench_.display) bench_.display->SetMode(on ? ViewMode::kUndistorted : ViewMode::kCamera);
  });
  if (bench_.display)
    connect(bench_.display, &DisplayController::ModeChanged, this, [this](ViewMode m) {
      const QSignalBlocker b(undistort_);
      undistort_->setChecked(m == ViewMode::kUndistorted);
      UpdateImageOverlays();
    });
  connect(controller_, &IntrinsicsController::ViewsChanged, this, &IntrinsicsPanel::OnViewsChanged);
  connect(controller_, &IntrinsicsController::BoardChanged, this, &IntrinsicsPanel::OnBoardChanged);
  connect(controller_, &IntrinsicsController::LiveBoardChanged, this, &IntrinsicsPanel::OnLiveBoard);
  connect(controller_, &IntrinsicsController::Captured, this, &IntrinsicsPanel::Flash);
  connect(controller_, &IntrinsicsController::Message, this, [this](const QString& m, bool warn) { Say(m, warn); });
  connect(controller_, &IntrinsicsController::LoadProgress, this, [this] {
    progress_->setValue(static_cast<int>(std::lround(1000 * controller_->load_job().fraction())));
    progress_->setFormat(tr("Detecting: %1").arg(controller_->load_job().stage()));
  });
  connect(controller_, &IntrinsicsController::LoadFinished, this, [this](const QString& summary) {
    progress_->setValue(0);
    progress_->setFormat(QStringLiteral("%p%"));
    Say(summary);
    UpdateButtons();
  });
  connect(controller_, &IntrinsicsController::CalibrationStarted, this, [this] {
    progress_->setValue(0);
    Say(tr("Calibrating..."));
    UpdateButtons();
  });
  connect(controller_, &IntrinsicsController::CalibrationProgress, this, [this] {
    progress_->setValue(static_cast<int>(std::lround(1000 * controller_->calibration_job().fraction())));
    progress_->setFormat(controller_->calibration_job().stage());
  });
  connect(controller_, &IntrinsicsController::CalibrationFinished, this, &IntrinsicsPanel::OnCalibrationFinished);
  connect(controller_, &IntrinsicsController::ResultChanged, this, &IntrinsicsPanel::OnResult);
  if (bench_.display) bench_.display->SetOverlayProvider(kOverlayOwner, {});
  OnBoardChanged();
  Retranslate();
  OnViewsChanged();
  OnResult();
}

void IntrinsicsPanel::Retranslate() {
  source_title_->setText(tr("Views come from the live image (C or Capture takes one) or from a folder of images."));
  source_->setText(bench_.live && bench_.live->has_input() ? tr("Input: %1").arg(bench_.live->description()) : tr("No input open"));
  open_->setText(tr("Open images..."));
  open_->setToolTip(tr("A folder of images of the board: shown in the image view, every image with the board becomes a view"));
  detect_live_->setText(tr("Find the board in the live image"));
  auto_capture_->setText(tr("Auto-capture"));
  auto_capture_->setToolTip(tr("Take a view by itself when the board has been held still and the view adds coverage or a new pose"));
  OnAutoCapture();
  kind_label_->setText(tr("Board:"));
  const QString kinds[] = {tr("Chessboard (inner corners)"), tr("Circle grid (circles)"), tr("Asymmetric circle grid (circles)"),
                           tr("ChArUco (squares)")};
  for (int i = 0; i < 4; ++i) kind_->setItemText(i, kinds[i]);
  size_label_->setText(tr("Size:"));
  cols_->setToolTip(tr("Across: inner corners (chessboard), circles per row, or squares (ChArUco)"));
  rows_->setToolTip(tr("Down: inner corners (chessboard), rows of circles, or squares (ChArUco)"));
  square_label_->setText(tr("Square:"));
  square_->setToolTip(tr("The side of one square as printed (circle grids: the spacing)"));
  marker_label_->setText(tr("Marker:"));
  marker_->setToolTip(tr("ChArUco: the side of one marker as printed"));
  dictionary_->setToolTip(tr("ChArUco: the markers' ArUco dictionary"));
  capture_->setText(tr("Capture (C)"));
  capture_->setToolTip(tr("Take the live image's board as a view"));
  delete_->setText(tr("Delete"));
  delete_->setToolTip(tr("Delete the selected views (Del); after a calibration, calibrate again without them"));
  clear_->setText(tr("Delete all"));
  coverage_title_->setText(tr("Coverage: corners seen per part of the image (red: none yet)"));
  const QString bar_names[] = {tr("X"), tr("Y"), tr("Size"), tr("Skew")};
  const QString bar_tips[] = {tr("How far across the image the board has been moved"), tr("How far up and down the board has been moved"),
                              tr("How near and far the board has been held"), tr("How far the board has been tilted")};
  for (size_t i = 0; i < bars_.size(); ++i) {
    bar_labels_[i]->setText(bar_names[i]);
    bars_[i]->setToolTip(bar_tips[i]);
  }
  model_label_->setText(tr("Model:"));
  const QString models[] = {tr("rational (k1..k6, p1, p2)"), tr("plumb_bob (k1, k2, p1, p2, k3)"), tr("fisheye (k1..k4)")};
  for (int i = 0; i < 3; ++i) model_->setItemText(i, models[i]);
  fix_aspect_->setText(tr("Fixed aspect ratio"));
  fix_aspect_->setToolTip(tr("Keep fx = fy"));
  zero_tangential_->setText(tr("No tangential distortion"));
  zero_tangential_->setToolTip(tr("Hold p1 = p2 = 0"));
  calibrate_->setText(tr("Calibrate"));
  cancel_->setText(tr("Cancel"));
  parameters_->setHorizontalHeaderLabels({tr("Parameter"), tr("Value"), tr("± std dev")});
  errors_title_->setText(tr("Reprojection error per view (click a bar to select the view, Del drops it and calibrates again)"));
  errors_->SetAxisTitle(tr("RMS px"));
  save_->setText(tr("Save camera file..."));
  save_->setToolTip(tr("Write the camera file (OpenCV YAML); the live pipeline uses the new camera at once"));
  export_ros_->setText(tr("Export ROS camera_info..."));
  undistort_->setText(tr("Show the image undistorted"));
  heat_map_->setText(tr("Show the projection uncertainty over the image"));
  heat_map_->setToolTip(tr("How far the calibration's projection may be off across the image (the worst direction's "
                           "standard deviation, from the solve's covariance): hold the board where it is red"));
  residuals_->setText(tr("Show the residuals of all views over the image (arrows, %1x)").arg(IntrinsicsController::kResidualScale, 0, 'f', 0));
  residuals_->setToolTip(tr("From each measured corner towards where the calibration projects it, enlarged"));
  OnViewsChanged();
  OnResult();
}

void IntrinsicsPanel::Say(const QString& text, bool warn) {
  message_->setText(text);
  message_->setStyleSheet(warn ? QStringLiteral("color: #b00020") : QString());
  emit Message(text, warn);
}

void IntrinsicsPanel::SetActive(bool active) {
  active_ = active;
  c_key_->setEnabled(active);
  UpdateImageOverlays();
  controller_->SetLiveDetection(active && detect_live_->isChecked());
  if (!bench_.display) return;
  if (active) bench_.display->SetOverlayProvider(kOverlayOwner, [this](const LiveFrame& f) { return controller_->Overlay(f); });
  else bench_.display->SetOverlayProvider(kOverlayOwner, {});
  UpdateSource();
}

void IntrinsicsPanel::UpdateSource() {
  source_->setText(bench_.live && bench_.live->has_input() ? tr("Input: %1").arg(bench_.live->description()) : tr("No input open"));
}

QString IntrinsicsPanel::OpenFolder(const QString& folder) {
  const QString why = controller_->LoadFolder(folder.toStdString());
  if (!why.isEmpty()) return why;
  // The images in the image view too (paused), so each view can be seen and the board is drawn.
  if (bench_.live) bench_.live->Open(folder, false);
  source_->setText(tr("Folder: %1").arg(folder));
  UpdateButtons();
  return {};
}

void IntrinsicsPanel::ApplyBoard() {
  calibration::BoardSpec b;
  b.kind = KindAt(kind_->currentIndex());
  b.grid = cv::Size(cols_->value(), rows_->value());
  b.square_size_m = square_->value() / 1000.0;
  if (b.kind == calibration::BoardKind::kCharuco) {
    b.marker_size_m = marker_->value() / 1000.0;
    b.dictionary = dictionary_->currentText().toStdString();
  }
  marker_->setEnabled(b.kind == calibration::BoardKind::kCharuco);
  dictionary_->setEnabled(b.kind == calibration::BoardKind::kCharuco);
  if (const QString why = controller_->SetBoard(b); !why.isEmpty()) {
    Say(why, true);
    OnBoardChanged();
  }
}

void IntrinsicsPanel::OnBoardChanged() {
  const calibration::BoardSpec& b = controller_->board();
  for (QWidget* w : std::initializer_list<QWidget*>{kind_, cols_, rows_, square_, marker_, dictionary_}) w->blockSignals(true);
  kind_->setCurrentIndex(IndexOf(b.kind));
  cols_->setValue(b.grid.width);
  rows_->setValue(b.grid.height);
  square_->setValue(b.square_size_m * 1000.0);
  const bool charuco = b.kind == calibration::BoardKind::kCharuco;
  if (charuco) {
    marker_->setValue(b.marker_size_m * 1000.0);
    dictionary_->setCurrentText(QString::fromStdString(b.dictionary));
  }
  marker_->setEnabled(charuco);
  dictionary_->setEnabled(charuco);
  for (QWidget* w : std::initializer_list<QWidget*>{kind_, cols_, rows_, square_, marker_, dictionary_}) w->blockSignals(false);
}

void IntrinsicsPanel::OnViewsChanged() {
  const int keep = selected();
  model_views_->Refresh();
  const auto& views = controller_->views();
  count_->setText(tr("%n view(s) captured", nullptr, static_cast<int>(views.size())));
  // The board is that of the views: changed only with none captured.
  const bool none = views.empty();
  for (QWidget* w : std::initializer_list<QWidget*>{kind_, cols_, rows_, square_}) {
    w->setEnabled(none);
    w->setToolTip(none ? QString() : tr("Delete the views to change the board"));
  }
  const calibration::Coverage& c = controller_->coverage();
  const auto size = controller_->image_size();
  grid_->SetCoverage(c, size ? static_cast<double>(size->width) / size->height : 4.0 / 3.0);
  const double progress[] = {c.x_progress, c.y_progress, c.size_progress, c.skew_progress};
  for (size_t i = 0; i < bars_.size(); ++i) bars_[i]->setValue(static_cast<int>(std::lround(100 * std::clamp(progress[i], 0.0, 1.0))));
  hint_->setText(controller_->CoverageHints().join(QLatin1Char('\n')));
  // The error bars: the captured views that were in the last calibration.
  bar_ids_.clear();
  std::vector<double> values;
  QStringList labels;
  for (size_t i = 0; i < views.size(); ++i)
    if (const auto rms = controller_->ViewRms(views[i]->id)) {
      bar_ids_.push_back(views[i]->id);
      values.push_back(*rms);
      labels << QString::number(i + 1);
    }
  errors_->SetBars(values, labels);
  if (keep >= 0 && controller_->IndexOf(keep) >= 0) Select(keep);
  else ShowSelected();
  UpdateButtons();
}

int IntrinsicsPanel::selected() const {
  const QModelIndex i = table_->selectionModel()->currentIndex();
  if (!i.isValid() || !table_->selectionModel()->isRowSelected(i.row(), {})) {
    const auto rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : model_views_->IdAt(rows.front().row());
  }
  return model_views_->IdAt(i.row());
}

void IntrinsicsPanel::Select(int id) {
  const int row = controller_->IndexOf(id);
  if (row < 0) return;
  table_->selectionModel()->setCurrentIndex(model_views_->index(row, 0),
                                            QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table_->scrollTo(model_views_->index(row, 0));
}

void IntrinsicsPanel::ShowSelected() {
  const int id = selected();
  const CapturedView* v = id >= 0 ? controller_->Find(id) : nullptr;
  int bar = -1;
  for (size_t i = 0; i < bar_ids_.size(); ++i)
    if (bar_ids_[i] == id) bar = static_cast<int>(i);
  errors_->SetHighlighted(bar);
  if (!v || v->grey.empty()) {
    preview_->clear();
    return;
  }
  // The view with its points (and, after a calibration, its residuals 20x as arrows).
  QImage img = QImage(v->grey.data, v->grey.cols, v->grey.rows, static_cast<qsizetype>(v->grey.step), QImage::Format_Grayscale8)
                   .convertToFormat(QImage::Format_RGB32);
  {
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(0, 220, 0), std::max(1.0, v->grey.cols / 320.0)));
    const double r = std::max(2.0, v->grey.cols / 160.0);
    for (const auto& c : v->view.corners) p.drawEllipse(QPointF(c.x, c.y), r, r);
    if (const auto& res = controller_->result()) {
      const auto& rc = res->calibration;
      for (size_t i = 0; i < res->view_ids.size(); ++i)
        if (res->view_ids[i] == id && i < rc.residuals_px.size() && i < rc.views.size()) {
          p.setPen(QPen(QColor(255, 60, 60), std::max(1.0, v->grey.cols / 320.0)));
          for (size_t k = 0; k < rc.residuals_px[i].size() && k < rc.views[i].corners.size(); ++k) {
            const QPointF a(rc.views[i].corners[k].x, rc.views[i].corners[k].y);
            p.drawLine(a, a - 20.0 * QPointF(rc.residuals_px[i][k].x, rc.residuals_px[i][k].y));
          }
        }
    }
  }
  preview_->setPixmap(QPixmap::fromImage(img.scaledToWidth(kPreviewPx, Qt::SmoothTransformation)));
  // Shown in the image view too when it came from the input open there.
  if (bench_.live && v->frame_index && v->input == bench_.live->input() && bench_.live->seekable()) bench_.live->Seek(*v->frame_index);
}

void IntrinsicsPanel::DeleteSelected() {
  std::vector<int> ids;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) ids.push_back(model_views_->IdAt(i.row()));
  if (ids.empty()) return;
  const bool had_result = controller_->result().has_value();
  controller_->Remove(ids);
  // Dropping a bad view after a calibration: calibrate again without it.
  if (had_result && !controller_->calibrating() && static_cast<int>(controller_->views().size()) >= controller_->options().min_views)
    if (const QString why = controller_->Calibrate(); !why.isEmpty()) Say(why, true);
}

void IntrinsicsPanel::Flash() {
  QPalette p = count_->palette();
  p.setColor(QPalette::Window, QColor(255, 230, 80));
  count_->setPalette(p);
  QTimer::singleShot(250, count_, [this] { count_->setPalette(QPalette()); });
}

void IntrinsicsPanel::OnLiveBoard() {
  const auto b = controller_->live_board();
  if (!b) live_status_->clear();
  else if (b->detection.found())
    live_status_->setText(tr("Board found: %1 points (%2 ms)").arg(b->detection.view.corners.size()).arg(b->detect_ms, 0, 'f', 0));
  else
    live_status_->setText(tr("No board in the live image: %1").arg(QString::fromStdString(b->detection.why)));
  if (active_ && bench_.display) bench_.display->Refresh();
}

void IntrinsicsPanel::UpdateImageOverlays() {
  const auto& r = controller_->result();
  const bool camera_mode = !bench_.display || bench_.display->mode() == ViewMode::kCamera;
  const bool heat = r && !r->uncertainty_heat.isNull();
  if (!r) heat_scale_->setText(tr("Calibrate to see the projection uncertainty."));
  else if (!heat) heat_scale_->setText(tr("The projection uncertainty could not be computed (a singular solve)."));
  else
    heat_scale_->setText(tr("Projection uncertainty: blue 0 px to red %1 px and more (largest %2 px, mean %3 px)")
                             .arg(r->uncertainty_scale_px, 0, 'g', 3)
                             .arg(r->calibration.uncertainty.Max(), 0, 'f', 2)
                             .arg(r->calibration.uncertainty.Mean(), 0, 'f', 2));
  heat_scale_->setVisible(heat_map_->isChecked());
  if (heat_overlay_) {
    if (heat)
      heat_overlay_->SetHeat(r->uncertainty_heat, r->calibration.camera.image_size(), r->uncertainty_scale_px,
                             tr("Projection uncertainty: 0 to %1 px").arg(r->uncertainty_scale_px, 0, 'g', 3));
    else
      heat_overlay_->SetHeat(QImage(), {}, 0.0, QString());
    heat_overlay_->SetWanted(active_ && heat_map_->isChecked() && camera_mode);
  }
  controller_->SetShowResiduals(residuals_->isChecked() && camera_mode);
  if (active_ && bench_.display) bench_.display->Refresh();
}

void IntrinsicsPanel::OnAutoCapture() {
  if (!controller_->auto_capture()) {
    auto_status_->clear();
    return;
  }
  const AutoCaptureDecision& d = controller_->auto_capture_state();
  const AutoCaptureOptions& o = controller_->auto_capture_options();
  using S = AutoCaptureDecision::State;
  switch (d.state) {
    case S::kNoBoard: auto_status_->setText(tr("Auto-capture: waiting for the board.")); break;
    case S::kMoving:
      auto_status_->setText(tr("Auto-capture: hold the board still (%1 of %2 detections still).").arg(d.still_count).arg(o.still_detections));
      break;
    case S::kKnown:
      auto_status_->setText(tr("Auto-capture: this pose is captured already; move the board to a new place or tilt it."));
      break;
    case S::kCapture: auto_status_->setText(tr("Auto-capture: view taken.")); break;
  }
}

void IntrinsicsPanel::OnCalibrationFinished(const QString& failure) {
  progress_->setValue(failure.isEmpty() ? 1000 : 0);
  progress_->setFormat(QStringLiteral("%p%"));
  if (!failure.isEmpty()) Say(failure, true);
  else if (const auto& r = controller_->result())
    Say(tr("Calibrated in %1 s.").arg(r->seconds, 0, 'f', 1));
  UpdateButtons();
}

void IntrinsicsPanel::OnResult() {
  const auto& r = controller_->result();
  UpdateImageOverlays();
  if (!r) {
    summary_->setText(tr("Not calibrated yet."));
    warnings_->clear();
    parameters_->setRowCount(0);
    difference_->clear();
    UpdateButtons();
    return;
  }
  const calibration::IntrinsicCalibration& c = r->calibration;
  summary_->setText(tr("RMS reprojection error %1 px over %2 views (%3 model, %4x%5 px)")
                        .arg(c.rms_px, 0, 'f', 3)
                        .arg(c.view_names.size())
                        .arg(IntrinsicsController::ModelTitle(c.model))
                        .arg(c.camera.width())
                        .arg(c.camera.height()));
  warnings_->setText(controller_->Warnings().join(QLatin1Char('\n')));
  parameters_->setRowCount(static_cast<int>(c.parameters.size()));
  for (size_t i = 0; i < c.parameters.size(); ++i) {
    const auto& p = c.parameters[i];
    const int row = static_cast<int>(i);
    parameters_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(p.name)));
    parameters_->setItem(row, 1, new QTableWidgetItem(QString::number(p.value, 'g', 7)));
    parameters_->setItem(row, 2, new QTableWidgetItem(p.fixed ? tr("fixed") : std::isnan(p.std_dev) ? tr("unknown") : QString::number(p.std_dev, 'g', 3)));
    bool undetermined = false;
    for (const auto& u : c.undetermined) undetermined |= u.name == p.name;
    if (undetermined)
      for (int col = 0; col < 3; ++col) parameters_->item(row, col)->setForeground(QColor(176, 0, 32));
  }
  if (r->difference)
    difference_->setText(tr("Against the camera file loaded: largest difference %1 px, mean %2 px over the whole image")
                             .arg(r->difference->max_px, 0, 'f', 2)
                             .arg(r->difference->mean_px, 0, 'f', 2));
  else
    difference_->setText(tr("No camera file of this image size is loaded to compare with."));
  UpdateButtons();
}

QString IntrinsicsPanel::SaveCamera(const QString& path) {
  const QString why = controller_->SaveCamera(path.toStdString());
  if (!why.isEmpty()) Say(why, true);
  else Say(tr("Camera file saved to %1; the live pipeline uses it now.").arg(path));
  return why;
}

QString IntrinsicsPanel::ExportRos(const QString& path) {
  const QString why = controller_->ExportRosCameraInfo(path.toStdString());
  if (!why.isEmpty()) Say(why, true);
  else Say(tr("ROS camera_info written to %1").arg(path));
  return why;
}

void IntrinsicsPanel::UpdateButtons() {
  const bool busy = controller_->calibrating();
  const bool loading = controller_->loading();
  calibrate_->setEnabled(!busy && !loading && static_cast<int>(controller_->views().size()) >= controller_->options().min_views);
  cancel_->setEnabled(busy);
  delete_->setEnabled(!controller_->views().empty());
  clear_->setEnabled(!controller_->views().empty());
  open_->setEnabled(!loading);
  save_->setEnabled(controller_->result().has_value());
  export_ros_->setEnabled(controller_->result().has_value());
}

}  // namespace sv::widgets
