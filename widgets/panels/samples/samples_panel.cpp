#include "widgets/panels/samples/samples_panel.h"

#include <QDir>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QSettings>
#include <QVBoxLayout>
#include <cmath>

#include "vision/io/recording.h"
#include "widgets/config/config_document.h"
#include "widgets/core/image_conversion.h"
#include "widgets/live/display_controller.h"
#include "widgets/live/live_controller.h"
#include "widgets/core/file_dialogs.h"

namespace sv::widgets {
namespace {

constexpr const char* kOverlayOwner = "samples";
const cv::Scalar kCandidateColour(0, 200, 255), kRejectedColour(160, 160, 160);

// The candidate under a frame pixel (inside its circle, the nearest centre first); -1 for none.
int CandidateAt(const vision::Detections& d, const Eigen::Vector2d& px) {
  int best = -1;
  double best_d = 1e9;
  for (size_t i = 0; i < d.ball_candidates.size(); ++i) {
    const auto& c = d.ball_candidates[i];
    const double dist = (c.center_px - px).norm();
    if (dist <= std::max(c.radius_px, 4.0) && dist < best_d) {
      best = static_cast<int>(i);
      best_d = dist;
    }
  }
  return best;
}

cv::Rect BoxOf(const vision::BallCandidate& c) {
  return cv::Rect(static_cast<int>(std::lround(c.box_px[0])), static_cast<int>(std::lround(c.box_px[1])),
                  std::max(1, static_cast<int>(std::lround(c.box_px[2]))), std::max(1, static_cast<int>(std::lround(c.box_px[3]))));
}

}  // namespace

SamplesPanel::SamplesPanel(const Workbench& bench, QWidget* parent) : Panel(parent), bench_(bench) {
  collector_ = new SampleCollector(this);
  grid_model_ = new SampleGridModel(collector_, this);
  folder_ = new QLabel(this);
  folder_->setWordWrap(true);
  open_ = new QPushButton(this);
  open_->setObjectName(QStringLiteral("open_sample_set"));  // found by the tests
  hint_ = new QLabel(this);
  hint_->setWordWrap(true);
  counts_ = new QLabel(this);
  last_title_ = new QLabel(this);
  last_title_->setWordWrap(true);
  // The ten in two rows of five, so the panel fits a narrow dock.
  auto* strip = new QGridLayout;
  for (size_t i = 0; i < last_.size(); ++i) {
    QLabel*& l = last_[i];
    l = new QLabel(this);
    l->setFixedSize(SampleGridModel::kThumbPx, SampleGridModel::kThumbPx);
    l->setFrameShape(QFrame::StyledPanel);
    l->setAlignment(Qt::AlignCenter);
    strip->addWidget(l, static_cast<int>(i / 5), static_cast<int>(i % 5));
  }
  strip->setColumnStretch(5, 1);
  filter_ = new QComboBox(this);
  for (int i = 0; i < 4; ++i) filter_->addItem(QString());
  grid_ = new QListView(this);
  grid_->setModel(grid_model_);
  grid_->setViewMode(QListView::IconMode);
  grid_->setIconSize(QSize(SampleGridModel::kThumbPx, SampleGridModel::kThumbPx));
  grid_->setGridSize(QSize(SampleGridModel::kThumbPx + 14, SampleGridModel::kThumbPx + 22));
  grid_->setResizeMode(QListView::Adjust);
  grid_->setMovement(QListView::Static);
  grid_->setUniformItemSizes(true);
  grid_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  grid_->setMinimumHeight(180);
  delete_ = new QPushButton(this);
  delete_->setShortcut(QKeySequence::Delete);
  relabel_ = new QPushButton(this);
  negatives_ = new QPushButton(this);
  weak_label_ = new QLabel(this);
  weak_ = new QSpinBox(this);
  weak_->setRange(1, 200);
  weak_->setValue(calibration::CascadeTrainingOptions{}.weak_classifiers);
  train_ = new QPushButton(this);
  cancel_ = new QPushButton(this);
  cancel_->setEnabled(false);
  save_model_ = new QPushButton(this);
  save_model_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  result_ = new QLabel(this);
  result_->setWordWrap(true);
  scores_ = new QLabel(this);
  scores_->setWordWrap(true);
  stages_ = new plots::LinePlot({}, {}, this);
  stages_->setMinimumHeight(150);

  auto* content = new QWidget;
  auto* l = new QVBoxLayout(content);
  auto* top = new QHBoxLayout;
  top->addWidget(folder_, 1);
  top->addWidget(open_);
  l->addLayout(top);
  l->addWidget(hint_);
  l->addWidget(counts_);
  l->addWidget(last_title_);
  l->addLayout(strip);
  auto* browse = new QHBoxLayout;
  browse->addWidget(filter_, 1);
  browse->addWidget(delete_);
  browse->addWidget(relabel_);
  l->addLayout(browse);
  l->addWidget(grid_, 2);
  l->addWidget(negatives_);
  auto* weak_row = new QHBoxLayout;
  weak_row->addWidget(weak_label_);
  weak_row->addWidget(weak_);
  weak_row->addStretch(1);
  l->addLayout(weak_row);
  auto* train_row = new QHBoxLayout;
  train_row->addWidget(train_);
  train_row->addWidget(cancel_);
  train_row->addStretch(1);
  train_row->addWidget(save_model_);
  l->addLayout(train_row);
  l->addWidget(progress_);
  l->addWidget(result_);
  l->addWidget(stages_, 1);
  l->addWidget(scores_);
  SetScrollingContent(content);

  n_key_ = new QShortcut(QKeySequence(Qt::Key_N), this->window());
  n_key_->setContext(Qt::ApplicationShortcut);
  n_key_->setEnabled(false);
  connect(n_key_, &QShortcut::activated, this, &SamplesPanel::AllOtherCandidatesAreNegatives);
  connect(negatives_, &QPushButton::clicked, this, &SamplesPanel::AllOtherCandidatesAreNegatives);
  connect(open_, &QPushButton::clicked, this, [this] {
    const QString start = collector_->has_set() ? collector_->folder() : QDir::homePath();
    const QString dir = widgets::ChooseDirectory(this, tr("Open or create a sample set (an empty folder makes a new one)"), start);
    if (!dir.isEmpty()) {
      const QString why = OpenSet(dir);
      if (!why.isEmpty()) emit Message(why, true);
    }
  });
  connect(filter_, &QComboBox::currentIndexChanged, this, [this](int i) { grid_model_->SetFilter(static_cast<SampleGridModel::Filter>(i)); });
  connect(delete_, &QPushButton::clicked, this, [this] {
    std::vector<int> ids;
    for (const QModelIndex& i : grid_->selectionModel()->selectedIndexes()) ids.push_back(grid_model_->IdAt(i.row()));
    if (const QString why = collector_->Delete(ids); !why.isEmpty()) emit Message(why, true);
  });
  connect(relabel_, &QPushButton::clicked, this, [this] {
    const int id = grid_model_->IdAt(grid_->currentIndex().row());
    const calibration::SampleEntry* e = collector_->set() ? collector_->set()->Find(id) : nullptr;
    if (!e) return;
    const int target = e->augmented ? e->parent : id;  // augmented ones follow their original
    const calibration::SampleEntry* t = collector_->set()->Find(target);
    if (!t) return;
    const auto label = t->label == calibration::SampleLabel::kPositive ? calibration::SampleLabel::kNegative : calibration::SampleLabel::kPositive;
    if (const QString why = collector_->Relabel(target, label); !why.isEmpty()) emit Message(why, true);
  });
  connect(train_, &QPushButton::clicked, this, &SamplesPanel::Train);
  connect(cancel_, &QPushButton::clicked, collector_, &SampleCollector::CancelTraining);
  connect(save_model_, &QPushButton::clicked, this, [this] {
    const auto& t = collector_->last_training();
    if (!t || !t->model) return;
    const QString f = widgets::ChooseFileToSave(this, tr("Save the ball model"), QStringLiteral("ball_cascade.yaml"), tr("Ball models (*.yaml)"));
    if (f.isEmpty()) return;
    if (vision::Status s = vision::WriteBallModel(f.toStdString(), *t->model); !s) emit Message(QString::fromStdString(s.error()), true);
    else emit Message(tr("Ball model saved to %1").arg(f), false);
  });
  connect(collector_, &SampleCollector::Changed, this, &SamplesPanel::OnChanged);
  connect(collector_, &SampleCollector::Error, this, [this](const QString& why) { emit Message(why, true); });
  connect(collector_, &SampleCollector::TrainingProgress, this, [this](double f, const QString& m) {
    progress_->setValue(static_cast<int>(std::lround(1000 * f)));
    progress_->setFormat(m);
  });
  connect(collector_, &SampleCollector::TrainingFinished, this, &SamplesPanel::OnTrained);
  connect(collector_, &SampleCollector::ScoringProgress, this, [this](double fraction) {
    scores_->setText(tr("Scoring the new and the previous model on this recording: %1 % done...").arg(std::lround(100 * fraction)));
  });
  connect(collector_, &SampleCollector::ScoresReady, this, [this] {
    const auto& s = collector_->last_scores();
    if (!s) return;
    if (!s->error.isEmpty()) {
      scores_->setText(tr("Could not score the models on this recording: %1").arg(s->error));
      return;
    }
    auto line = [](const calibration::BallModelScore& b) {
      return tr("balls %1 of %2 found (%3 %), %4 false positives; robots' false positives %5")
          .arg(b.ball.found)
          .arg(b.ball.instances)
          .arg(100 * b.ball.SuccessRate(), 0, 'f', 1)
          .arg(b.ball.false_positives)
          .arg(b.robots.false_positives);
    };
    scores_->setText(tr("On this recording (%1 frames):\nnew model: %2\nprevious model: %3").arg(s->next->frames).arg(line(*s->next), line(*s->previous)));
  });
  bench_.display->SetOverlayProvider(QString::fromLatin1(kOverlayOwner), {});
  // The set of the last session, when it is still there (never created anew unasked).
  const QString last = QSettings().value("samples/folder").toString();
  if (!last.isEmpty() && QFileInfo::exists(last + "/" + calibration::SampleSet::kIndexFile)) OpenSet(last);
  Retranslate();
  OnChanged();
}

void SamplesPanel::Retranslate() {
  open_->setText(tr("Open or new set..."));
  hint_->setText(tr("Drag a box around a ball: a positive (it becomes ten). Click a ball candidate (the circles): a positive; "
                    "Shift+click: a negative. N: every other candidate in this frame is a negative."));
  last_title_->setText(tr("The last positive and its nine rotated and mirrored versions:"));
  const QString filters[] = {tr("All samples"), tr("Balls (with augmented)"), tr("Balls (originals)"), tr("Not balls")};
  for (int i = 0; i < 4; ++i) filter_->setItemText(i, filters[i]);
  delete_->setText(tr("Delete"));
  delete_->setToolTip(tr("Delete the selected samples (an original takes its augmented versions with it)"));
  relabel_->setText(tr("Relabel"));
  relabel_->setToolTip(tr("Turn the selected sample (or its original) from ball into not-ball or back"));
  negatives_->setText(tr("All other candidates in this frame are negatives (N)"));
  weak_label_->setText(tr("Weak classifiers:"));
  weak_->setToolTip(tr("Decision stumps over all cascade stages (the paper: 20)"));
  train_->setText(tr("Train"));
  cancel_->setText(tr("Cancel"));
  save_model_->setText(tr("Save model..."));
  stages_->SetAxisTitles(tr("stage"), tr("rate"));
  UpdateCounts();
}

QString SamplesPanel::OpenSet(const QString& folder) {
  const QString why = collector_->Open(folder);
  if (why.isEmpty()) QSettings().setValue("samples/folder", folder);
  return why;
}

void SamplesPanel::SetActive(bool active) {
  active_ = active;
  n_key_->setEnabled(active);
  if (!active) {
    bench_.display->SetOverlayProvider(QString::fromLatin1(kOverlayOwner), {});
    return;
  }
  // The candidates drawn while the panel is raised: accepted balls solid, rejected ones grey.
  bench_.display->SetOverlayProvider(QString::fromLatin1(kOverlayOwner), [](const LiveFrame& f) {
    std::vector<vision::OverlayShape> shapes;
    for (const auto& c : f.detections.ball_candidates) {
      vision::OverlayShape s;
      s.kind = vision::OverlayShape::Kind::kCircle;
      s.layer = vision::OverlayLayer::kBall;
      s.points = {c.center_px};
      s.radius_px = std::max(2.0, c.radius_px);
      s.bgr = c.verdict == vision::BallVerdict::kBall ? kCandidateColour : kRejectedColour;
      s.thickness = 1;
      shapes.push_back(s);
    }
    return shapes;
  });
}

calibration::SampleOrigin SamplesPanel::Origin() const {
  calibration::SampleOrigin o;
  const auto f = bench_.live->current();
  if (!f) return o;
  o.source = (bench_.live->input().isEmpty() ? std::string() : bench_.live->input().toStdString() + "/") + f->frame.name;
  o.frame = f->frame.index;
  return o;
}

void SamplesPanel::ImageClicked(QPointF view_px, Qt::KeyboardModifiers modifiers) {
  const auto f = bench_.live->current();
  const auto px = bench_.display->ToFramePixel(view_px);
  if (!f || !px) return;
  const int i = CandidateAt(f->detections, *px);
  if (i < 0) {
    emit Message(tr("No ball candidate here: drag a box around the ball to add it."), false);
    return;
  }
  const cv::Rect box = BoxOf(f->detections.ball_candidates[static_cast<size_t>(i)]);
  const QString why = modifiers & Qt::ShiftModifier ? collector_->AddNegatives(f->frame.bgr, {box}, Origin())
                                                    : collector_->AddPositive(f->frame.bgr, box, Origin());
  if (!why.isEmpty()) emit Message(why, true);
}

void SamplesPanel::ImageRectangle(QRectF view_px, Qt::KeyboardModifiers modifiers) {
  const auto f = bench_.live->current();
  const auto a = bench_.display->ToFramePixel(view_px.topLeft());
  const auto b = bench_.display->ToFramePixel(view_px.bottomRight());
  if (!f || !a || !b) return;
  // A ball's box is square: the dragged rectangle's centre, the mean of its sides.
  const Eigen::Vector2d c = 0.5 * (*a + *b);
  const double side = std::max(4.0, 0.5 * (std::abs(b->x() - a->x()) + std::abs(b->y() - a->y())));
  const cv::Rect box(static_cast<int>(std::lround(c.x() - side / 2)), static_cast<int>(std::lround(c.y() - side / 2)),
                     static_cast<int>(std::lround(side)), static_cast<int>(std::lround(side)));
  const QString why = modifiers & Qt::ShiftModifier ? collector_->AddNegatives(f->frame.bgr, {box}, Origin())
                                                    : collector_->AddPositive(f->frame.bgr, box, Origin());
  if (!why.isEmpty()) emit Message(why, true);
}

void SamplesPanel::AllOtherCandidatesAreNegatives() {
  const auto f = bench_.live->current();
  if (!f || !collector_->set()) return;
  // Every candidate of this frame that is not already a sample of it.
  std::vector<cv::Rect> boxes;
  for (const auto& c : f->detections.ball_candidates) {
    const cv::Rect box = BoxOf(c);
    bool taken = false;
    for (const auto& e : collector_->set()->entries())
      if (!e.augmented && e.origin.frame == f->frame.index && (e.box & box).area() > 0.5 * box.area()) taken = true;
    if (!taken) boxes.push_back(box);
  }
  if (const QString why = collector_->AddNegatives(f->frame.bgr, boxes, Origin()); !why.isEmpty()) emit Message(why, true);
  else emit Message(tr("%1 candidates added as negatives").arg(boxes.size()), false);
}

void SamplesPanel::UpdateCounts() {
  const calibration::SampleSet* set = collector_->set();
  folder_->setText(set ? tr("Sample set: %1").arg(collector_->folder()) : tr("No sample set open: open a folder (an empty one starts a new set)."));
  if (!set) {
    counts_->clear();
    return;
  }
  counts_->setText(tr("%1 balls (%2 originals, %3 augmented), %4 not balls")
                       .arg(set->Count(calibration::SampleLabel::kPositive))
                       .arg(set->Count(calibration::SampleLabel::kPositive, false))
                       .arg(set->Count(calibration::SampleLabel::kPositive) - set->Count(calibration::SampleLabel::kPositive, false))
                       .arg(set->Count(calibration::SampleLabel::kNegative)));
}

void SamplesPanel::OnChanged() {
  grid_model_->Refresh();
  UpdateCounts();
  // The last positive's ten.
  const std::vector<int>& ten = collector_->last_positive();
  for (size_t i = 0; i < last_.size(); ++i) {
    const int id = i < ten.size() ? ten[i] : -1;
    const bool present = id >= 0 && collector_->set() && collector_->set()->Find(id);
    last_[i]->setPixmap(present ? grid_model_->Thumbnail(id) : QPixmap());
  }
  const bool idle = !collector_->training();
  train_->setEnabled(idle && collector_->has_set());
}

void SamplesPanel::Train() {
  calibration::BallTrainingOptions o;
  o.cascade.weak_classifiers = weak_->value();
  if (!collector_->StartTraining(o)) return;
  train_->setEnabled(false);
  cancel_->setEnabled(true);
  progress_->setValue(0);
  result_->setText(tr("Training..."));
}

void SamplesPanel::OnTrained() {
  train_->setEnabled(collector_->has_set());
  cancel_->setEnabled(false);
  const auto& t = collector_->last_training();
  if (!t) return;
  using S = calibration::BallTrainingResult::Status;
  if (t->status == S::kCancelled) {
    result_->setText(tr("Training cancelled; the pipeline keeps its model."));
    return;
  }
  if (t->status == S::kFailed) {
    result_->setText(tr("Training failed: %1").arg(QString::fromStdString(t->message)));
    return;
  }
  progress_->setValue(1000);
  result_->setText(tr("Trained in %1 s on %2 balls and %3 not balls, %4 stages. Held out: %5 % of the balls found, %6 % of the rest "
                      "taken for balls.")
                       .arg(t->seconds, 0, 'f', 1)
                       .arg(t->positives)
                       .arg(t->negatives)
                       .arg(t->stages.size())
                       .arg(100 * t->test_tpr, 0, 'f', 1)
                       .arg(100 * t->test_fpr, 0, 'f', 1));
  stages_->SetSeries({tr("hit rate"), tr("false-alarm rate")});
  std::vector<QPointF> hit, fa;
  for (size_t i = 0; i < t->stages.size(); ++i) {
    hit.emplace_back(static_cast<double>(i + 1), t->stages[i].hit_rate);
    fa.emplace_back(static_cast<double>(i + 1), t->stages[i].false_alarm_rate);
  }
  stages_->Replace(0, hit);
  stages_->Replace(1, fa);
  stages_->SetRanges(0.5, static_cast<double>(std::max<size_t>(t->stages.size(), 1)) + 0.5, 0, 1.05);
  save_model_->setEnabled(true);
  // The running pipeline uses the new model from the next frame on (one undo step of the config).
  vision::PipelineConfig next = bench_.config->config();
  previous_model_ = next.ball_model;
  if (!previous_model_) {
    auto shipped = vision::DefaultBallModel();
    if (shipped) previous_model_ = shipped.value();
  }
  next.ball_model = t->model;
  bench_.config->Replace(next, tr("ball model trained"));
  // On a rendered recording, the new model's figures beside the previous one's.
  const QString input = bench_.live->input();
  if (bench_.live->kind() == vision::InputKind::kRecording && std::filesystem::exists(std::filesystem::path(input.toStdString()) / "ground_truth.jsonl"))
    collector_->StartScoring(input, bench_.config->config(), previous_model_, t->model);
  else
    scores_->setText(tr("Open a rendered recording to see the new model's hit and false-alarm rates beside the previous one's."));
}

}  // namespace sv::widgets
