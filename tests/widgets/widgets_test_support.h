#pragma once
// Shared by the GUI tests: the QApplication they run in (offscreen), rendered recordings made once
// per test run, waiting on the event loop, a probe of the UI thread's longest stall, and an answerer
// of message boxes.
#include <QElapsedTimer>
#include <QMessageBox>
#include <QObject>
#include <QString>
#include <QPoint>
#include <QTimer>
#include <filesystem>
#include <functional>

class QWidget;

namespace sv::test {

// A small rendered recording (8 frames, seed 3, normal light), made on first use.
const std::filesystem::path& SmallRecording();
// The demo recording as the GUI renders it (40 frames, seed 1, the four lightings).
const std::filesystem::path& DemoRecording();

// Processes events until `done` holds or `timeout_ms` passes; returns whether it held.
bool WaitFor(const std::function<bool()>& done, int timeout_ms = 10000);

// A mouse click as a user makes one: the press and the release are separate events with the event
// loop running after each (10 ms after the press, 20 ms after the release: a person's clicks are
// a hundred milliseconds or more apart), so the repaints they cause come in their own turns of
// the loop, as the window system's update timer brings them. QTest::mouseClick delivers both at
// once without the loop, and a test's clicks in a row would pile their work into one stall.
void UserClick(QWidget* widget, QPoint pos, Qt::MouseButton button = Qt::LeftButton, Qt::KeyboardModifiers modifiers = {});

// EXPECT_LE for a stall of the UI thread against the GUI's limit. Asserted in the normal build only:
// a sanitizer build runs several times slower (TSan, ASan), so its timings say nothing about the
// tool; there the workflow still runs, for the sanitizers to watch, and the limit is not applied.
#ifdef SV_SANITIZER_BUILD
#define SV_EXPECT_STALL_LE(ms, limit) \
  if (true) {                         \
  } else                              \
    EXPECT_LE(ms, limit)
#define SV_EXPECT_STALL_LT(ms, limit) \
  if (true) {                         \
  } else                              \
    EXPECT_LT(ms, limit)
#else
#define SV_EXPECT_STALL_LE(ms, limit) EXPECT_LE(ms, limit)
#define SV_EXPECT_STALL_LT(ms, limit) EXPECT_LT(ms, limit)
#endif

// Measures the longest time the UI thread went without running a 2 ms timer: its stalls.
class StallProbe : public QObject {
 public:
  StallProbe();
  void Start();
  void Stop();
  double longest_ms() const { return longest_ms_; }
  int ticks() const { return ticks_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ns_ = 0;
  double longest_ms_ = 0;
  int ticks_ = 0;
};

// While it lives, answers every message box that comes up (modal, so the test's own code cannot)
// by pressing `button`, and keeps the text of the last one.
class MessageBoxAnswerer : public QObject {
 public:
  explicit MessageBoxAnswerer(QMessageBox::StandardButton button = QMessageBox::Ok);
  const QString& last_text() const { return last_text_; }
  int answered() const { return answered_; }

 private:
  QTimer timer_;
  QMessageBox::StandardButton button_;
  QString last_text_;
  int answered_ = 0;
};

}  // namespace sv::test
