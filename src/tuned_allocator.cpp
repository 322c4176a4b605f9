// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "tuned_allocator.h"

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace isometric_morph_tool {

void start_again_with_tuned_allocator(char** argv)
{
  const char* preloaded = std::getenv("LD_PRELOAD");
  if(preloaded != nullptr && *preloaded != '\0') return;
  const char* set = std::getenv("GLIBC_TUNABLES");
  const std::string before = set != nullptr ? set : "";
  std::string tunables = before;
  for(const char* tunable : {"glibc.malloc.hugetlb=1", "glibc.malloc.mmap_max=0",
                             "glibc.malloc.trim_threshold=1099511627776"}) {
    const std::string name = std::string(tunable).substr(0, std::string(tunable).find('=') + 1);
    if(before.find(name) != std::string::npos) continue;  // the user's, or added by the first start
    if(!tunables.empty()) tunables += ':';
    tunables += tunable;
  }
  if(tunables == before) return;
  if(::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  // not started again (no /proc, say): on as it is, with the environment as it was
  if(set != nullptr) ::setenv("GLIBC_TUNABLES", before.c_str(), 1);
  else ::unsetenv("GLIBC_TUNABLES");
}

} // namespace isometric_morph_tool
