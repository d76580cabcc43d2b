#include "widgets/live/transport_bar.h"

#include <QDateTime>
#include <QDir>
#include <QEvent>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QStyle>

#include "widgets/live/live_controller.h"
#include "widgets/core/file_dialogs.h"

namespace sv::widgets {
namespace {

constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 0.0};  // 0: as fast as possible

}  // namespace

TransportBar::TransportBar(LiveController* live, QWidget* parent) : QWidget(parent), live_(live) {
  play_ = new QToolButton(this);
  back_ = new QToolButton(this);
  forward_ = new QToolButton(this);
  back_->setIcon(style()->standardIcon(QStyle::SP_MediaSeekBackward));
  forward_->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setEnabled(false);
  position_ = new QLabel(this);
  position_->setMinimumWidth(160);
  speed_label_ = new QLabel(this);
  speed_ = new QComboBox(this);
  for (double s : kSpeeds) speed_->addItem(s > 0 ? QStringLiteral("%1×").arg(s) : QString(), s);
  speed_->setCurrentIndex(2);
  loop_ = new QCheckBox(this);
  loop_->setChecked(live_->loop());
  record_ = new QToolButton(this);
  record_->setCheckable(true);
  record_->setVisible(false);
  connection_ = new QLabel(this);

  auto* l = new QHBoxLayout(this);
  l->setContentsMargins(4, 2, 4, 2);
  l->addWidget(back_);
  l->addWidget(play_);
  l->addWidget(forward_);
  l->addWidget(slider_, 1);
  l->addWidget(position_);
  l->addWidget(speed_label_);
  l->addWidget(speed_);
  l->addWidget(loop_);
  l->addWidget(record_);
  l->addWidget(connection_);

  connect(play_, &QToolButton::clicked, live_, &LiveController::TogglePlay);
  connect(back_, &QToolButton::clicked, live_, [this] { live_->Step(-1); });
  connect(forward_, &QToolButton::clicked, live_, [this] { live_->Step(1); });
  connect(slider_, &QSlider::valueChanged, live_, [this](int v) { live_->Seek(v); });
  connect(speed_, &QComboBox::currentIndexChanged, live_, [this](int i) { live_->SetSpeed(speed_->itemData(i).toDouble()); });
  connect(loop_, &QCheckBox::toggled, live_, &LiveController::SetLoop);
  connect(record_, &QToolButton::clicked, this, [this] { ToggleRecording(); });
  connect(live_, &LiveController::InputChanged, this, &TransportBar::OnInputChanged);
  connect(live_, &LiveController::FrameChanged, this, &TransportBar::OnFrame);
  connect(live_, &LiveController::StatusChanged, this, &TransportBar::OnStatus);
  Retranslate();
  OnInputChanged();
}

void TransportBar::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void TransportBar::Retranslate() {
  play_->setToolTip(tr("Play / pause (Space)"));
  back_->setToolTip(tr("One frame back (Left)"));
  forward_->setToolTip(tr("One frame forward (Right)"));
  slider_->setToolTip(tr("Seek"));
  speed_label_->setText(tr("Speed:"));
  speed_->setItemText(speed_->count() - 1, tr("max"));
  speed_->setToolTip(tr("Playback speed of files (max: as fast as the pipeline runs)"));
  loop_->setText(tr("Loop"));
  record_->setText(live_->status().recording ? tr("Stop recording") : tr("Record"));
  record_->setToolTip(tr("Record what the camera sees into a recording folder (frames with time stamps and poses)"));
  OnFrame();
  OnStatus();
}

void TransportBar::OnInputChanged() {
  const bool seekable = live_->seekable();
  const bool camera = live_->kind() == vision::InputKind::kCamera;
  QSignalBlocker block(slider_);
  slider_->setEnabled(seekable);
  slider_->setRange(0, seekable ? static_cast<int>(*live_->frame_count() - 1) : 0);
  slider_->setValue(0);
  back_->setEnabled(seekable);
  loop_->setEnabled(!camera);
  speed_->setEnabled(!camera);
  record_->setVisible(camera);
  connection_->setVisible(camera);
  OnFrame();
  OnStatus();
}

void TransportBar::OnFrame() {
  const auto f = live_->current();
  if (!f) {
    position_->setText(live_->has_input() ? tr("waiting for a frame") : tr("no input"));
    return;
  }
  const QString time = QString::number(f->frame.stamp_s, 'f', 2);
  if (f->frame_count) {
    position_->setText(tr("frame %1 / %2  ·  %3 s").arg(f->frame.index + 1).arg(*f->frame_count).arg(time));
    if (!slider_->isSliderDown()) {  // never fight the user's drag
      QSignalBlocker block(slider_);
      slider_->setValue(static_cast<int>(f->frame.index));
    }
  } else {
    position_->setText(tr("frame %1  ·  %2 s").arg(f->frame.index + 1).arg(time));
  }
}

void TransportBar::OnStatus() {
  const LiveStatus& s = live_->status();
  play_->setIcon(style()->standardIcon(s.playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  {
    QSignalBlocker block(record_);
    record_->setChecked(s.recording);
  }
  record_->setText(s.recording ? tr("Stop recording (%1 frames)").arg(s.recorded_frames) : tr("Record"));
  using C = LiveStatus::Connection;
  const QString device = QString::fromStdString(live_->description().toStdString());
  switch (s.connection) {
    case C::kFile: connection_->clear(); break;
    case C::kConnecting: connection_->setText(tr("● connecting to %1").arg(device)); connection_->setStyleSheet("color: #b07000"); break;
    case C::kConnected: connection_->setText(tr("● connected: %1").arg(device)); connection_->setStyleSheet("color: #107010"); break;
    case C::kReconnecting: connection_->setText(tr("● reconnecting to %1").arg(device)); connection_->setStyleSheet("color: #b07000"); break;
    case C::kFailed: connection_->setText(tr("● failed: %1").arg(device)); connection_->setStyleSheet("color: #b00020"); break;
  }
  connection_->setToolTip(QString::fromStdString(s.message));
}

void TransportBar::ToggleRecording(const QString& folder) {
  if (live_->status().recording) {
    live_->StopRecording();
    return;
  }
  QString dir = folder;
  if (dir.isEmpty()) {
    const QString suggested = QDir::home().filePath(QStringLiteral("recording-%1").arg(QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss")));
    dir = widgets::ChooseFileToSave(this, tr("Record into a new folder"), suggested, {});
  }
  if (dir.isEmpty()) {
    QSignalBlocker block(record_);
    record_->setChecked(false);
    return;
  }
  live_->StartRecording(dir);
}

}  // namespace sv::widgets
