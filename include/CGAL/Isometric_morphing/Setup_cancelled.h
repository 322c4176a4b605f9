// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_SETUP_CANCELLED_H
#define CGAL_ISOMETRIC_MORPHING_SETUP_CANCELLED_H

#include <stdexcept>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

is thrown by the constructors of `Isometric_morph` when the `callback` named parameter returned `false`: the
setup stopped and no morph was made.
*/
class Setup_cancelled : public std::runtime_error
{
public:
  /// constructs the exception.
  Setup_cancelled() : std::runtime_error("the morph's setup was cancelled by its callback") {}
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_SETUP_CANCELLED_H
