#include "widgets/panels/samples/sample_collector.h"

#include <QUndoCommand>
#include <functional>
#include <utility>

#include "widgets/core/error_text.h"

namespace sv::widgets {

// One change of the set as an undo step: `redo_first` does it the first time (and says which
// samples it made or removed), then undo and redo move samples out and back with Delete/Restore,
// so ids and crops come back as they were.
class SampleCommand : public QUndoCommand {
 public:
  using Remove = std::function<vision::Result<calibration::RemovedSamples>(calibration::SampleSet&)>;
  SampleCommand(SampleCollector* owner, const QString& text) : QUndoCommand(text), owner_(owner) {}

  // An addition: redo restores `removed` after the first time; undo deletes `ids`.
  void SetAdded(std::vector<int> ids) { added_ = std::move(ids); }
  // A deletion: what Delete took away; undo restores it, redo deletes the same ids again.
  void SetRemoved(calibration::RemovedSamples removed) {
    for (const auto& e : removed.entries) deleted_ids_.push_back(e.id);
    removed_ = std::move(removed);
  }
  void SetRelabel(int id, calibration::SampleLabel from, calibration::SampleLabel to) {
    relabel_id_ = id;
    from_ = from;
    to_ = to;
  }

  void undo() override { Run(false); }
  void redo() override {
    if (first_) {  // already done by the collector before pushing
      first_ = false;
      return;
    }
    Run(true);
  }

 private:
  void Run(bool forward) {
    calibration::SampleSet* set = owner_->set_ ? &*owner_->set_ : nullptr;
    if (!set) return;
    vision::Status status = vision::Ok();
    if (relabel_id_ >= 0) {
      auto r = set->Relabel(relabel_id_, forward ? to_ : from_);
      if (!r) status = r.failure();
    } else if (!added_.empty()) {
      if (forward) {
        status = set->Restore(removed_);
      } else {
        auto r = set->Delete(added_);
        if (r) removed_ = std::move(r).value();
        else status = r.failure();
      }
    } else if (!deleted_ids_.empty()) {
      if (forward) {
        auto r = set->Delete(deleted_ids_);
        if (r) removed_ = std::move(r).value();
        else status = r.failure();
      } else {
        status = set->Restore(removed_);
      }
    }
    if (!status) {
      setObsolete(true);
      emit owner_->Error(ErrorText(status));
    }
    emit owner_->Changed();
  }

  SampleCollector* owner_;
  bool first_ = true;
  std::vector<int> added_, deleted_ids_;
  calibration::RemovedSamples removed_;
  int relabel_id_ = -1;
  calibration::SampleLabel from_ = calibration::SampleLabel::kPositive, to_ = calibration::SampleLabel::kPositive;
};

SampleCollector::SampleCollector(QObject* parent) : QObject(parent) {
  connect(&job_, &BackgroundJob::Progress, this, [this] {
    if (running_ == Job::kTraining) emit TrainingProgress(job_.fraction(), job_.stage());
    if (running_ == Job::kScoring) emit ScoringProgress(job_.fraction());
  });
  connect(&job_, &BackgroundJob::Finished, this, &SampleCollector::OnJobFinished);
}

SampleCollector::~SampleCollector() = default;  // job_'s destructor cancels and joins

void SampleCollector::OnJobFinished() {
  const Job finished = std::exchange(running_, Job::kNone);
  if (finished == Job::kTraining) {
    last_training_ = std::move(*training_outcome_);
    if (!job_.failure().isEmpty()) {  // the training threw (a contract violation): said, not lost
      last_training_->status = calibration::BallTrainingResult::Status::kFailed;
      last_training_->message = job_.failure().toStdString();
    }
    emit TrainingFinished();
  } else if (finished == Job::kScoring) {
    last_scores_ = std::move(*scores_outcome_);
    if (!job_.failure().isEmpty()) last_scores_->error = job_.failure();
    emit ScoresReady();
  }
}

QString SampleCollector::folder() const { return set_ ? QString::fromStdString(set_->folder().string()) : QString(); }

QString SampleCollector::Open(const QString& folder) {
  if (training()) return tr("Wait for the training to finish (or cancel it) before opening another set.");
  auto s = calibration::SampleSet::OpenOrCreate(folder.toStdString());
  if (!s) return ErrorText(s);
  set_ = std::move(s).value();
  undo_.clear();
  last_positive_.clear();
  emit Changed();
  return {};
}

QString SampleCollector::AddPositive(const cv::Mat& frame, const cv::Rect& box, const calibration::SampleOrigin& origin) {
  if (!set_) return tr("Open or create a sample set first.");
  if (training()) return tr("The set cannot change while a model is trained on it.");
  auto added = set_->AddPositive(frame, box, origin);
  if (!added) return ErrorText(added);
  std::vector<int> ids;
  for (const auto& e : added.value()) ids.push_back(e.id);
  last_positive_ = ids;
  auto* cmd = new SampleCommand(this, tr("positive at %1, %2").arg(box.x + box.width / 2).arg(box.y + box.height / 2));
  cmd->SetAdded(ids);
  undo_.push(cmd);
  emit Changed();
  return {};
}

QString SampleCollector::AddNegatives(const cv::Mat& frame, const std::vector<cv::Rect>& boxes, const calibration::SampleOrigin& origin) {
  if (!set_) return tr("Open or create a sample set first.");
  if (training()) return tr("The set cannot change while a model is trained on it.");
  if (boxes.empty()) return {};
  std::vector<calibration::NewSample> news;
  for (const cv::Rect& b : boxes) news.push_back({calibration::SampleLabel::kNegative, calibration::CutSampleCrop(frame, b), b, origin});
  auto added = set_->AddMany(news);
  if (!added) return ErrorText(added);
  std::vector<int> ids;
  for (const auto& e : added.value()) ids.push_back(e.id);
  auto* cmd = new SampleCommand(this, boxes.size() == 1 ? tr("negative") : tr("%1 negatives").arg(boxes.size()));
  cmd->SetAdded(ids);
  undo_.push(cmd);
  emit Changed();
  return {};
}

QString SampleCollector::Delete(const std::vector<int>& ids) {
  if (!set_ || ids.empty()) return {};
  if (training()) return tr("The set cannot change while a model is trained on it.");
  auto removed = set_->Delete(ids);
  if (!removed) return ErrorText(removed);
  const size_t n = removed->entries.size();
  auto* cmd = new SampleCommand(this, tr("%1 samples deleted").arg(n));
  cmd->SetRemoved(std::move(removed).value());
  undo_.push(cmd);
  emit Changed();
  return {};
}

QString SampleCollector::Relabel(int id, calibration::SampleLabel label) {
  if (!set_) return {};
  if (training()) return tr("The set cannot change while a model is trained on it.");
  const calibration::SampleEntry* e = set_->Find(id);
  if (!e) return tr("sample %1: no such sample").arg(id);
  const calibration::SampleLabel from = e->label;
  if (from == label) return {};
  auto r = set_->Relabel(id, label);
  if (!r) return ErrorText(r);
  auto* cmd = new SampleCommand(this, tr("sample %1 relabelled").arg(id));
  cmd->SetRelabel(id, from, label);
  undo_.push(cmd);
  emit Changed();
  return {};
}

bool SampleCollector::StartTraining(const calibration::BallTrainingOptions& options) {
  if (!set_ || training()) return false;
  training_outcome_ = std::make_shared<calibration::BallTrainingResult>();
  // The job reads the set; the collector refuses edits until TrainingFinished.
  const calibration::SampleSet* set = &*set_;
  const bool started = job_.Start([set, options, outcome = training_outcome_](const calibration::JobCallbacks& callbacks, const auto&) {
    *outcome = calibration::TrainBallCascade(
        *set, options, [&callbacks](double fraction, const std::string& message) { callbacks.Report(fraction, message); }, callbacks.cancel);
  });
  if (started) running_ = Job::kTraining;
  return started;
}

void SampleCollector::CancelTraining() { job_.Cancel(); }

bool SampleCollector::StartScoring(const QString& recording, const vision::PipelineConfig& config,
                                   std::shared_ptr<const vision::BallModel> previous, std::shared_ptr<const vision::BallModel> next) {
  if (training()) return false;
  scores_outcome_ = std::make_shared<Scores>();
  const bool started = job_.Start([path = recording.toStdString(), config, previous, next, outcome = scores_outcome_](
                                       const calibration::JobCallbacks& callbacks, const auto&) {
    // The new model's frames are the first half of the progress, the previous model's the second.
    auto half = [&callbacks](int model) {
      calibration::JobCallbacks h = callbacks;
      h.progress = [&callbacks, model](double f, const std::string& stage) { callbacks.Report((model + f) / 2.0, stage); };
      return h;
    };
    auto n = calibration::ScoreBallModel(path, config, next, half(0));
    if (!n) {
      outcome->error = ErrorText(n);
      return;
    }
    outcome->next = n.value();
    auto p = calibration::ScoreBallModel(path, config, previous, half(1));
    if (p) outcome->previous = p.value();
    else outcome->error = ErrorText(p);
  });
  if (started) running_ = Job::kScoring;
  return started;
}

}  // namespace sv::widgets
