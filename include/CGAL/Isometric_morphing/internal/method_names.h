// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_METHOD_NAMES_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_METHOD_NAMES_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>

#include <optional>
#include <string>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Returns the method named `name` (as method_name() spells it), or an empty optional: the tool's --method.
inline std::optional<Reconstruction_method> method_from_name(const std::string& name)
{
  for(int m = 0; m <= int(Reconstruction_method::automatic); ++m)  // `automatic` is the last value
    if(name == method_name(Reconstruction_method(m)))
      return Reconstruction_method(m);
  return std::nullopt;
}

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_METHOD_NAMES_H
