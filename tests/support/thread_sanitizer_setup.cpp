// In the ThreadSanitizer tree only (the test suites, and the GUI and CLI they start). OpenCV is not
// instrumented, so TSan does not see the synchronisation inside it:
//  - cv::parallel_for_ runs on TBB's worker threads, and TSan sees the workers' accesses but not
//    the join that orders them before the caller's next access: every parallel loop (the
//    undistortion tables' rows) was reported as a race. OpenCV's loops run on the calling thread
//    here instead; the project's own threads (the live worker, background jobs, the board
//    detector, the frame sources) are untouched and checked.
//  - cv::Mat::zeros, ones and eye go through a singleton OpenCV makes on first use under its own
//    lock: the thread that came second was reported reading what the first had made. It is made
//    here, on the main thread, before any other thread exists.
#if defined(__SANITIZE_THREAD__)
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

namespace {
const bool kOpenCvPreparedForThreadSanitizer = [] {
  cv::setNumThreads(1);
  const cv::Mat made_once = cv::Mat::zeros(1, 1, CV_8U);
  return !made_once.empty();
}();
}  // namespace
#endif
