// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef ISOMETRIC_MORPH_TUNED_ALLOCATOR_H
#define ISOMETRIC_MORPH_TUNED_ALLOCATOR_H

namespace isometric_morph_tool {

// glibc's allocator tuned for large meshes, whose setup allocates gigabytes of short-lived buffers: the heap in
// transparent huge pages (glibc.malloc.hugetlb=1: one page fault per 2 MB instead of per 4 kB) and the memory
// freed kept for the next buffers rather than given back and faulted in again (glibc.malloc.mmap_max=0, a
// trim threshold of 1 TB). The morph is the same; where page faults are costly (virtual machines) a 1M-face
// setup takes half the time. The tunables are read when a program starts: this starts the program again, the
// same executable with the same arguments and environment plus the tunables not set there already, by execv()
// at the very beginning of main(), before any thread or signal handler exists.
// It returns (and the program goes on as it is) where there is nothing to add (the second start, or a user's
// own choice of these tunables), where a library is preloaded (another allocator, or a tool such as valgrind that
// the program runs inside), and where the executable cannot be started again.
void start_again_with_tuned_allocator(char** argv);

} // namespace isometric_morph_tool

#endif // ISOMETRIC_MORPH_TUNED_ALLOCATOR_H
