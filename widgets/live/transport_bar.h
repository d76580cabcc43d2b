#pragma once
// TransportBar: play / pause, step back and forward, a seek slider with the frame number and time,
// the playback speed and loop for files; for a live camera its connection state (connected,
// reconnecting, with the device) and recording into a recording folder. Talks to LiveController.
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QToolButton>
#include <QWidget>

namespace sv::widgets {

class LiveController;

class TransportBar : public QWidget {
  Q_OBJECT

 public:
  explicit TransportBar(LiveController* live, QWidget* parent = nullptr);
  void Retranslate();

  QSlider* slider() const { return slider_; }
  QLabel* position_label() const { return position_; }
  QLabel* connection_label() const { return connection_; }
  // Starts recording into `folder` (a new recording), or asks for one when empty.
  void ToggleRecording(const QString& folder = {});

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void OnInputChanged();
  void OnFrame();
  void OnStatus();

  LiveController* live_;
  QToolButton* play_ = nullptr;
  QToolButton* back_ = nullptr;
  QToolButton* forward_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* position_ = nullptr;
  QLabel* speed_label_ = nullptr;
  QComboBox* speed_ = nullptr;
  QCheckBox* loop_ = nullptr;
  QToolButton* record_ = nullptr;
  QLabel* connection_ = nullptr;
};

}  // namespace sv::widgets
