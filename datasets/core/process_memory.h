// Process-wide allocator settings for programs that render frame after frame (perceptbench, the
// benchmarks): see KeepLargeFrameBlocksMapped.
#pragma once

namespace perceptbench {

/// Rendered frames are large (a 640 x 480 organized PointXYZRGB cloud is 9.8 MB, a view's depth,
/// colour, mask and normals 6.3 MB) and are allocated and freed per view. With glibc's defaults such
/// blocks above the dynamic mmap threshold are mapped and unmapped each time, and freed heap tops are
/// trimmed, so every view pays its page faults again. Measured:
/// - sanity_vfh_baseline_classification --size default, 2 threads: 27.0 s user + 18.1 s system CPU
///   with the defaults, 21.5 s + 11.6 s with these settings; peak RSS the same 8.1 GB;
/// - RenderedSequence along a floor tour at 640 x 480 with Kinect noise, one core: 70.7 ms a frame with
///   the defaults, 38.4 ms with these settings (tests/bench/renderers/sequence_bench).
/// Blocks up to 32 MiB (glibc's upper bound for the threshold on 64-bit) come from the heap, and up to
/// 1 GiB of freed memory stays mapped for the next view. Allocation placement only: no result changes.
/// Call once at the start of main, before any thread starts.
void KeepLargeFrameBlocksMapped();

}  // namespace perceptbench
