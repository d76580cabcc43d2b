#include "tests/widgets/widgets_test_support.h"

#include <QAbstractButton>
#include <QApplication>
#include <QTest>
#include <cstdlib>
#include <gtest/gtest.h>
#include <random>

#include "vision/synth/synth_recording.h"

namespace sv::test {
namespace {

// The rendered recordings live for the whole test run and are removed at its end.
class Recordings {
 public:
  ~Recordings() {
    std::error_code ec;
    if (!root_.empty()) std::filesystem::remove_all(root_, ec);
  }
  const std::filesystem::path& Get(const std::string& name, int frames, uint64_t seed, bool all_lightings) {
    if (root_.empty()) {
      std::random_device rd;
      root_ = std::filesystem::temp_directory_path() / ("sv-widgets-tests-" + std::to_string(rd()));
      std::filesystem::create_directories(root_);
    }
    auto& path = made_[name];
    if (path.empty()) {
      path = root_ / name;
      vision::SynthOptions o;
      o.out = path;
      o.frames = frames;
      o.seed = seed;
      if (!all_lightings) o.lightings = {vision::Lighting::kNormal};
      auto r = vision::WriteSynthRecording(o);
      if (!r) ADD_FAILURE() << "cannot render the test recording: " << r.error();
    }
    return path;
  }

 private:
  std::filesystem::path root_;
  std::map<std::string, std::filesystem::path> made_;
};

Recordings& TheRecordings() {
  static Recordings r;
  return r;
}

}  // namespace

const std::filesystem::path& SmallRecording() { return TheRecordings().Get("small", 8, 3, false); }
const std::filesystem::path& DemoRecording() { return TheRecordings().Get("demo", 40, 1, true); }

// An event loop that checks `done` every millisecond, as the application's own loop runs: no sleeps
// between event batches (QTest::qWaitFor sleeps 10 ms between them, which a stall probe would
// count as the UI thread's).
bool WaitFor(const std::function<bool()>& done, int timeout_ms) {
  if (done()) return true;
  QEventLoop loop;
  QTimer poll;
  poll.setInterval(1);
  QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
    if (done()) loop.quit();
  });
  QTimer::singleShot(timeout_ms, &loop, &QEventLoop::quit);
  poll.start();
  loop.exec();
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  return done();
}

StallProbe::StallProbe() {
  timer_.setInterval(2);
  timer_.setTimerType(Qt::PreciseTimer);
  QObject::connect(&timer_, &QTimer::timeout, this, [this] {
    const qint64 now = clock_.nsecsElapsed();
    if (ticks_ > 0) longest_ms_ = std::max(longest_ms_, (now - last_ns_) / 1e6);
    last_ns_ = now;
    ++ticks_;
  });
}

void UserClick(QWidget* widget, QPoint pos, Qt::MouseButton button, Qt::KeyboardModifiers modifiers) {
  QTest::mousePress(widget, button, modifiers, pos);
  QTest::qWait(10);
  QTest::mouseRelease(widget, button, modifiers, pos);
  QTest::qWait(20);
}

void StallProbe::Start() {
  longest_ms_ = 0;
  ticks_ = 0;
  clock_.start();
  timer_.start();
}

void StallProbe::Stop() { timer_.stop(); }

MessageBoxAnswerer::MessageBoxAnswerer(QMessageBox::StandardButton button) : button_(button) {
  timer_.setInterval(10);
  QObject::connect(&timer_, &QTimer::timeout, this, [this] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return;
    last_text_ = box->text();
    ++answered_;
    if (QAbstractButton* b = box->button(button_))
      b->click();
    else
      box->done(button_);
  });
  timer_.start();
}

}  // namespace sv::test

// The GUI tests run in one QApplication on the offscreen platform (no display needed), with
// settings of their own so a developer's are never touched.
int main(int argc, char** argv) {
  if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("soccer-vision-tests"));
  QApplication::setApplicationName(QStringLiteral("soccer-vision-tests"));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
