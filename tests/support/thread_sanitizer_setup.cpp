// In the ThreadSanitizer tree only: OpenCV runs cv::parallel_for_ on TBB's worker threads, and TBB
// is not instrumented, so TSan sees the workers' accesses but not the join that orders them before
// the caller's next access, and reports every parallel loop (the undistortion tables' rows) as a
// race. The test suites run OpenCV's loops on the calling thread instead; the project's own threads
// (the live worker, background jobs, the collectors, the frame sources) are untouched and checked.
#if defined(__SANITIZE_THREAD__)
#include <opencv2/core/utility.hpp>

namespace {
const bool kOpenCvLoopsOnTheCallingThread = [] {
  cv::setNumThreads(1);
  return true;
}();
}  // namespace
#endif
