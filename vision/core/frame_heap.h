#pragma once
// Process-wide allocator setting for frame-rate image work. The pipeline allocates and frees a few
// hundred kB per mask, edge map and label image every frame; glibc serves such blocks with mmap and
// returns them to the kernel on free, so every frame pays fresh page faults (measured: the field
// line stage 6.3 -> 2.5 ms per frame). Call once at program start, before the first frame.
namespace sv::vision {

// Keeps large blocks in the heap for reuse (no-op where the C library has no mallopt).
void KeepFrameBuffersInHeap();

}  // namespace sv::vision
