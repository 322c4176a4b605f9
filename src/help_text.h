// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The prose of isometric-morph --help around its table of options (tool_options.cpp): what the tool does, and
// the rules and examples after the options.

#ifndef ISOMETRIC_MORPHING_SRC_HELP_TEXT_H
#define ISOMETRIC_MORPHING_SRC_HELP_TEXT_H

namespace isometric_morph_tool {

extern const char* const help_head;  // before the options
extern const char* const help_tail;  // after them

} // namespace isometric_morph_tool

#endif
