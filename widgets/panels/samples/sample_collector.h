#pragma once
// SampleCollector: the Samples panel's logic, testable without a window. It keeps the ball sample
// set being collected (calibration/ball/sample_set.h: every change is saved at once, atomically),
// makes each addition, deletion and relabelling one step of its own undo stack, remembers the last
// positive's ten versions (the original and its nine augmented ones), and trains the ball cascade
// on a BackgroundJob with progress and Cancel, then scores the new and the previous model on a
// rendered recording the same way, off the UI thread.
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <optional>
#include <vector>

#include "calibration/ball/ball_training.h"
#include "calibration/ball/sample_set.h"
#include "widgets/core/background_job.h"
#include "calibration/ball/ball_model_score.h"

namespace sv::widgets {

class SampleCollector : public QObject {
  Q_OBJECT

 public:
  explicit SampleCollector(QObject* parent = nullptr);
  ~SampleCollector() override;  // cancels and joins a running job

  // Opens the set in `folder`, creating it when the folder is new or empty; the reason on failure
  // (translated), the previous set kept.
  QString Open(const QString& folder);
  bool has_set() const { return set_.has_value(); }
  const calibration::SampleSet* set() const { return set_ ? &*set_ : nullptr; }
  QString folder() const;
  QUndoStack* undo_stack() { return &undo_; }

  // Each is one undo step and is on disk when it returns; the reason on failure, else empty.
  QString AddPositive(const cv::Mat& frame, const cv::Rect& box, const calibration::SampleOrigin& origin);
  QString AddNegatives(const cv::Mat& frame, const std::vector<cv::Rect>& boxes, const calibration::SampleOrigin& origin);
  QString Delete(const std::vector<int>& ids);
  QString Relabel(int id, calibration::SampleLabel label);
  // The last positive added: its id and its nine augmented versions' (empty before the first).
  const std::vector<int>& last_positive() const { return last_positive_; }

  // Training in the background on the set as it is now (the set must not change meanwhile: the
  // panel disables its edits). TrainingFinished when done, cancelled or failed.
  bool StartTraining(const calibration::BallTrainingOptions& options);
  void CancelTraining();
  bool training() const { return job_.running(); }  // training or scoring
  const std::optional<calibration::BallTrainingResult>& last_training() const { return last_training_; }

  // Scores the new and the previous model on a rendered recording in the background (the new one
  // first); ScoresReady when both are done (or either failed).
  bool StartScoring(const QString& recording, const vision::PipelineConfig& config, std::shared_ptr<const vision::BallModel> previous,
                    std::shared_ptr<const vision::BallModel> next);
  struct Scores {
    std::optional<calibration::BallModelScore> previous, next;
    QString error;
  };
  const std::optional<Scores>& last_scores() const { return last_scores_; }

  void SetError(const QString& why) { emit Error(why); }

 signals:
  void Changed();  // the set's entries changed (added, removed, relabelled, undone, redone, opened)
  void Error(QString why);
  void TrainingProgress(double fraction, QString message);
  void TrainingFinished();
  void ScoringProgress(double fraction);  // of both models' frames
  void ScoresReady();

 private:
  friend class SampleCommand;
  enum class Job { kNone, kTraining, kScoring };
  void OnJobFinished();

  std::optional<calibration::SampleSet> set_;  // declared before job_: the training reads it until job_ has joined
  QUndoStack undo_;
  std::vector<int> last_positive_;
  BackgroundJob job_;
  Job running_ = Job::kNone;
  std::shared_ptr<calibration::BallTrainingResult> training_outcome_;  // written by the job, read after Finished
  std::shared_ptr<Scores> scores_outcome_;
  std::optional<calibration::BallTrainingResult> last_training_;
  std::optional<Scores> last_scores_;
};

}  // namespace sv::widgets
