// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_POSE_H
#define CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_POSE_H

#include <CGAL/Isometric_morphing/Isometric_morph.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/property_map/property_map.hpp>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

writes the pose at time `t` of the morph of `mesh` from the pose `source` to the pose `target` into `output`: the
same as `Isometric_morph<TriangleMesh, GeomTraits>(mesh, source, target, np).pose_at(t, output)`, for one frame.
For several frames of one pair, build the `Isometric_morph` once: its constructor does all the per-pair work.
\tparam SourcePointMap, TargetPointMap models of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`
\tparam OutputPointMap a model of `WritablePropertyMap` from vertices to `GeomTraits::Point_3`, indexed by the
vertex descriptors of `mesh` (see `Isometric_morph::pose_at()`)
\tparam NamedParameters a sequence of named parameters (`parameters`): those of `Isometric_morph`'s constructor
\param mesh the mesh structure
\param source the source pose (time 0)
\param target the target pose (time 1)
\param t the time of the pose (outside \f$ [0, 1] \f$ it extrapolates)
\param output where the pose is written, for every vertex
\param np an optional sequence of named parameters: those of `Isometric_morph`'s constructor; `GeomTraits` is the
type of `geom_traits` if given, the kernel of the points of `source` otherwise
\throws Invalid_input, Candidate_budget_exceeded as `Isometric_morph`'s constructor and `Isometric_morph::pose_at()`
*/
template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class OutputPointMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
void isometric_morph_pose(const TriangleMesh& mesh, SourcePointMap source, TargetPointMap target, double t,
                          OutputPointMap output, const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::Kernel_traits<typename boost::property_traits<SourcePointMap>::value_type>::Kernel
    Kernel_of_source;
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t, NamedParameters,
                                                             Kernel_of_source>::type Geom_traits;
  Isometric_morph<TriangleMesh, Geom_traits>(mesh, source, target, np).pose_at(t, output);
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_ISOMETRIC_MORPH_POSE_H
