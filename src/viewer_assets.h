// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The static files of the viewer page (tools/viewer/ and the three.js files vendored there by
// scripts/install-deps.sh), built into the tool so that it writes a viewer from wherever it is installed.

#ifndef ISOMETRIC_MORPHING_SRC_VIEWER_ASSETS_H
#define ISOMETRIC_MORPHING_SRC_VIEWER_ASSETS_H

#include <string_view>
#include <utility>
#include <vector>

namespace isometric_morph_tool {

// Whether the tool was built with three.js (tools/viewer/node_modules, from scripts/install-deps.sh).
bool viewer_is_built();

// The page's static files: (name in the viewer folder, contents); empty when the viewer is not built.
std::vector<std::pair<const char*, std::string_view> > viewer_assets();

} // namespace isometric_morph_tool

#endif
