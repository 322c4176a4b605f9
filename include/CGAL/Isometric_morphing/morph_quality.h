// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_MORPH_QUALITY_H
#define CGAL_ISOMETRIC_MORPHING_MORPH_QUALITY_H

#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/mesh_access.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingQuality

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
\ingroup PkgIsometricMorphingQuality

returns, for every edge in the order of `edges(mesh)`, the relative length error
\f$ |l_e(S(t)) - l^*_e(t)| / l^*_e(t) \f$ of the frame `frame_points` at time `t` of the morph from
`source_points` to `target_points`, all three vertex point maps of `mesh`.
*/
template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class FramePointMap, class GeomTraits>
std::vector<double> relative_length_errors(const TriangleMesh& mesh, SourcePointMap source_points,
                                           TargetPointMap target_points, double t, FramePointMap frame_points,
                                           const GeomTraits& gt)
{
  auto length = [&](auto vpm, auto e) {
    const auto h = halfedge(e, mesh);
    return (internal::to_eigen(get(vpm, target(h, mesh)), gt) - internal::to_eigen(get(vpm, source(h, mesh)), gt))
      .norm();
  };
  std::vector<double> errors;
  errors.reserve(edges(mesh).size());
  for(auto e : edges(mesh)) {
    const double expected = interpolate_length(length(source_points, e), length(target_points, e), t);
    errors.push_back(std::abs(length(frame_points, e) - expected) / expected);
  }
  return errors;
}

/*!
\ingroup PkgIsometricMorphingQuality

returns the RMS and the maximum of per-edge relative errors.
*/
inline Length_error summarize(const std::vector<double>& errors)
{
  Length_error error;
  double sum_of_squares = 0;
  for(double e : errors) {
    sum_of_squares += e * e;
    error.max = std::max(error.max, e);
  }
  error.rms = errors.empty() ? 0 : std::sqrt(sum_of_squares / double(errors.size()));
  return error;
}

/*!
\ingroup PkgIsometricMorphingQuality

returns the relative edge-length errors of the frame `frame_points` at time `t` of the morph from `source_points`
to `target_points`, all three vertex point maps of `mesh` (the metric of the package's quality tables).
*/
template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class FramePointMap, class GeomTraits>
Length_error relative_length_error(const TriangleMesh& mesh, SourcePointMap source_points, TargetPointMap target_points,
                                   double t, FramePointMap frame_points, const GeomTraits& gt)
{
  return summarize(relative_length_errors(mesh, source_points, target_points, t, frame_points, gt));
}

/*!
\ingroup PkgIsometricMorphingQuality

returns the mean dihedral deviation of the frame `frame_points` at time `t`, in degrees: the mean over interior
edges of \f$ |\theta_e(S(t)) - \theta^*_e(t)| \f$ wrapped to \f$ [0, \pi] \f$, where \f$ \theta_e \f$ is
`signed_dihedral_angle()` and \f$ \theta^*_e(t) \f$ goes from \f$ \theta_e(S_0) \f$ to \f$ \theta_e(S_1) \f$
linearly, the shorter way round. 0 for a mesh without interior edges.
*/
template <class TriangleMesh, class SourcePointMap, class TargetPointMap, class FramePointMap, class GeomTraits>
double mean_dihedral_deviation(const TriangleMesh& mesh, SourcePointMap source_points, TargetPointMap target_points,
                               double t, FramePointMap frame_points, const GeomTraits& gt)
{
  double sum = 0;
  std::size_t count = 0;
  for(auto e : edges(mesh)) {
    if(CGAL::is_border(e, mesh)) continue;
    const double theta0 = signed_dihedral_angle(mesh, source_points, e, gt);
    const double change = std::remainder(signed_dihedral_angle(mesh, target_points, e, gt) - theta0, 2 * CGAL_PI);
    const double expected = theta0 + t * change;
    sum += std::abs(std::remainder(signed_dihedral_angle(mesh, frame_points, e, gt) - expected, 2 * CGAL_PI));
    ++count;
  }
  return count == 0 ? 0 : sum / double(count) * 180.0 / CGAL_PI;
}

/*!
\ingroup PkgIsometricMorphingQuality

The quality figures of a sequence of frames, as defined in the package's quality tables: the means are taken over
the interior frames (\f$ 0 < t < 1 \f$), the maximum over all frames.
*/
struct Sequence_quality
{
  /// mean over the interior frames of the relative edge-length RMS error
  double mean_rms = 0;
  /// largest relative edge-length error of any edge in any frame
  double max = 0;
  /// mean over the interior frames of the mean dihedral deviation, in degrees
  double mean_dihedral_deviation = 0;
  /// mean time of one `pose_at()` call, in seconds
  double seconds_per_frame = 0;
};

/*!
\ingroup PkgIsometricMorphingQuality

computes `frames` frames at \f$ t = k / (\mathrm{frames} - 1) \f$ with `morph.pose_at()` and returns their quality.
`Morph` is any class with `pose_at(double t, OutputPointMap map) const` writing `GeomTraits::Point_3` into a
writable vertex point map: `Isometric_morph`, or the baselines.
\pre `frames >= 2`
*/
template <class TriangleMesh, class Morph, class SourcePointMap, class TargetPointMap, class GeomTraits>
Sequence_quality sequence_quality(const TriangleMesh& mesh, const Morph& morph, SourcePointMap source_points,
                                  TargetPointMap target_points, std::size_t frames, const GeomTraits& gt)
{
  CGAL_precondition(frames >= 2);
  auto frame = get(CGAL::dynamic_vertex_property_t<typename GeomTraits::Point_3>(), mesh);
  Sequence_quality quality;
  std::size_t interior = 0;
  for(std::size_t k = 0; k < frames; ++k) {
    const double t = double(k) / double(frames - 1);
    const auto start = std::chrono::steady_clock::now();
    morph.pose_at(t, frame);
    quality.seconds_per_frame += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Length_error error = relative_length_error(mesh, source_points, target_points, t, frame, gt);
    quality.max = std::max(quality.max, error.max);
    if(k == 0 || k + 1 == frames) continue;
    quality.mean_rms += error.rms;
    quality.mean_dihedral_deviation += mean_dihedral_deviation(mesh, source_points, target_points, t, frame, gt);
    ++interior;
  }
  quality.seconds_per_frame /= double(frames);
  if(interior > 0) {
    quality.mean_rms /= double(interior);
    quality.mean_dihedral_deviation /= double(interior);
  }
  return quality;
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_MORPH_QUALITY_H
