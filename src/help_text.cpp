// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "help_text.h"

namespace isometric_morph_tool {

const char* const help_head =
  "usage: isometric-morph SOURCE TARGET [options]\n"
  "       isometric-morph POSE0 POSE1 POSE2 ... [--key-times LIST] [options]\n"
  "\n"
  "Morphs between two poses of one triangle mesh (same vertices, same faces in the same order) along a\n"
  "straight line of the shape space of Bose, O'Rourke, Shu and Wuhrer (2008): edge lengths interpolate\n"
  "linearly, face normals by spherical linear interpolation. SOURCE and TARGET may be OFF, OBJ, PLY or STL.\n"
  "Quads and n-gons (OFF, OBJ, PLY) are triangulated for the morph, with the same diagonals in every pose\n"
  "(a fan from the first corner that stays inside the face in all); the frames keep the input's faces.\n"
  "\n"
  "Keyframes: with K > 2 poses (the keys, read and checked as SOURCE and TARGET are), the morph follows one\n"
  "smooth (C1) path of the shape space through every key, key k at time k/(K-1) or at the k-th value of\n"
  "--key-times; times are over the whole path, t in [0, 1] (-n spreads the frames over it, --times picks\n"
  "them). The frame at a key's time is that key, in its own place. Two poses give the two-pose morph exactly.\n"
  "The methods linear and deformation-gradient take two poses only (no chaining), and --extrapolate too.\n"
  "\n"
  "options:\n";

const char* const help_tail =
  "\n"
  "Progress goes to stderr: a bar redrawn in place on a terminal, one line 'frame k/N done' otherwise.\n"
  "\n"
  "Files: every output is written into a private staging folder beside its final place and moved there only\n"
  "when all are complete; a failed or interrupted run (SIGINT, SIGTERM, SIGHUP) leaves no file and no change.\n"
  "An output that would overwrite an input, or two outputs of one name, are refused before any work.\n"
  "\n"
  "Metrics with keys: the relative edge-length errors are measured against the path's own lengths at t;\n"
  "the dihedral deviation against dihedral angles that go linearly, the shorter way round, from the key\n"
  "before t to the key after it (with two poses: from the source to the target, as always).\n"
  "\n"
  "Extrapolation: a time t outside [0, 1] continues the same straight line of the shape space beyond the\n"
  "source (t < 0) or the target (t > 1): every edge length changes at the same rate as from source to\n"
  "target, every face normal keeps turning along the same great circle at the same angular speed. An\n"
  "isometric pair stays isometric; otherwise a length soon reaches zero or a face's lengths no longer\n"
  "form a triangle, and such a time is refused with an error.\n"
  "\n"
  "examples:\n"
  "  isometric-morph strip_source.off strip_target.off -n 21 -o frames --metrics metrics.json\n"
  "  isometric-morph finger0.ply finger1.ply -n 41 -f glb -o anim   (then open anim/morph.glb in a viewer)\n"
  "  isometric-morph finger0.ply finger1.ply -n 41 -f none --viewer page --compare linear\n"
  "                                   (then open page/index.html in a browser)\n"
  "  isometric-morph key0.obj key1.obj key2.obj --key-times 0,0.3,1 -n 51 -f glb -o anim   (three keys)\n";

} // namespace isometric_morph_tool
