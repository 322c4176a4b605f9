// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "option_values.h"

#include <cmath>
#include <sstream>

namespace isometric_morph_tool {

// A number as a reader writes it: 0.25, 1e7, 1e-3 (not 1e+07).
std::string number_text(double x)
{
  std::string text = (std::ostringstream() << x).str();
  const std::size_t e = text.find('e');
  if(e != std::string::npos) {
    std::size_t digits = e + 1;
    if(text[digits] == '+') text.erase(digits, 1);
    else if(text[digits] == '-') ++digits;
    while(digits + 1 < text.size() && text[digits] == '0') text.erase(digits, 1);
  }
  return text;
}

// Parses a whole string as a number; anything else (empty, trailing characters, nan, inf) is a usage error.
double parse_number(const std::string& text, const std::string& option)
{
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch(const std::exception&) {
    used = 0;
  }
  if(used == 0 || used != text.size() || !std::isfinite(value))
    throw Usage_error("option " + option + " expects a number, got '" + text + "'");
  return value;
}

// A whole number in [minimum, maximum], compared as a double before any conversion: no wraparound.
long parse_count(const std::string& text, const std::string& option, long minimum, double maximum)
{
  const double value = parse_number(text, option);
  if(value != std::floor(value) || value < double(minimum))
    throw Usage_error("option " + option + " expects a whole number of at least " + std::to_string(minimum) +
                      ", got '" + text + "'");
  if(value > maximum)
    throw Usage_error("option " + option + " expects a whole number of at most " +
                      std::to_string(static_cast<long long>(maximum)) + ", got '" + text + "'");
  return long(value);
}

// A comma-separated list of numbers, the value of `option`.
std::vector<double> parse_list(const std::string& text, const std::string& option)
{
  std::vector<double> values;
  std::stringstream list(text);
  std::string item;
  while(std::getline(list, item, ',')) {
    values.push_back(parse_number(item, option));
    if(values.size() > std::size_t(limits::max_frames))
      throw Usage_error(option + " accepts at most " + std::to_string(limits::max_frames) + " values");
  }
  if(values.empty() || text.back() == ',')
    throw Usage_error(option + " expects a comma-separated list of numbers, got '" + text + "'");
  return values;
}

// The checks of --key-times against the number of poses: one time per key, from exactly 0 to exactly 1,
// increasing; each refusal names the key.
void check_key_times(const std::vector<double>& times, std::size_t keys)
{
  if(times.size() != keys)
    throw Usage_error("--key-times expects one time per pose: " + std::to_string(keys) + " poses, got " +
                      std::to_string(times.size()) + " time(s)");
  if(times.front() != 0)
    throw Usage_error("--key-times must start at 0 (the time of key 0), got " + number_text(times.front()));
  for(std::size_t k = 1; k < times.size(); ++k)
    if(!(times[k] > times[k - 1]))
      throw Usage_error("--key-times must increase: the time of key " + std::to_string(k) + ", " +
                        number_text(times[k]) + ", is not greater than that of key " + std::to_string(k - 1) + ", " +
                        number_text(times[k - 1]));
  if(times.back() != 1)
    throw Usage_error("--key-times must end at 1 (the time of key " + std::to_string(keys - 1) + "), got " +
                      number_text(times.back()));
}

} // namespace isometric_morph_tool
