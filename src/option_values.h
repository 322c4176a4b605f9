// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The values of isometric-morph's options: numbers, whole numbers within bounds, lists and key times, each
// parsed whole, with a Usage_error that names the option and the value otherwise.

#ifndef ISOMETRIC_MORPHING_SRC_OPTION_VALUES_H
#define ISOMETRIC_MORPHING_SRC_OPTION_VALUES_H

#include "tool_options.h"

#include <string>
#include <vector>

namespace isometric_morph_tool {

// A number as a reader writes it: 0.25, 1e7, 1e-3 (not 1e+07).
std::string number_text(double x);

// A whole string as a number; anything else (empty, trailing characters, nan, inf) is a usage error.
double parse_number(const std::string& text, const std::string& option);

// A whole number in [minimum, maximum], compared as a double before any conversion: no wraparound.
long parse_count(const std::string& text, const std::string& option, long minimum, double maximum);

// A comma-separated list of numbers, the value of `option`.
std::vector<double> parse_list(const std::string& text, const std::string& option);

// The checks of --key-times against the number of poses: one time per key, from exactly 0 to exactly 1,
// increasing; each refusal names the key.
void check_key_times(const std::vector<double>& times, std::size_t keys);

} // namespace isometric_morph_tool

#endif
