// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_H
#define CGAL_ISOMETRIC_MORPHING_H

/// \file Isometric_morphing.h
/// The umbrella header of the package: includes every public header.

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/Setup_cancelled.h>
#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/validation.h>
#include <CGAL/Isometric_morphing/polygon_faces.h>
#include <CGAL/Isometric_morphing/Dual_tree.h>
#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/parameters.h>
#include <CGAL/Isometric_morphing/Isometric_morph.h>
#include <CGAL/Isometric_morphing/isometric_morph_pose.h>
#include <CGAL/Isometric_morphing/morph_quality.h>
#include <CGAL/Isometric_morphing/generators.h>
#include <CGAL/Isometric_morphing/baselines.h>

#endif // CGAL_ISOMETRIC_MORPHING_H
