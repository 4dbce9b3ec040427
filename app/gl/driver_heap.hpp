#pragma once

namespace lightlab::gl {

/// Sets glibc's malloc to keep up to 64 MiB of freed memory at the top of
/// the heap instead of handing it back to the kernel (M_TRIM_THRESHOLD,
/// 128 KiB by default). Mesa's llvmpipe allocates and frees working memory
/// for every draw; with the default, each frame's first touch of it came
/// back as page faults: 1.1 M of them over frame_time_bench's spheres, and
/// the 65 k-triangle sphere took 63 ms a frame instead of 15 (measured with
/// perf, 2026-12-15). Blocks under 32 MiB come from the heap too
/// (M_MMAP_THRESHOLD), as glibc's own adjustment, which either setting
/// stops, would have had them. The memory is kept for the next draw, not
/// leaked: the process's size stays at its busiest frame's.
///
/// Call once before drawing (HeadlessContext and the viewer do); calling it
/// again changes nothing. Where malloc is not glibc's (the browser), a no-op.
void keepHeapForDrawing();

}  // namespace lightlab::gl
