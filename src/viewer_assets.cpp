// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "viewer_assets.h"

// The files are included by the assembler (.incbin), byte for byte, from the folders CMake gives:
// ISOMETRIC_MORPH_VIEWER_DIR (tools/viewer) and ISOMETRIC_MORPH_THREE_DIR (its node_modules/three).
#ifdef ISOMETRIC_MORPH_THREE_DIR
#define ISOMETRIC_MORPH_INCLUDE_FILE(symbol, file)                                                                   \
  __asm__(".section .rodata\n"                                                                                       \
          ".balign 16\n"                                                                                             \
          ".global " #symbol "_begin\n" #symbol "_begin:\n"                                                          \
          ".incbin \"" file "\"\n"                                                                                    \
          ".global " #symbol "_end\n" #symbol "_end:\n"                                                              \
          ".previous\n");                                                                                            \
  extern "C" const char symbol##_begin[], symbol##_end[];

ISOMETRIC_MORPH_INCLUDE_FILE(viewer_index_html, ISOMETRIC_MORPH_VIEWER_DIR "/index.html")
ISOMETRIC_MORPH_INCLUDE_FILE(viewer_viewer_js, ISOMETRIC_MORPH_VIEWER_DIR "/viewer.js")
ISOMETRIC_MORPH_INCLUDE_FILE(viewer_three_js, ISOMETRIC_MORPH_THREE_DIR "/build/three.min.js")
ISOMETRIC_MORPH_INCLUDE_FILE(viewer_orbit_controls_js, ISOMETRIC_MORPH_THREE_DIR "/examples/js/controls/OrbitControls.js")
ISOMETRIC_MORPH_INCLUDE_FILE(viewer_three_license, ISOMETRIC_MORPH_THREE_DIR "/LICENSE")
#endif

namespace isometric_morph_tool {

bool viewer_is_built()
{
#ifdef ISOMETRIC_MORPH_THREE_DIR
  return true;
#else
  return false;
#endif
}

std::vector<std::pair<const char*, std::string_view> > viewer_assets()
{
#ifdef ISOMETRIC_MORPH_THREE_DIR
  auto bytes = [](const char* begin, const char* end) { return std::string_view(begin, std::size_t(end - begin)); };
  return {{"index.html", bytes(viewer_index_html_begin, viewer_index_html_end)},
          {"viewer.js", bytes(viewer_viewer_js_begin, viewer_viewer_js_end)},
          {"three.min.js", bytes(viewer_three_js_begin, viewer_three_js_end)},
          {"OrbitControls.js", bytes(viewer_orbit_controls_js_begin, viewer_orbit_controls_js_end)},
          {"three-LICENSE.txt", bytes(viewer_three_license_begin, viewer_three_license_end)}};
#else
  return {};
#endif
}

} // namespace isometric_morph_tool
