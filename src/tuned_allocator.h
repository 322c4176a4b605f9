// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef ISOMETRIC_MORPH_TUNED_ALLOCATOR_H
#define ISOMETRIC_MORPH_TUNED_ALLOCATOR_H

namespace isometric_morph_tool {

// glibc's allocator tuned for large meshes, whose setup allocates gigabytes of short-lived buffers: its memory
// in transparent huge pages (glibc.malloc.hugetlb=1), one page fault per 2 MB instead of one per 4 kB. The
// morph is the same; where page faults are costly (virtual machines) a 1M-face setup takes about 0.6x the time.
// The tunable is read when a program starts: this starts the program again, the same executable (by its path)
// with the same arguments and environment plus the tunable, by execv() at the very beginning of main(), before
// any thread or signal handler exists. It returns (and the program goes on as it is) where the environment
// names the tunable already (the second start, or a user's own choice), where a library is preloaded (another
// allocator, or a tool such as valgrind that the program runs inside), and where the executable cannot be
// started again.
void start_again_with_tuned_allocator(char** argv);

} // namespace isometric_morph_tool

#endif // ISOMETRIC_MORPH_TUNED_ALLOCATOR_H
