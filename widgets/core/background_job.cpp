#include "widgets/core/background_job.h"

#include <QDateTime>
#include <QPointer>
#include <exception>

#include "widgets/core/queued_call.h"

namespace sv::widgets {

BackgroundJob::BackgroundJob(QObject* parent)
    : QObject(parent), slot_(std::make_shared<Slot>()), cancel_(std::make_shared<std::atomic<bool>>(false)) {}

BackgroundJob::~BackgroundJob() {
  cancel_->store(true);
  if (thread_.joinable()) thread_.join();
}

bool BackgroundJob::Start(Work work) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();  // the last one has returned (Finished came), so this is immediate
  slot_ = std::make_shared<Slot>();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  failure_.clear();
  running_ = true;
  const uint64_t generation = ++generation_;
  std::shared_ptr<Slot> slot = slot_;
  std::shared_ptr<std::atomic<bool>> cancel = cancel_;
  QPointer<BackgroundJob> self(this);
  thread_ = std::thread([this, self, slot, cancel, generation, work = std::move(work)] {
    // Tells the UI thread there is news, at most every kNotifyMs (or at once when forced).
    auto notify = [this, self, slot](bool force) {
      const qint64 now = QDateTime::currentMSecsSinceEpoch();
      if (!force && now - slot->last_notify_ms.load() < kNotifyMs) return;
      if (slot->notify_pending.exchange(true) && !force) return;
      slot->last_notify_ms.store(now);
      PostQueued(this, [self, slot] {
        slot->notify_pending.store(false);
        if (self) emit self->Progress();
      });
    };
    calibration::JobCallbacks callbacks;
    callbacks.progress = [slot, notify](double fraction, const std::string& stage) {
      {
        std::lock_guard<std::mutex> lock(slot->mutex);
        slot->fraction = fraction;
        slot->stage = stage;
      }
      notify(false);
    };
    callbacks.cancel = [cancel] { return cancel->load(); };
    const calibration::KinematicIterationCallback on_iteration = [slot, notify](int iteration, double rms_px) {
      {
        std::lock_guard<std::mutex> lock(slot->mutex);
        slot->iterations.emplace_back(iteration, rms_px);
      }
      notify(false);
    };
    QString failure;
    try {
      work(callbacks, on_iteration);
    } catch (const std::exception& e) {
      failure = QString::fromStdString(e.what());
    }
    notify(true);
    // Queued to the UI thread; `this` is alive there (the destructor joins before it goes).
    PostQueued(this, [this, generation, failure] { OnWorkerDone(generation, failure); });
  });
  return true;
}

void BackgroundJob::OnWorkerDone(uint64_t generation, QString failure) {
  if (generation != generation_) return;
  if (thread_.joinable()) thread_.join();
  running_ = false;
  failure_ = std::move(failure);
  emit Finished();
}

void BackgroundJob::Cancel() { cancel_->store(true); }

double BackgroundJob::fraction() const {
  std::lock_guard<std::mutex> lock(slot_->mutex);
  return slot_->fraction;
}

QString BackgroundJob::stage() const {
  std::lock_guard<std::mutex> lock(slot_->mutex);
  return QString::fromStdString(slot_->stage);
}

std::vector<QPointF> BackgroundJob::TakeIterations() {
  std::vector<QPointF> out;
  std::lock_guard<std::mutex> lock(slot_->mutex);
  out.swap(slot_->iterations);
  return out;
}

}  // namespace sv::widgets
