#include "widgets/panels/kinematics/kinematics_panel.h"

#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMessageBox>
#include <QVBoxLayout>
#include <cmath>

#include "vision/geometry/pose_presets.h"
#include "widgets/live/display_controller.h"
#include "widgets/live/live_controller.h"
#include "widgets/core/file_dialogs.h"

namespace sv::widgets {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr size_t kChartPoints = 1500;  // the chart shows at most this many iterations (evenly thinned)
const QString kOverlayOwner = QStringLiteral("kinematics");

QString PresetTitle(vision::PosePreset p) {
  switch (p) {
    case vision::PosePreset::kCentreFacingOpponentGoal: return KinematicsPanel::tr("Centre mark, facing the opponent goal");
    case vision::PosePreset::kCentreFacingOwnGoal: return KinematicsPanel::tr("Centre mark, facing the own goal");
    case vision::PosePreset::kPenaltyMarkFacingGoal: return KinematicsPanel::tr("Penalty mark, facing the opponent goal");
    case vision::PosePreset::kOwnPenaltyMarkFacingGoal: return KinematicsPanel::tr("Own penalty mark, facing the own goal");
    case vision::PosePreset::kRightTouchLineFacingCentre: return KinematicsPanel::tr("Right touch line, facing the centre");
    case vision::PosePreset::kLeftTouchLineFacingCentre: return KinematicsPanel::tr("Left touch line, facing the centre");
  }
  return {};
}

QString FileName(const std::filesystem::path& p) { return QString::fromStdString(p.filename().string()); }

}  // namespace

KinematicsPanel::KinematicsPanel(const Workbench& bench, QWidget* parent)
    : Panel(parent), bench_(bench), live_(bench.live), display_(bench.display) {
  controller_ = new KinematicsController(bench_.live, this);
  model_ = new CorrespondenceModel(controller_, this);

  hint_ = new QLabel(this);
  hint_->setWordWrap(true);
  cancel_click_ = new QPushButton(this);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("kinematics_message"));  // found by the tests
  message_->setWordWrap(true);

  // Robot, field, pose, diagram, magnifier.
  robot_box_ = new QGroupBox(this);
  robot_label_ = new QLabel(this);
  robot_file_ = new QLabel(this);
  robot_file_->setWordWrap(true);  // a long name wraps rather than widening the dock
  open_robot_ = new QPushButton(this);
  open_robot_->setObjectName(QStringLiteral("open_robot_config"));  // found by the tests
  save_offsets_ = new QPushButton(this);
  save_offsets_->setObjectName(QStringLiteral("save_offsets"));  // found by the tests
  field_label_ = new QLabel(this);
  field_file_ = new QLabel(this);
  field_file_->setWordWrap(true);
  open_field_ = new QPushButton(this);
  open_field_->setObjectName(QStringLiteral("open_field_file"));  // found by the tests
  for (size_t i = 0; i < 3; ++i) {
    pose_labels_[i] = new QLabel(this);
    pose_[i] = new QDoubleSpinBox(this);
    pose_[i]->setDecimals(i < 2 ? 3 : 1);
    pose_[i]->setSingleStep(i < 2 ? 0.1 : 5.0);
    pose_[i]->setRange(i < 2 ? -20.0 : -180.0, i < 2 ? 20.0 : 180.0);
    pose_[i]->setSuffix(i < 2 ? QStringLiteral(" m") : QStringLiteral(" °"));
    pose_[i]->setKeyboardTracking(false);
  }
  presets_ = new QComboBox(this);
  follow_ = new QCheckBox(this);
  follow_->setChecked(controller_->follow_frame_pose());
  diagram_ = new FieldDiagram(this);
  diagram_->SetField(controller_->field(), controller_->features());
  magnifier_ = new Magnifier(this);
  zoom_label_ = new QLabel(this);
  zoom_ = new QSpinBox(this);
  zoom_->setRange(2, 32);
  zoom_->setValue(magnifier_->zoom());
  zoom_->setSuffix(QStringLiteral("×"));
  snap_label_ = new QLabel(this);
  snap_ = new QDoubleSpinBox(this);
  snap_->setRange(0.0, 2.0);
  snap_->setSingleStep(0.05);
  snap_->setDecimals(2);
  snap_->setSuffix(QStringLiteral(" m"));
  snap_->setValue(controller_->snap_radius_m());
  diagram_->SetSnapRadius(controller_->snap_radius_m());

  auto* robot_layout = new QGridLayout(robot_box_);
  robot_layout->addWidget(robot_label_, 0, 0);
  robot_layout->addWidget(robot_file_, 0, 1, 1, 3);
  robot_layout->addWidget(open_robot_, 0, 4);
  robot_layout->addWidget(save_offsets_, 0, 5);
  robot_layout->addWidget(field_label_, 1, 0);
  robot_layout->addWidget(field_file_, 1, 1, 1, 3);
  robot_layout->addWidget(open_field_, 1, 4);
  auto* pose_row = new QHBoxLayout;
  for (size_t i = 0; i < 3; ++i) {
    pose_row->addWidget(pose_labels_[i]);
    pose_row->addWidget(pose_[i]);
  }
  pose_row->addStretch(1);
  robot_layout->addLayout(pose_row, 2, 0, 1, 6);
  auto* preset_row = new QHBoxLayout;
  preset_row->addWidget(presets_, 1);
  preset_row->addWidget(follow_);
  robot_layout->addLayout(preset_row, 3, 0, 1, 6);
  auto* diagram_row = new QHBoxLayout;
  diagram_row->addWidget(diagram_, 1);
  auto* side = new QVBoxLayout;
  side->addWidget(magnifier_);
  auto* zoom_row = new QHBoxLayout;
  zoom_row->addWidget(zoom_label_);
  zoom_row->addWidget(zoom_);
  side->addLayout(zoom_row);
  auto* snap_row = new QHBoxLayout;
  snap_row->addWidget(snap_label_);
  snap_row->addWidget(snap_);
  side->addLayout(snap_row);
  side->addStretch(1);
  diagram_row->addLayout(side);
  robot_layout->addLayout(diagram_row, 4, 0, 1, 6);

  // The correspondences.
  table_box_ = new QGroupBox(this);
  table_ = new QTableView(this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(CorrespondenceModel::kName, QHeaderView::Stretch);
  table_->setMinimumHeight(140);
  delete_ = new QPushButton(this);
  jump_ = new QPushButton(this);
  clear_ = new QPushButton(this);
  import_ = new QPushButton(this);
  import_->setObjectName(QStringLiteral("import_correspondences"));  // found by the tests
  export_ = new QPushButton(this);
  export_->setObjectName(QStringLiteral("export_correspondences"));  // found by the tests
  auto* table_layout = new QVBoxLayout(table_box_);
  table_layout->addWidget(table_);
  auto* table_buttons = new QHBoxLayout;
  for (QPushButton* b : {delete_, jump_, clear_}) table_buttons->addWidget(b);
  table_buttons->addStretch(1);
  table_layout->addLayout(table_buttons);
  auto* file_buttons = new QHBoxLayout;
  file_buttons->addStretch(1);
  file_buttons->addWidget(import_);
  file_buttons->addWidget(export_);
  table_layout->addLayout(file_buttons);

  // The solve.
  solve_box_ = new QGroupBox(this);
  method_label_ = new QLabel(this);
  method_ = new QComboBox(this);
  method_->addItems({QString(), QString()});
  method_->setCurrentIndex(1);
  loss_label_ = new QLabel(this);
  loss_ = new QComboBox(this);
  loss_->addItems({QString(), QString()});
  loss_->setCurrentIndex(1);
  huber_ = new QDoubleSpinBox(this);
  huber_->setRange(0.1, 1000.0);
  huber_->setValue(controller_->options().huber_px);
  huber_->setSuffix(QStringLiteral(" px"));
  free_label_ = new QLabel(this);
  for (size_t i = 0; i < free_.size(); ++i) {
    free_[i] = new QCheckBox(this);
    free_[i]->setChecked(i < 6);
  }
  solve_ = new QPushButton(this);
  cancel_ = new QPushButton(this);
  cancel_->setEnabled(false);
  from_lines_ = new QPushButton(this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  chart_ = new plots::ConvergencePlot(QString(), QString(), this);
  chart_->setMinimumHeight(150);
  result_ = new QLabel(this);
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  use_as_start_ = new QPushButton(this);
  use_as_start_->setEnabled(false);
  show_before_ = new QCheckBox(this);
  show_before_->setChecked(controller_->show_before());
  show_after_ = new QCheckBox(this);
  show_after_->setChecked(controller_->show_after());
  auto* solve_layout = new QVBoxLayout(solve_box_);
  auto* options_row = new QHBoxLayout;
  options_row->addWidget(method_label_);
  options_row->addWidget(method_, 1);
  options_row->addWidget(loss_label_);
  options_row->addWidget(loss_);
  options_row->addWidget(huber_);
  solve_layout->addLayout(options_row);
  // The translations over the rotations, the focal scale beside them: narrow enough for a dock.
  auto* free_grid = new QGridLayout;
  free_grid->addWidget(free_label_, 0, 0);
  for (int i = 0; i < 6; ++i) free_grid->addWidget(free_[static_cast<size_t>(i)], i / 3, 1 + i % 3);
  free_grid->addWidget(free_[6], 0, 4);
  free_grid->setColumnStretch(5, 1);
  solve_layout->addLayout(free_grid);
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(solve_);
  run_row->addWidget(cancel_);
  run_row->addWidget(from_lines_);
  run_row->addWidget(progress_, 1);
  solve_layout->addLayout(run_row);
  solve_layout->addWidget(chart_);
  solve_layout->addWidget(result_);
  auto* after_row = new QHBoxLayout;
  after_row->addWidget(use_as_start_);
  after_row->addStretch(1);
  after_row->addWidget(show_before_);
  after_row->addWidget(show_after_);
  solve_layout->addLayout(after_row);

  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  auto* hint_row = new QHBoxLayout;
  hint_row->addWidget(hint_, 1);
  hint_row->addWidget(cancel_click_);
  layout->addLayout(hint_row);
  layout->addWidget(message_);
  layout->addWidget(robot_box_);
  layout->addWidget(table_box_);
  layout->addWidget(solve_box_);
  layout->addStretch(1);
  SetScrollingContent(content, /*scroll_across=*/true);

  // Wiring: the controller's state into the widgets.
  connect(controller_, &KinematicsController::PendingChanged, this, [this] {
    UpdateHint();
    diagram_->SetAwaiting(controller_->pending().has_value());
    if (const auto& p = controller_->pending()) {
      magnifier_->SetCentre(p->pixel.array().round().matrix());
      magnifier_->SetMark(p->pixel);
    } else {
      magnifier_->SetMark(std::nullopt);
    }
  });
  connect(controller_, &KinematicsController::PoseChanged, this, &KinematicsPanel::UpdatePose);
  connect(controller_, &KinematicsController::RobotChanged, this, &KinematicsPanel::UpdateFiles);
  connect(controller_, &KinematicsController::FieldChanged, this, [this] {
    diagram_->SetField(controller_->field(), controller_->features());
    UpdateFiles();
  });
  connect(controller_, &KinematicsController::OverlayChanged, this, [this] {
    UpdatePoints();
    if (active_ && display_) display_->Refresh();
  });
  connect(controller_, &KinematicsController::ResidualsChanged, this, &KinematicsPanel::UpdatePoints);
  connect(controller_, &KinematicsController::ResultChanged, this, &KinematicsPanel::UpdateResult);
  connect(controller_, &KinematicsController::StartChanged, this, &KinematicsPanel::UpdateResult);
  connect(controller_, &KinematicsController::Message, this, [this](const QString& m, bool warn) { ShowMessage(m, warn); });
  connect(controller_, &KinematicsController::JobStarted, this, [this] {
    solve_->setEnabled(false);
    from_lines_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    UpdateChart();
  });
  connect(controller_, &KinematicsController::JobProgress, this, [this] {
    progress_->setValue(static_cast<int>(std::lround(1000 * controller_->job().fraction())));
    UpdateChart();
  });
  connect(controller_, &KinematicsController::JobFinished, this, [this](const QString& failure) {
    solve_->setEnabled(true);
    from_lines_->setEnabled(true);
    cancel_->setEnabled(false);
    progress_->setValue(failure.isEmpty() ? 1000 : 0);
    UpdateChart();
    if (!failure.isEmpty()) ShowMessage(failure, true);
    else ShowMessage(tr("Solved."));
  });
  connect(bench_.live, &LiveController::FrameChanged, this, &KinematicsPanel::OnFrame);
  connect(bench_.view, &ImageView::HoverPixel, this, [this](std::optional<QPointF> px) {
    if (!active_ || !px || controller_->pending() || !display_) return;
    if (const auto f = display_->ToFramePixel(*px)) magnifier_->SetCentre(*f);
  });

  // The widgets' edits into the controller.
  connect(cancel_click_, &QPushButton::clicked, controller_, &KinematicsController::CancelPending);
  connect(magnifier_, &Magnifier::Picked, this, [this](QPointF px) {
    if (controller_->pending()) {
      controller_->Refine({px.x(), px.y()});
    } else if (const auto f = live_ ? live_->current() : nullptr) {
      if (const QString why = controller_->Begin(*f, {px.x(), px.y()}); !why.isEmpty()) ShowMessage(why, true);
    }
  });
  connect(zoom_, &QSpinBox::valueChanged, magnifier_, &Magnifier::SetZoom);
  connect(snap_, &QDoubleSpinBox::valueChanged, this, [this](double r) {
    controller_->SetSnapRadius(r);
    diagram_->SetSnapRadius(r);
  });
  connect(diagram_, &FieldDiagram::FieldClicked, this, [this](QPointF field) {
    if (!controller_->pending()) {
      ShowMessage(tr("Click the point in the image first, then its place on the field."));
      return;
    }
    const int row = controller_->Complete({field.x(), field.y()});
    if (row >= 0) {
      ShowMessage(tr("Correspondence %1 added: %2").arg(row + 1).arg(KinematicsController::RowTitle(controller_->correspondences()[static_cast<size_t>(row)])));
      table_->scrollToBottom();
    }
  });
  connect(diagram_, &FieldDiagram::PoseDragged, this, [this](double x, double y, double theta) { controller_->SetPose({x, y, theta}); });
  for (size_t i = 0; i < 3; ++i)
    connect(pose_[i], &QDoubleSpinBox::valueChanged, this, [this] {
      if (syncing_) return;
      controller_->SetPose({pose_[0]->value(), pose_[1]->value(), pose_[2]->value() * kDeg});
    });
  connect(presets_, &QComboBox::activated, this, [this](int i) {
    if (i <= 0) return;  // the first entry is the prompt
    controller_->SetPose(vision::PresetPose(static_cast<vision::PosePreset>(i - 1), controller_->field()));
    presets_->setCurrentIndex(0);
  });
  connect(follow_, &QCheckBox::toggled, controller_, &KinematicsController::SetFollowFramePose);
  connect(open_robot_, &QPushButton::clicked, this, [this] {
    const QString f = widgets::ChooseFileToOpen(this, tr("Open a robot config"), QString::fromStdString(controller_->robot_path().string()),
                                                   tr("Robot configs (*.yaml *.yml);;All files (*)"));
    if (f.isEmpty()) return;
    if (const QString why = controller_->OpenRobotConfig(f.toStdString()); !why.isEmpty()) ShowMessage(why, true);
  });
  connect(save_offsets_, &QPushButton::clicked, this, [this] {
    const QString f = widgets::ChooseFileToSave(this, tr("Save the offsets into a robot config"),
                                                   QString::fromStdString(controller_->robot_path().string()), tr("Robot configs (*.yaml *.yml)"));
    if (f.isEmpty()) return;
    if (const QString why = controller_->SaveOffsets(f.toStdString()); !why.isEmpty()) ShowMessage(why, true);
    else ShowMessage(tr("Offsets saved to %1").arg(f));
  });
  connect(open_field_, &QPushButton::clicked, this, [this] {
    const QString f = widgets::ChooseFileToOpen(this, tr("Open a field file"), QString(), tr("Field files (*.yaml *.yml);;All files (*)"));
    if (f.isEmpty()) return;
    if (const QString why = controller_->OpenFieldFile(f.toStdString()); !why.isEmpty()) ShowMessage(why, true);
  });
  auto selected_rows = [this] {
    std::vector<int> rows;
    for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows.push_back(i.row());
    if (rows.empty() && table_->currentIndex().isValid()) rows.push_back(table_->currentIndex().row());
    return rows;
  };
  connect(delete_, &QPushButton::clicked, this, [this, selected_rows] { controller_->Remove(selected_rows()); });
  connect(jump_, &QPushButton::clicked, this, [this, selected_rows] {
    const auto rows = selected_rows();
    if (rows.empty() || !controller_->JumpTo(rows.front())) ShowMessage(tr("That correspondence has no frame to go to in this input."), true);
  });
  connect(table_, &QTableView::doubleClicked, this, [this](const QModelIndex& i) {
    if (i.column() == CorrespondenceModel::kFrame) controller_->JumpTo(i.row());
  });
  connect(clear_, &QPushButton::clicked, controller_, &KinematicsController::Clear);
  connect(import_, &QPushButton::clicked, this, [this] {
    const QString f = widgets::ChooseFileToOpen(this, tr("Import correspondences"), QString::fromStdString(controller_->samples_path().string()),
                                                   tr("Correspondence files (*.json);;All files (*)"));
    if (f.isEmpty()) return;
    if (const QString why = controller_->Import(f.toStdString()); !why.isEmpty()) ShowMessage(why, true);
    else ShowMessage(tr("%n correspondences imported from %1", nullptr, static_cast<int>(controller_->correspondences().size())).arg(f));
  });
  connect(export_, &QPushButton::clicked, this, [this] {
    const QString f = widgets::ChooseFileToSave(this, tr("Export correspondences"),
                                                   controller_->samples_path().empty() ? QStringLiteral("samples.json")
                                                                                       : QString::fromStdString(controller_->samples_path().string()),
                                                   tr("Correspondence files (*.json)"));
    if (f.isEmpty()) return;
    if (const QString why = controller_->Export(f.toStdString()); !why.isEmpty()) ShowMessage(why, true);
    else ShowMessage(tr("Correspondences exported to %1").arg(f));
  });
  connect(solve_, &QPushButton::clicked, this, [this] {
    ApplyOptions();
    if (const QString why = controller_->Solve(); !why.isEmpty()) ShowMessage(why, true);
  });
  connect(cancel_, &QPushButton::clicked, controller_, &KinematicsController::Cancel);
  connect(from_lines_, &QPushButton::clicked, this, [this] {
    if (const QString why = controller_->SolveFromLines(); !why.isEmpty()) ShowMessage(why, true);
  });
  connect(use_as_start_, &QPushButton::clicked, controller_, &KinematicsController::UseResultAsStart);
  connect(show_before_, &QCheckBox::toggled, controller_, &KinematicsController::SetShowBefore);
  connect(show_after_, &QCheckBox::toggled, controller_, &KinematicsController::SetShowAfter);
  connect(loss_, &QComboBox::currentIndexChanged, this, [this](int i) { huber_->setEnabled(i == 1); });

  Retranslate();
  UpdatePose();
  UpdateFiles();
  UpdateResult();
  UpdatePoints();
}

void KinematicsPanel::Retranslate() {
  UpdateHint();
  cancel_click_->setText(tr("Cancel click"));
  robot_box_->setTitle(tr("Robot and field"));
  robot_label_->setText(tr("Robot config:"));
  open_robot_->setText(tr("Open…"));
  save_offsets_->setText(tr("Save offsets…"));
  save_offsets_->setToolTip(tr("Write the result's offsets (or the start offsets) into a robot config"));
  field_label_->setText(tr("Field:"));
  open_field_->setText(tr("Open…"));
  open_field_->setToolTip(tr("A field file with your venue's real dimensions (docs/formats.md)"));
  const QString pose_names[] = {tr("x"), tr("y"), tr("heading")};
  for (size_t i = 0; i < 3; ++i) pose_labels_[i]->setText(pose_names[i]);
  pose_[0]->setToolTip(tr("The robot's position on the field, m (x towards the opponent goal, y to the left)"));
  presets_->clear();
  presets_->addItem(tr("Place the robot at…"));
  for (const vision::PosePreset p : vision::AllPosePresets()) presets_->addItem(PresetTitle(p));
  follow_->setText(tr("Use the frame's pose"));
  follow_->setToolTip(tr("Frames of recordings that know where the robot stood set the pose themselves"));
  zoom_label_->setText(tr("Zoom"));
  snap_label_->setText(tr("Snap"));
  snap_->setToolTip(tr("A field click snaps to the nearest feature within this distance"));
  table_box_->setTitle(tr("Correspondences"));
  delete_->setText(tr("Delete"));
  jump_->setText(tr("Go to frame"));
  clear_->setText(tr("Clear"));
  import_->setText(tr("Import…"));
  export_->setText(tr("Export…"));
  solve_box_->setTitle(tr("Solve"));
  method_label_->setText(tr("Method"));
  method_->setItemText(0, tr("Hill-climbing (the paper's)"));
  method_->setItemText(1, tr("Ceres (Levenberg–Marquardt)"));
  loss_label_->setText(tr("Loss"));
  loss_->setItemText(0, tr("Squared"));
  loss_->setItemText(1, tr("Huber"));
  huber_->setToolTip(tr("Residuals above this count linearly, so one mis-click cannot drag the offsets"));
  free_label_->setText(tr("Free:"));
  const QString free_names[] = {tr("x"), tr("y"), tr("z"), tr("roll"), tr("pitch"), tr("yaw"), tr("focal scale")};
  for (size_t i = 0; i < free_.size(); ++i) free_[i]->setText(free_names[i]);
  free_[6]->setToolTip(tr("Also solve for a common scale of the focal lengths (the lens' focal length drifted)"));
  solve_->setText(tr("Solve"));
  cancel_->setText(tr("Cancel"));
  from_lines_->setText(tr("From field lines"));
  from_lines_->setToolTip(tr("Calibrate automatically from the field lines the pipeline finds in the recording's frames (calibrate-lines)"));
  chart_->SetAxisTitles(tr("iteration"), tr("RMS px"));
  use_as_start_->setText(tr("Use as start"));
  use_as_start_->setToolTip(tr("Start the next solve from this result (and draw it as 'before')"));
  show_before_->setText(tr("Lines before"));
  show_after_->setText(tr("Lines after"));
  UpdateFiles();
  UpdateResult();
}

void KinematicsPanel::UpdateHint() {
  if (controller_->pending())
    hint_->setText(tr("Now click the point's true place on the field diagram (it snaps to the nearest line crossing, mark or post). "
                      "A click in the magnifier moves the image point first."));
  else
    hint_->setText(tr("Click a point in the image whose place on the field you know (a line crossing, a mark, a post's foot), "
                      "then that place on the field diagram. Ctrl+Z takes a step back."));
  cancel_click_->setVisible(controller_->pending().has_value());
}

void KinematicsPanel::ShowMessage(const QString& text, bool warn) {
  message_->setText(text);
  message_->setStyleSheet(warn ? QStringLiteral("color: #b00020") : QString());
}

void KinematicsPanel::SetActive(bool active) {
  active_ = active;
  if (!display_ || !live_) return;
  if (active)
    display_->SetOverlayProvider(kOverlayOwner, [this](const LiveFrame& f) { return controller_->Overlay(f); });
  else
    display_->SetOverlayProvider(kOverlayOwner, {});
  OnFrame();
}

void KinematicsPanel::ImageClicked(QPointF view_px, Qt::KeyboardModifiers) {
  if (!live_ || !display_) return;
  const auto f = live_->current();
  const auto px = display_->ToFramePixel(view_px);
  if (!f || !px) return;
  if (const QString why = controller_->Begin(*f, *px); !why.isEmpty()) ShowMessage(why, true);
  else ShowMessage(tr("Image point %1, %2 on frame %3.").arg(px->x(), 0, 'f', 1).arg(px->y(), 0, 'f', 1).arg(f->frame.index));
}

void KinematicsPanel::OnFrame() {
  const auto f = live_ ? live_->current() : nullptr;
  if (!f) return;
  if (active_) magnifier_->SetFrame(f->frame.bgr);
  UpdatePose();
  UpdatePoints();
}

void KinematicsPanel::UpdatePose() {
  const auto f = live_ ? live_->current() : nullptr;
  const vision::FieldPose pose = f ? controller_->PoseFor(*f) : controller_->pose();
  syncing_ = true;
  pose_[0]->setValue(pose.x_m);
  pose_[1]->setValue(pose.y_m);
  pose_[2]->setValue(pose.theta_rad / kDeg);
  follow_->setChecked(controller_->follow_frame_pose());
  syncing_ = false;
  std::optional<double> head_yaw;
  if (f && f->frame.kinematics) head_yaw = f->frame.kinematics->head_yaw_rad;
  diagram_->SetPose(pose, head_yaw);
}

void KinematicsPanel::UpdatePoints() {
  const auto f = live_ ? live_->current() : nullptr;
  const int worst = controller_->worst_row();
  std::vector<FieldDiagram::Point> points;
  const Correspondences& cs = controller_->correspondences();
  for (size_t i = 0; i < cs.size(); ++i) {
    if (!cs[i].pose_known) continue;
    FieldDiagram::Point p;
    p.field_m = cs[i].field_m;
    p.number = static_cast<int>(i) + 1;
    p.on_frame = f && cs[i].frame_index == f->frame.index;
    p.worst = static_cast<int>(i) == worst && controller_->residuals()[i] && *controller_->residuals()[i] > 3.0;
    points.push_back(p);
  }
  diagram_->SetPoints(std::move(points));
}

void KinematicsPanel::UpdateFiles() {
  const auto& rp = controller_->robot_path();
  robot_file_->setText(rp.empty() ? tr("built-in (%1), zero offsets").arg(QString::fromStdString(controller_->robot().description.name)) : FileName(rp));
  robot_file_->setToolTip(QString::fromStdString(rp.string()));
  const auto& fp = controller_->field_path();
  const vision::FieldDimensions& d = controller_->field();
  field_file_->setText(fp.empty() ? tr("KidSize rules (%1 × %2 m)").arg(d.length_m).arg(d.width_m)
                                  : tr("%1 (%2 × %3 m)").arg(FileName(fp)).arg(d.length_m).arg(d.width_m));
  field_file_->setToolTip(QString::fromStdString(fp.string()));
}

void KinematicsPanel::UpdateChart() {
  const std::vector<QPointF>& h = controller_->rms_history();
  if (h.size() <= kChartPoints) {
    chart_->Replace(h);
    return;
  }
  std::vector<QPointF> thinned;
  thinned.reserve(kChartPoints + 1);
  const double step = static_cast<double>(h.size() - 1) / static_cast<double>(kChartPoints - 1);
  for (size_t i = 0; i < kChartPoints; ++i) thinned.push_back(h[static_cast<size_t>(std::lround(i * step))]);
  chart_->Replace(thinned);
}

void KinematicsPanel::ApplyOptions() {
  calibration::KinematicOptions& o = controller_->options();
  o.method = method_->currentIndex() == 0 ? calibration::KinematicMethod::kHillClimbing : calibration::KinematicMethod::kCeres;
  o.loss = loss_->currentIndex() == 0 ? calibration::RobustLoss::kSquared : calibration::RobustLoss::kHuber;
  o.huber_px = huber_->value();
  for (size_t i = 0; i < 6; ++i) o.free[i] = free_[i]->isChecked();
  o.estimate_focal_scale = free_[6]->isChecked();
}

QString KinematicsPanel::Format(const KinematicResult& r) const {
  const vision::KinematicOffset& o = r.offset;
  QString text;
  std::optional<Eigen::Matrix<double, 6, 1>> sd;
  if (r.clicks) {
    const calibration::KinematicCalibration& c = *r.clicks;
    sd = c.std_dev;
    const QString method = c.method == calibration::KinematicMethod::kCeres ? tr("Ceres") : tr("Hill-climbing");
    const QString stop = c.termination == calibration::SolverTermination::kConverged        ? tr("converged")
                         : c.termination == calibration::SolverTermination::kIterationLimit ? tr("stopped at the iteration limit")
                         : c.termination == calibration::SolverTermination::kCancelled      ? tr("cancelled")
                                                                                           : tr("failed");
    text += tr("<b>%1</b>: %2 after %3 iterations in %4 ms, from %5 of %6 correspondences.<br>")
                .arg(method, stop)
                .arg(c.iterations)
                .arg(1e3 * c.seconds, 0, 'f', 1)
                .arg(c.used_count())
                .arg(c.samples.size());
    text += tr("RMS %1 px → %2 px").arg(c.rms_before_px, 0, 'f', 2).arg(c.rms_after_px, 0, 'f', 2);
    for (const calibration::SampleOutcome& s : c.samples)
      if (!s.used) text += QStringLiteral("<br>") + tr("skipped %1: %2").arg(QString::fromStdString(s.name), QString::fromStdString(s.why_skipped));
  } else if (r.lines) {
    const calibration::LineCalibration& l = *r.lines;
    text += tr("<b>From field lines</b>: %1 frames, %2 of %3 segments matched to field lines; RMS %4 px → %5 px (point to line).")
                .arg(r.line_frames)
                .arg(l.matched)
                .arg(l.segments)
                .arg(l.rms_before_px, 0, 'f', 2)
                .arg(l.rms_after_px, 0, 'f', 2);
  }
  const calibration::KinematicOptions& opt = controller_->options();
  auto value = [&](int i, double v, double unit, const char* suffix, int decimals) {
    QString s = QString::number(v / unit, 'f', decimals);
    if (r.clicks && !opt.free[static_cast<size_t>(i)]) return s + QString::fromUtf8(suffix) + tr(" (held)");
    if (sd) s += QStringLiteral(" ± ") + QString::number((*sd)[i] / unit, 'f', decimals);
    return s + QString::fromUtf8(suffix);
  };
  const QString names[] = {tr("x"), tr("y"), tr("z"), tr("roll"), tr("pitch"), tr("yaw")};
  text += QStringLiteral("<table>");
  for (int i = 0; i < 3; ++i)
    text += QStringLiteral("<tr><td>%1</td><td align=right>&nbsp;%2</td><td>&nbsp;&nbsp;&nbsp;%3</td><td align=right>&nbsp;%4</td></tr>")
                .arg(names[i], value(i, o.translation_m[i], 1e-3, " mm", 2), names[i + 3],
                     value(i + 3, o.rotation_rad[i], kDeg, "°", 3));
  text += QStringLiteral("</table>");
  if (r.clicks && r.clicks->focal_scale_std_dev)
    text += tr("focal length scale %1 ± %2 (not saved with the offsets: it belongs in the camera file)")
                .arg(r.focal_scale, 0, 'f', 5)
                .arg(*r.clicks->focal_scale_std_dev, 0, 'f', 5);
  const int worst = controller_->worst_row();
  if (worst >= 0) {
    const Correspondence& c = controller_->correspondences()[static_cast<size_t>(worst)];
    text += QStringLiteral("<br>") + tr("Worst: #%1 %2 (frame %3): %4 px")
                                         .arg(worst + 1)
                                         .arg(KinematicsController::RowTitle(c))
                                         .arg(c.frame_index >= 0 ? QString::number(c.frame_index) : tr("—"))
                                         .arg(*controller_->residuals()[static_cast<size_t>(worst)], 0, 'f', 2);
  }
  return text;
}

void KinematicsPanel::UpdateResult() {
  const auto& r = controller_->result();
  use_as_start_->setEnabled(r.has_value());
  if (!r) {
    result_->setText(tr("No result yet. Solve needs at least four correspondences, from several frames with different head poses."));
    return;
  }
  result_->setText(Format(*r));
}

bool KinematicsPanel::ConfirmClose() {
  const bool samples = controller_->correspondences_modified() && !controller_->correspondences().empty();
  const bool offsets = controller_->offsets_unsaved();
  if (!samples && !offsets) return true;
  QString what;
  if (samples) what += tr("The correspondences are not exported.") + QLatin1Char(' ');
  if (offsets) what += tr("The solved offsets are not saved into a robot config.");
  const auto answer = QMessageBox::question(this, tr("Unsaved kinematic calibration"), what + QStringLiteral("\n\n") + tr("Save them first?"),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  if (samples) {
    const QString f = widgets::ChooseFileToSave(this, tr("Export correspondences"), QStringLiteral("samples.json"), tr("Correspondence files (*.json)"));
    if (f.isEmpty()) return false;
    if (const QString why = controller_->Export(f.toStdString()); !why.isEmpty()) {
      QMessageBox::warning(this, tr("Kinematics"), why);
      return false;
    }
  }
  if (offsets) {
    const QString f = widgets::ChooseFileToSave(this, tr("Save the offsets into a robot config"),
                                                   QString::fromStdString(controller_->robot_path().string()), tr("Robot configs (*.yaml *.yml)"));
    if (f.isEmpty()) return false;
    if (const QString why = controller_->SaveOffsets(f.toStdString()); !why.isEmpty()) {
      QMessageBox::warning(this, tr("Kinematics"), why);
      return false;
    }
  }
  return true;
}

}  // namespace sv::widgets
