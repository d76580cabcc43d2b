#pragma once
// Shared by the GUI tests: the QApplication they run in (offscreen), rendered recordings made once
// per test run, waiting on the event loop, and a probe of the UI thread's longest stall.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <filesystem>
#include <functional>

namespace sv::test {

// A small rendered recording (8 frames, seed 3, normal light), made on first use.
const std::filesystem::path& SmallRecording();
// The demo recording as the GUI renders it (40 frames, seed 1, the four lightings).
const std::filesystem::path& DemoRecording();

// Processes events until `done` holds or `timeout_ms` passes; returns whether it held.
bool WaitFor(const std::function<bool()>& done, int timeout_ms = 10000);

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

}  // namespace sv::test
