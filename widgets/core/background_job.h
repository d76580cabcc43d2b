#pragma once
// BackgroundJob: runs one long calculation (a solve, a calibration, a training) on a worker
// thread so the UI thread never waits for it (DESIGN.md, convention 8). The work gets JobCallbacks
// (progress, cancel) and an iteration callback; what they report goes into a mutex-guarded slot and
// the UI thread is told by a queued call, at most every kNotifyMs, that there is news (Progress).
// The work's result is the work's own business: it writes it into state it shares with whoever
// started it (a shared_ptr), read after Finished. Cancel() is a flag the work polls. Destroying
// the job cancels it and waits for the worker (the solvers poll often, so that is short).
#include <QObject>
#include <QPointF>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "calibration/job_callbacks.h"
#include "calibration/kinematic_calibration.h"

namespace sv::widgets {

class BackgroundJob : public QObject {
  Q_OBJECT

 public:
  using Work = std::function<void(const calibration::JobCallbacks& callbacks,
                                  const calibration::KinematicIterationCallback& on_iteration)>;
  static constexpr int kNotifyMs = 30;

  explicit BackgroundJob(QObject* parent = nullptr);
  ~BackgroundJob() override;

  // Starts the work on a new worker thread; false (and nothing started) while one is running.
  bool Start(Work work);
  void Cancel();
  bool running() const { return running_; }
  bool cancel_requested() const { return cancel_->load(); }

  // What the work reported so far (UI thread): the last progress, and the (iteration, RMS px)
  // points reported since the last call.
  double fraction() const;
  QString stage() const;
  std::vector<QPointF> TakeIterations();

 signals:
  void Progress();  // news in the slot (throttled)
  void Finished();  // the work returned (or threw: then failure() says why)

 public:
  // A contract violation thrown by the work (the GUI job runner catches, DESIGN.md convention 2).
  const QString& failure() const { return failure_; }

 private:
  struct Slot {
    std::mutex mutex;
    double fraction = 0.0;
    std::string stage;
    std::vector<QPointF> iterations;
    std::atomic<bool> notify_pending{false};
    std::atomic<qint64> last_notify_ms{0};
  };
  void Notify(bool force);
  void OnWorkerDone(uint64_t generation, QString failure);

  std::shared_ptr<Slot> slot_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::thread thread_;
  bool running_ = false;
  uint64_t generation_ = 0;
  QString failure_;
};

}  // namespace sv::widgets
