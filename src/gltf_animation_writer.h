// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writing the frames of a morph as one animated glTF 2.0 asset (morph targets driven by an animation of the
// mesh weights), streamed from the frames held in memory.

#ifndef ISOMETRIC_MORPHING_SRC_GLTF_ANIMATION_WRITER_H
#define ISOMETRIC_MORPHING_SRC_GLTF_ANIMATION_WRITER_H

#include "output_transaction.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace isometric_morph_io {

// The frames of a morph of one triangle mesh.
struct Gltf_animation
{
  std::vector<std::array<std::uint32_t, 3> > triangles;  // vertex indices, counterclockwise seen from outside
  std::vector<std::vector<float> > frames;               // per frame: x, y, z of every vertex
  double duration = 2;                                   // seconds from the first frame to the last
};

// Writes `animation` to `file`: a .gltf file and its buffer beside it (same name with extension .bin) when
// `binary` is false, one .glb file when true. The asset has one mesh whose POSITION is frame 0, one morph
// target per frame k holding the displacements frame k - frame 0 (with the min/max the specification requires),
// and one animation of the mesh weights with LINEAR interpolation: at time k * duration / (N - 1) frame k has
// weight 1 and the others 0, and between two such times the positions blend linearly from one frame to the next.
// No NORMAL is written: a viewer then computes flat normals (as the specification requires), which are right
// for every frame, where one set of smooth normals would be right for frame 0 only. The material is
// double-sided, since morphed meshes are often open. The files are written through `output` (`file` and, for
// .gltf, the .bin beside it must be in its plan). Throws std::runtime_error if a file cannot be written, or if a
// coordinate, displacement or key time is not finite as a float or the key times do not increase. Writing adds
// the JSON and one frame's displacements to the memory that `animation` holds.
void write_gltf_animation(const Gltf_animation& animation, const std::filesystem::path& file, bool binary,
                          isometric_morph_tool::Output_transaction& output);

// The bytes of the .glb file of `animation` (as write_gltf_animation() writes it), held in memory.
std::string glb_bytes(const Gltf_animation& animation);

} // namespace isometric_morph_io

#endif
