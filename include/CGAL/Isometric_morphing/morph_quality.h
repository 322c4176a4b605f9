// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_MORPH_QUALITY_H
#define CGAL_ISOMETRIC_MORPHING_MORPH_QUALITY_H

#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

The relative edge-length error of a frame against the lengths the shape space prescribes,
\f$ l^*_e(t) = (1-t)\, l_e(S_0) + t\, l_e(S_1) \f$.
*/
struct Length_error
{
  /// \f$ \sqrt{\mathrm{mean}_e \left( (l_e(S(t)) - l^*_e(t)) / l^*_e(t) \right)^2} \f$
  double rms = 0;
  /// \f$ \max_e |l_e(S(t)) - l^*_e(t)| / l^*_e(t) \f$
  double max = 0;
};

/*!
\ingroup PkgIsometricMorphingRef

returns the relative edge-length errors of the frame `frame_points` at time `t` of the morph from `source_points` to `target_points`,
all three vertex point maps of `mesh` (the metric of the package's quality tables).
*/
template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class FramePointMap, class GeomTraits>
Length_error relative_length_error(const TriangleMesh& mesh, SourcePointMap source_points, TargetPointMap target_points,
                                   double t, FramePointMap frame_points, const GeomTraits& gt)
{
  auto length = [&](auto vpm, auto e) {
    const auto h = halfedge(e, mesh);
    return (internal::to_vector3(get(vpm, target(h, mesh)), gt) - internal::to_vector3(get(vpm, source(h, mesh)), gt))
      .norm();
  };
  Length_error error;
  double sum_of_squares = 0;
  std::size_t count = 0;
  for(auto e : edges(mesh)) {
    const double expected = interpolate_length(length(source_points, e), length(target_points, e), t);
    const double relative = std::abs(length(frame_points, e) - expected) / expected;
    sum_of_squares += relative * relative;
    error.max = std::max(error.max, relative);
    ++count;
  }
  error.rms = count == 0 ? 0 : std::sqrt(sum_of_squares / count);
  return error;
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_MORPH_QUALITY_H
