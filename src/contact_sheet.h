// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A contact sheet of morph frames as a PNG image, rendered headless with Mesa's OSMesa (software OpenGL):
// the tool's --preview and the manual's figures.

#ifndef ISOMETRIC_MORPHING_SRC_CONTACT_SHEET_H
#define ISOMETRIC_MORPHING_SRC_CONTACT_SHEET_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace isometric_morph_preview {

// The default size of one panel, in pixels.
constexpr int default_panel_width = 400;
constexpr int default_panel_height = 300;
// The band at the bottom of each panel that holds its label "t = ..."; the mesh is drawn above it.
constexpr int label_height = 28;

struct Layout
{
  int columns = 0, rows = 0;
};

// The model's up axis, drawn upward: x, y or z, pointing down the axis when negative. OBJ and glTF assets are
// y-up (and face +z), CAD and many scanned models z-up.
struct Up_axis
{
  int axis = 1;  // 0, 1, 2: x, y, z
  bool negative = false;
};

// Returns the axis named "x", "y", "z", "-x", "-y" or "-z", or an empty optional.
inline std::optional<Up_axis> up_axis_from_name(const std::string& name)
{
  const bool negative = !name.empty() && name[0] == '-';
  const std::string letter = name.substr(negative ? 1 : 0);
  if(letter.size() != 1 || letter[0] < 'x' || letter[0] > 'z') return std::nullopt;
  return Up_axis{letter[0] - 'x', negative};
}

// Panels in rows of at most 4, as even as possible: 6 panels give 3 x 2, 8 give 4 x 2, 9 give 3 x 3.
Layout contact_sheet_layout(std::size_t panels);

// The indices of `wanted` evenly spaced frames among `count` (all of them if fewer), first and last included.
std::vector<std::size_t> evenly_spaced_frames(std::size_t count, std::size_t wanted);

// Renders `frames` (vertex positions of one mesh, `triangles` its faces as vertex indices) as a grid of
// `panel_width` x `panel_height` panels, left to right and top to bottom, each labelled with its time, all seen
// by one fixed orthographic camera from a 3/4 view above, `up` drawn upward, that frames every vertex of every
// frame: the union of the frames fills the panel's height or its width, whichever it reaches first. Returns
// the PNG file's bytes. Throws std::runtime_error with the reason on failure (bad arguments, no OpenGL context).
std::string render_contact_sheet(const std::vector<std::vector<std::array<double, 3> > >& frames,
                                 const std::vector<std::array<std::uint32_t, 3> >& triangles,
                                 const std::vector<double>& times, Up_axis up, int panel_width = default_panel_width,
                                 int panel_height = default_panel_height);

// The image of render_contact_sheet() written to `png_path`, under a temporary name renamed when complete.
// Throws std::runtime_error with the reason on failure; no file is left then.
void write_contact_sheet(const std::string& png_path, const std::vector<std::vector<std::array<double, 3> > >& frames,
                         const std::vector<std::array<std::uint32_t, 3> >& triangles, const std::vector<double>& times,
                         Up_axis up, int panel_width = default_panel_width, int panel_height = default_panel_height);

} // namespace isometric_morph_preview

#endif
