#pragma once
// Freed memory kept in the process for the next trial.
//
// A trial that keeps its signals allocates and frees megabytes: its signal log, its rows for the
// results file and the journal, HDF5's chunk buffers. glibc's malloc gives such blocks back to
// the system (munmap above its mmap threshold, and a trim of the arena whenever the free space
// at its top exceeds twice the largest block freed so far), so that every kept trial faulted its
// pages in again and the kernel zeroed them: more than half of a kept trial's extra cost
// (docs/validation/kept-signals.md).
//
// This sets glibc's thresholds to the values its own adjustment reaches at most (an mmap
// threshold of 32 MiB, the default maximum on 64-bit systems, and a trim threshold of twice
// that), from the start: blocks below 32 MiB come from the arenas and stay there for reuse, up
// to 64 MiB of free space at an arena's top. Process-wide and idempotent; nothing but where
// freed memory goes changes. Without glibc it does nothing.
namespace stewartlab {

void keep_freed_memory_for_reuse();

}  // namespace stewartlab
