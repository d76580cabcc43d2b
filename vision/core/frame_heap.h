#pragma once
// Process-wide allocator setting for frame-rate image work. The pipeline allocates and frees a few
// hundred kB per mask, edge map and label image every frame; glibc serves such blocks with mmap and
// returns them to the kernel on free, so every frame pays fresh page faults (measured: `detect` on
// 200 frames 46k -> 10k page faults; `bench` total 8.4 -> 8.0 ms, its floor 7.9 -> 6.9 ms). Call
// once at program start, before the first frame.
namespace sv::vision {

// Keeps blocks up to 32 MiB in the heap for reuse; true when the C library took the settings
// (false, and nothing changed, where it has no mallopt).
bool KeepFrameBuffersInHeap();

}  // namespace sv::vision
