#include "vision/core/frame_heap.h"

#include <cstdlib>

#include <gtest/gtest.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace sv::vision {
namespace {

// Not in sanitizer trees: their malloc is the sanitizer's, which neither reads glibc's settings nor
// reports through mallinfo2.
#if defined(__GLIBC__) && !defined(SV_SANITIZER_BUILD)
TEST(FrameHeap, GlibcTakesTheSettingsAndKeepsAMaskSizedBlockInTheHeap) {
  // glibc rejects an mmap threshold above 32 MiB without a word; a rejected setting leaves the
  // 128 kiB default, and every 300 kB mask of every frame is mmap'ed and faulted in afresh.
  ASSERT_TRUE(KeepFrameBuffersInHeap());
  const size_t mmapped_before = mallinfo2().hblks;
  void* mask = std::malloc(640 * 480 * 4);  // a frame's label image
  ASSERT_NE(mask, nullptr);
  EXPECT_EQ(mallinfo2().hblks, mmapped_before) << "a 1.2 MB block was mmap'ed, not taken from the heap";
  std::free(mask);
}
#endif

}  // namespace
}  // namespace sv::vision
