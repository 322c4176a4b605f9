// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_PARAMETERS_H
#define CGAL_ISOMETRIC_MORPHING_PARAMETERS_H

/// \file parameters.h
/// The named parameters of `Isometric_morph` and `isometric_morph_pose()`.

#include <CGAL/Isometric_morphing/Reconstruction_method.h>

#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <functional>

#ifndef DOXYGEN_RUNNING
// The package's settings: name, value type, default. Adding one is one line here (and its entry in the
// \cgalNamedParamsBegin blocks of Isometric_morph.h); it then has a named parameter `name(value)` and a field
// `name` in internal::Settings, which the morph reads. `face_descriptor` is the mesh's.
#define CGAL_ISOMETRIC_MORPHING_SETTINGS(X)                                                                          \
  X(reconstruction_method, Reconstruction_method, Reconstruction_method::automatic)                                  \
  X(root_face, face_descriptor, boost::graph_traits<TriangleMesh>::null_face())                                      \
  X(candidate_budget, double, ::CGAL::Isometric_morphing::defaults::candidate_budget)                                \
  X(refinement_iterations, std::size_t, ::CGAL::Isometric_morphing::defaults::refinement_iterations)                  \
  X(refinement_tolerance, double, ::CGAL::Isometric_morphing::defaults::refinement_tolerance)                        \
  X(bending_weight, double, ::CGAL::Isometric_morphing::defaults::bending_weight)                                    \
  X(number_of_threads, std::size_t, ::CGAL::Isometric_morphing::defaults::number_of_threads)
#endif

namespace CGAL {
namespace Isometric_morphing {

/// \ingroup PkgIsometricMorphingRef
/// The default values of the package's named parameters (see `parameters`), in one place: the morph reads them
/// when a parameter is not given, and the tool's options and `--help` show them.
namespace defaults {
/// of `candidate_budget()`: the largest number of candidate positions of the exponential method
constexpr double candidate_budget = 1e7;
/// of `refinement_iterations()`: local/global iterations of the refined method
constexpr std::size_t refinement_iterations = 1;
/// of `refinement_tolerance()`: the refined method stops when an iteration lowers its energy by less than this fraction
constexpr double refinement_tolerance = 1e-3;
/// of `bending_weight()`: the weight of the dihedral angles against the edge lengths in the isometric energy
constexpr double bending_weight = 0.1;
/// of `number_of_threads()`
constexpr std::size_t number_of_threads = 1;
} // namespace defaults

#ifndef DOXYGEN_RUNNING
namespace internal_np {
// The tags, as CGAL's in CGAL::internal_np.
#define CGAL_ISOMETRIC_MORPHING_TAG(name, type, default_value) enum name##_t { name };
CGAL_ISOMETRIC_MORPHING_SETTINGS(CGAL_ISOMETRIC_MORPHING_TAG)
#undef CGAL_ISOMETRIC_MORPHING_TAG
} // namespace internal_np
#endif

} // namespace Isometric_morphing
} // namespace CGAL

#include <CGAL/Isometric_morphing/internal/Named_parameters.h>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

The named parameters of the package, in CGAL's convention: `parameters::reconstruction_method(m)`, `root_face(f)`,
`candidate_budget(b)`, `refinement_iterations(n)`, `refinement_tolerance(r)`, `bending_weight(w)` and
`number_of_threads(n)`, and all of CGAL's (`geom_traits(k)`, `vertex_point_map(m)`, ...), chained in any order,
for example
`parameters::reconstruction_method(Reconstruction_method::tree).geom_traits(k)`. Each function that takes them
lists those it reads in its table of optional named parameters. CGAL's own `CGAL::parameters` are accepted too, but
the package's cannot be chained after them, since CGAL 5.5 does not let a package outside CGAL add named
parameters to its class.
*/
namespace parameters {

#ifndef DOXYGEN_RUNNING
#define CGAL_ISOMETRIC_MORPHING_FUNCTION(name, type, default_value)                                                  \
  template <class K>                                                                                                 \
  internal::Named_parameters<K, internal_np::name##_t> name(const K& k)                                              \
  {                                                                                                                  \
    return internal::Named_parameters<K, internal_np::name##_t>(k);                                                  \
  }
CGAL_ISOMETRIC_MORPHING_SETTINGS(CGAL_ISOMETRIC_MORPHING_FUNCTION)
#undef CGAL_ISOMETRIC_MORPHING_FUNCTION

#define CGAL_add_named_parameter(X, Y, Z)                                                                            \
  template <class K>                                                                                                 \
  internal::Named_parameters<K, CGAL::internal_np::X> Z(const K& k)                                                  \
  {                                                                                                                  \
    return internal::Named_parameters<K, CGAL::internal_np::X>(k);                                                   \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

using CGAL::parameters::default_values;
#endif

} // namespace parameters

#ifndef DOXYGEN_RUNNING
namespace internal {

// The package's settings read from named parameters, each at its default when not given.
template <class TriangleMesh>
struct Settings
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;

#define CGAL_ISOMETRIC_MORPHING_FIELD(name, type, default_value) type name = default_value;
  CGAL_ISOMETRIC_MORPHING_SETTINGS(CGAL_ISOMETRIC_MORPHING_FIELD)
#undef CGAL_ISOMETRIC_MORPHING_FIELD
  std::function<bool(double)> callback;  // CGAL's `callback`: told the setup's advancement, false stops it

  template <class NamedParameters>
  explicit Settings(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
#define CGAL_ISOMETRIC_MORPHING_READ(name, type, default_value)                                                      \
    name = type(choose_parameter(get_parameter(np, internal_np::name), name));
    CGAL_ISOMETRIC_MORPHING_SETTINGS(CGAL_ISOMETRIC_MORPHING_READ)
#undef CGAL_ISOMETRIC_MORPHING_READ
    callback = choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
  }
};

} // namespace internal
#endif

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_PARAMETERS_H
