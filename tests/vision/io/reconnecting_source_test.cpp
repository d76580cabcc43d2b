#include "vision/io/reconnecting_source.h"

#include <gtest/gtest.h>

#include "tests/support/fault_injecting_source.h"

namespace sv::vision {
namespace {

using std::chrono::milliseconds;
using TimePoint = std::chrono::steady_clock::time_point;

// A camera that can be unplugged and plugged back in, on a clock the test moves by hand.
struct FakeCamera {
  bool plugged = true;
  int opens = 0;
  int serial = 0;
  test::FaultPlan plan;
  TimePoint now{};

  ReconnectingSource Make(ReconnectPolicy policy = {}) {
    return ReconnectingSource(
        [this]() -> Result<std::unique_ptr<FrameSource>> {
          ++opens;
          if (!plugged) return Error{"/dev/video0: no such camera device"};
          return std::unique_ptr<FrameSource>(new test::FaultInjectingSource(plan, &serial));
        },
        "camera /dev/video0", policy, [this] { return now; });
  }
};

TEST(ReconnectingSourceTest, DetectsDisconnectAndReconnectsWithContinuousIndices) {
  FakeCamera cam;
  cam.plan.frames_before_disconnect = 3;
  ReconnectingSource source = cam.Make();
  Frame f;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(source.Read(f).status, ReadStatus::kFrame);
    EXPECT_EQ(f.index, i);
  }
  const ReadResult lost = source.Read(f);
  EXPECT_EQ(lost.status, ReadStatus::kRetryLater);
  EXPECT_NE(lost.message.find("disconnected"), std::string::npos) << lost.message;
  EXPECT_FALSE(source.stats().connected);
  EXPECT_EQ(source.stats().disconnects, 1);
  // Not due yet: no open is attempted, the caller is told how long to wait.
  const ReadResult wait = source.Read(f);
  EXPECT_EQ(wait.status, ReadStatus::kRetryLater);
  EXPECT_EQ(wait.retry_after, milliseconds(100));
  EXPECT_EQ(cam.opens, 1);
  cam.now += milliseconds(100);
  ASSERT_EQ(source.Read(f).status, ReadStatus::kFrame);
  EXPECT_EQ(f.index, 3);  // carries on where it stopped
  EXPECT_EQ(source.stats().reconnects, 1);
  EXPECT_TRUE(source.stats().connected);
}

TEST(ReconnectingSourceTest, BacksOffExponentiallyUpToTheCap) {
  FakeCamera cam;
  cam.plan.frames_before_disconnect = 1;
  ReconnectPolicy policy;
  policy.initial_delay = milliseconds(100);
  policy.max_delay = milliseconds(500);
  ReconnectingSource source = cam.Make(policy);
  Frame f;
  ASSERT_EQ(source.Read(f).status, ReadStatus::kFrame);
  cam.plugged = false;  // the robot fell and the USB cable came loose
  ASSERT_EQ(source.Read(f).status, ReadStatus::kRetryLater);
  std::vector<long long> waits;
  for (int attempt = 0; attempt < 6; ++attempt) {
    const ReadResult before = source.Read(f);
    cam.now += before.retry_after;
    const ReadResult failed = source.Read(f);  // due now: one open attempt, which fails
    ASSERT_EQ(failed.status, ReadStatus::kRetryLater);
    EXPECT_NE(failed.message.find("no such camera device"), std::string::npos) << failed.message;
    waits.push_back(failed.retry_after.count());
  }
  EXPECT_EQ(waits, (std::vector<long long>{100, 200, 400, 500, 500, 500}));
  EXPECT_EQ(source.stats().failed_attempts, 6);
  cam.plugged = true;
  cam.now += milliseconds(500);
  EXPECT_EQ(source.Read(f).status, ReadStatus::kFrame);
  EXPECT_EQ(source.stats().reconnects, 1);
  EXPECT_EQ(source.stats().disconnects, 1);
}

TEST(ReconnectingSourceTest, GivesUpAfterMaxAttemptsWhenAsked) {
  FakeCamera cam;
  cam.plugged = false;
  ReconnectPolicy policy;
  policy.max_attempts = 3;
  ReconnectingSource source = cam.Make(policy);
  Frame f;
  ReadResult r;
  for (int i = 0; i < 10; ++i) {
    r = source.Read(f);
    if (r.status == ReadStatus::kFailed) break;
    cam.now += r.retry_after;
  }
  EXPECT_EQ(r.status, ReadStatus::kFailed);
  EXPECT_NE(r.message.find("gave up after 3 attempts"), std::string::npos) << r.message;
}

TEST(ReconnectingSourceTest, BadFramesPassThroughWithoutReconnecting) {
  FakeCamera cam;
  cam.plan.bad_frame_every = 2;
  ReconnectingSource source = cam.Make();
  Frame f;
  int good = 0, bad = 0;
  for (int i = 0; i < 10; ++i) {
    const ReadResult r = source.Read(f);
    good += r.status == ReadStatus::kFrame;
    bad += r.status == ReadStatus::kBadFrame;
  }
  EXPECT_EQ(good, 5);
  EXPECT_EQ(bad, 5);
  EXPECT_EQ(cam.opens, 1);
  EXPECT_EQ(source.stats().disconnects, 0);
}

TEST(ReconnectingSourceTest, ManyDisconnectsNeverThrow) {
  FakeCamera cam;
  cam.plan.frames_before_disconnect = 2;
  ReconnectingSource source = cam.Make();
  Frame f;
  int frames = 0;
  for (int i = 0; i < 1000; ++i) {
    const ReadResult r = source.Read(f);
    if (r.status == ReadStatus::kFrame) ++frames;
    cam.now += milliseconds(50);
  }
  EXPECT_GT(frames, 100);
  EXPECT_EQ(source.stats().reconnects, source.stats().disconnects - (source.stats().connected ? 0 : 1));
}

TEST(ReconnectingSourceTest, BadPolicyIsAContractViolation) {
  ReconnectPolicy p;
  p.factor = 0.5;
  std::string why;
  EXPECT_FALSE(p.Check(&why));
  EXPECT_NE(why.find("factor"), std::string::npos);
  EXPECT_THROW(ReconnectingSource([]() -> Result<std::unique_ptr<FrameSource>> { return Error{"x"}; }, "x", p),
               ContractError);
}

}  // namespace
}  // namespace sv::vision
