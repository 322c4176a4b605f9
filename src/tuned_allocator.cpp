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
  if(before.find("glibc.malloc.hugetlb=") != std::string::npos) return;  // the user's, or the second start
  // The executable's own path rather than /proc/self/exe, which would become the process's name ("exe").
  char path[4096];
  const ssize_t length = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if(length <= 0 || length >= ssize_t(sizeof path - 1)) return;
  path[length] = '\0';
  const std::string tunables = (before.empty() ? "" : before + ":") + "glibc.malloc.hugetlb=1";
  if(::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  ::execv(path, argv);
  // not started again (the executable was removed, say): on as it is, with the environment as it was
  if(set != nullptr) ::setenv("GLIBC_TUNABLES", before.c_str(), 1);
  else ::unsetenv("GLIBC_TUNABLES");
}

} // namespace isometric_morph_tool
