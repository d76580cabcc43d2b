#include "vision/core/frame_heap.h"

#include <cstdlib>  // defines __GLIBC__ (through features.h) for the test below

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace sv::vision {

bool KeepFrameBuffersInHeap() {
#if defined(__GLIBC__)
  // glibc ignores an mmap threshold above HEAP_MAX / 2 (32 MiB on 64-bit) while reporting
  // success, and then keeps the default of 128 kiB, fixed once either of these is set.
  const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 256 << 20) == 1;
  return mmap_ok && trim_ok;
#else
  return false;
#endif
}

}  // namespace sv::vision
