// sv_long_run_memory: many frames through the pipeline, as the GUI and the CLI run it (frames read
// from the input by its FrameSource, looping at the end), with the process's resident memory
// sampled along the way. Fails (exit 1) when it grows by more than the bound after the warm-up.
//
//   sv_long_run_memory INPUT [--frames N] [--warmup N] [--every N] [--max-growth-mb MB] [--trace]
//
// INPUT: a recording, an image folder or a video. Defaults: 20000 frames, 1000 of warm-up, a sample
// every 1000, bound 2 MB. --trace also keeps each frame's trace (the masks and images the GUI
// shows), as the live view does. Prints one line per sample and a summary; exit 2 on bad input.
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include <opencv2/core/utility.hpp>

#include "vision/core/frame_heap.h"
#include "vision/io/open_frame_source.h"
#include "vision/pipeline/pipeline_trace.h"
#include "vision/pipeline/pipelines_by_size.h"

namespace {

// Resident set size from /proc/self/statm, in MiB.
double ResidentMb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

bool ParseNumber(const char* text, double& value) {
  const char* end = text + std::strlen(text);
  auto [p, ec] = std::from_chars(text, end, value);
  return ec == std::errc() && p == end && value >= 0;
}

int Usage(const std::string& why) {
  std::cerr << "sv_long_run_memory: " << why
            << "\nusage: sv_long_run_memory INPUT [--frames N] [--warmup N] [--every N] [--max-growth-mb MB] [--trace]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  sv::vision::KeepFrameBuffersInHeap();  // as the GUI and the CLI do
  cv::setNumThreads(1);
  std::string input;
  double frames = 20000, warmup = 1000, every = 1000, max_growth_mb = 2.0;
  bool keep_trace = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    double* target = a == "--frames" ? &frames : a == "--warmup" ? &warmup : a == "--every" ? &every : a == "--max-growth-mb" ? &max_growth_mb : nullptr;
    if (target) {
      if (i + 1 >= argc || !ParseNumber(argv[i + 1], *target)) return Usage(a + ": expected a number >= 0");
      ++i;
    } else if (a == "--trace") {
      keep_trace = true;
    } else if (!a.empty() && a[0] != '-' && input.empty()) {
      input = a;
    } else {
      return Usage("unexpected argument " + a);
    }
  }
  if (input.empty()) return Usage("no INPUT");
  if (every < 1 || warmup >= frames) return Usage("--every must be >= 1 and --warmup below --frames");

  sv::vision::OpenInputOptions options;
  options.loop = true;
  auto opened = sv::vision::OpenFrameSource(input, options);
  if (!opened) {
    std::cerr << "sv_long_run_memory: " << opened.error() << "\n";
    return 2;
  }
  sv::vision::PipelinesBySize pipelines(opened->camera, sv::vision::PipelineConfig{}, 70.0 * M_PI / 180.0);
  const auto total = static_cast<int64_t>(frames), warm = static_cast<int64_t>(warmup), step = static_cast<int64_t>(every);
  double at_warmup = 0, highest = 0;
  int64_t processed = 0, detections = 0, unreadable = 0;
  sv::vision::PipelineTrace trace;
  while (processed < total) {
    sv::vision::Frame frame;
    const sv::vision::ReadResult r = opened->source->Read(frame);
    if (r.status == sv::vision::ReadStatus::kBadFrame) {
      if (++unreadable > 1000) break;
      continue;
    }
    if (r.status != sv::vision::ReadStatus::kFrame) {
      std::cerr << "sv_long_run_memory: " << input << ": the input stopped after " << processed << " frames: " << r.message << "\n";
      return 2;
    }
    const sv::vision::Pipeline& pipeline = pipelines.For(frame.bgr.size());
    const sv::vision::Detections d = pipeline.Process(frame, keep_trace ? &trace : nullptr);
    detections += static_cast<int64_t>(d.lines.size() + d.goal_posts.size() + d.obstacles.size() + d.balls.size());
    ++processed;
    if (processed == warm) {
      at_warmup = highest = ResidentMb();
      std::printf("frames %8lld  resident %8.2f MiB  (end of warm-up)\n", static_cast<long long>(processed), at_warmup);
    } else if (processed > warm && (processed % step == 0 || processed == total)) {
      const double now = ResidentMb();
      highest = std::max(highest, now);
      std::printf("frames %8lld  resident %8.2f MiB  %+7.2f MiB\n", static_cast<long long>(processed), now, now - at_warmup);
    }
    std::fflush(stdout);
  }
  const double growth = highest - at_warmup;
  std::printf("%lld frames (%lld unreadable skipped), %lld detections; resident memory after warm-up %.2f MiB, highest %.2f MiB: growth %.2f MiB (bound %.2f)\n",
              static_cast<long long>(processed), static_cast<long long>(unreadable), static_cast<long long>(detections), at_warmup, highest, growth,
              max_growth_mb);
  if (processed < total) {
    std::cerr << "sv_long_run_memory: " << input << ": more than 1000 unreadable frames\n";
    return 2;
  }
  if (growth > max_growth_mb) {
    std::cerr << "sv_long_run_memory: resident memory grew by " << growth << " MiB after the warm-up (bound " << max_growth_mb << ")\n";
    return 1;
  }
  return 0;
}
