// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INVALID_INPUT_H
#define CGAL_ISOMETRIC_MORPHING_INVALID_INPUT_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingValidation

is thrown when the input meshes or poses are not what the requested algorithm needs
(not a triangle mesh, different connectivity, degenerate faces, not a triangulated polygon, ...).
`what()` says what is wrong and where (face and vertex indices in iteration order).
Programmer errors are checked with `CGAL_precondition` instead.
*/
class Invalid_input : public std::runtime_error
{
public:
  /// constructs the exception with its message.
  explicit Invalid_input(const std::string& message) : std::runtime_error(message) {}
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INVALID_INPUT_H
