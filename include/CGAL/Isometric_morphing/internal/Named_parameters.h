// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_NAMED_PARAMETERS_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_NAMED_PARAMETERS_H

// The package's named parameters, in CGAL's convention (CGAL/Named_function_parameters.h). CGAL 5.5 lists every
// named parameter in one header of its own (STL_Extension/internal/parameters_interface.h), which a package outside
// CGAL cannot extend; so ours are a class derived from CGAL's `Named_function_parameters` that has CGAL's
// chaining member functions (`.geom_traits(k)`, `.vertex_point_map(m)`, ...) and ours, and CGAL's
// `choose_parameter()` / `get_parameter()` read both. The list of settings is
// CGAL_ISOMETRIC_MORPHING_SETTINGS in parameters.h.

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;
  typedef Named_parameters<T, Tag, Base> self;
  using Cgal_parameters::Cgal_parameters;

  // CGAL's parameters, returning this class so that the package's can follow them.
#define CGAL_add_named_parameter(X, Y, Z)                                                                            \
  template <class K>                                                                                                 \
  Named_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const                                                \
  {                                                                                                                  \
    return Named_parameters<K, CGAL::internal_np::X, self>(k, *this);                                                \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

  // The package's parameters.
#define CGAL_ISOMETRIC_MORPHING_MEMBER(name, type, default_value)                                                    \
  template <class K>                                                                                                 \
  Named_parameters<K, internal_np::name##_t, self> name(const K& k) const                                            \
  {                                                                                                                  \
    return Named_parameters<K, internal_np::name##_t, self>(k, *this);                                               \
  }
  CGAL_ISOMETRIC_MORPHING_SETTINGS(CGAL_ISOMETRIC_MORPHING_MEMBER)
#undef CGAL_ISOMETRIC_MORPHING_MEMBER
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_NAMED_PARAMETERS_H
