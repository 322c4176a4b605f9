// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_RECONSTRUCTION_INTERFACE_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_RECONSTRUCTION_INTERFACE_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/Setup_progress.h>
#include <CGAL/Isometric_morphing/internal/Shape_path.h>
#include <CGAL/Isometric_morphing/internal/World_placement.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Tree_walk.h>

#include <CGAL/assertions.h>
#include <CGAL/use.h>

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// What a reconstruction is built from. It keeps no reference to it: the walk and the placement are passed again
// with every frame.
struct Reconstruction_input
{
  const Tree_walk& walk;
  const World_placement& placement;
  const Shape_path& path;
  const std::vector<std::vector<Eigen::Vector3d> >& key_positions;  // world coordinates, by key, then vertex index
  double candidate_budget;
  std::size_t refinement_iterations;
  double refinement_tolerance;
  double bending_weight;
  std::size_t number_of_threads;  // for the setup: the Gauss-Newton anchors, refined's rotations beside its factor
  const Setup_progress& progress;  // where a long setup checks in (it throws Setup_cancelled when asked to stop)

  // The share of the reconstruction's own setup that is done, in [0, 1], reported as a share of the whole.
  void report(double done) const { progress.report(share_before + (1 - share_before) * done); }
  static constexpr double share_before = 0.1;  // the checks, the trees and the path: the setup before this
};

// The accessors of a reconstruction that most methods answer alike.
struct Reconstruction_defaults
{
  bool uses_exact_walk() const { return false; }
  std::size_t number_of_factorizations() const { return 0; }
  std::size_t number_of_candidates(std::size_t) const { return 1; }
};

#ifdef DOXYGEN_RUNNING
/*!
\cgalConcept

A reconstruction turns a point of the shape path into the positions of the vertices in the canonical frame of
their components: one class per `Reconstruction_method` value, in a header of this folder. `Isometric_morph`
builds the class of its method once, in place (it need not be movable), and calls `positions()` for every
frame, from any number of threads at once.

Adding a method: its value and name in `Reconstruction_method.h`, one header with its class, and the class in
the list `Reconstructions` of `internal/Morph_pipeline.h`; `Reconstruction_registry` checks at compile time that
every value but `automatic` has exactly one class.

\cgalHasModel `Polygon_reconstruction` (Polygon_reconstruction.h)
\cgalHasModel `Tree_reconstruction`, `Average_reconstruction` (Face_copy_walk.h)
\cgalHasModel `Exponential_reconstruction` (Exponential_reconstruction.h)
\cgalHasModel `Least_squares_reconstruction<SolverTraits>` (Least_squares_reconstruction.h)
\cgalHasModel `Refined_reconstruction<SolverTraits>` (Refined_reconstruction.h)
\cgalHasModel `Gauss_newton_reconstruction<SolverTraits>` (Gauss_newton_reconstruction.h)
*/
class IsometricMorphReconstruction
{
public:
  /// the method it implements
  static constexpr Reconstruction_method method;

  /// does all the per-morph work. It may throw `Invalid_input`; a long setup reports its advancement with
  /// `input.report()` and checks in with `input.progress`, which throws `Setup_cancelled` when asked to stop.
  explicit IsometricMorphReconstruction(const Reconstruction_input& input);

  /// writes into `p` (sized, not cleared) the position of every vertex at the path point `x`, in the canonical
  /// frame of its component; `const` and thread-safe
  void positions(const Tree_walk& walk, const World_placement& placement, const Path_point& x,
                 std::vector<Eigen::Vector3d>& p) const;

  /// whether the frames are the exact walk's (`Reconstruction_defaults`: false)
  bool uses_exact_walk() const;
  /// how many sparse matrices were factored (`Reconstruction_defaults`: 0)
  std::size_t number_of_factorizations() const;
  /// the number of candidate positions of a vertex (`Reconstruction_defaults`: 1)
  std::size_t number_of_candidates(std::size_t vertex) const;
};
#endif

// The list of reconstruction classes and the one place that picks the class of a method: the one whose
// `method` it is. Every value but `automatic` (resolved before, to a method) has exactly one class: checked at
// compile time.
template <class... Methods>
struct Reconstruction_registry
{
  typedef std::variant<Methods...> Variant;

  static constexpr bool has_one_class_per_method()
  {
    for(int m = 0; m < int(Reconstruction_method::automatic); ++m)
      if(((Methods::method == Reconstruction_method(m) ? 1 : 0) + ...) != 1) return false;
    return true;
  }
  static_assert(has_one_class_per_method(),
                "every Reconstruction_method value but automatic needs exactly one class in the registry");

  static void emplace(std::optional<Variant>& reconstruction, Reconstruction_method method,
                      const Reconstruction_input& input)
  {
    const bool found =
      ((method == Methods::method && (reconstruction.emplace(std::in_place_type<Methods>, input), true)) || ...);
    CGAL_assertion(found);  // has_one_class_per_method() holds, and `automatic` was resolved
    CGAL_USE(found);
  }
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_RECONSTRUCTION_INTERFACE_H
