#pragma once
// How the process's heap treats the large buffers that a step frees and allocates again.

namespace fibermps {

// Every step frees and reallocates the same large buffers (CHOLMOD's factors and
// workspaces, the matrices and vectors of the solves). Above glibc's mmap threshold
// each one is mapped and unmapped, and its pages are faulted in again in the next step:
// 5-9 % of a T-bifurcation step went to those faults and the zeroing of fresh pages.
// Keeping such buffers in the heap reuses them, at a few MiB of peak memory (the
// T-bifurcation's first 0.1 s: 67-68 MiB before, 70-75 after). Call once at the start of
// main; a no-op where the C library is not glibc.
void keepLargeBuffersInHeap();

}  // namespace fibermps
