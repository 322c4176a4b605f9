// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_RECONSTRUCTION_METHOD_H
#define CGAL_ISOMETRIC_MORPHING_RECONSTRUCTION_METHOD_H

/// \file Reconstruction_method.h
/// The reconstruction methods of `Isometric_morph`, their printed names, and the exponential method's budget exception.

#include <ostream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingReconstruction

The ways a shape-space point is turned back into vertex positions. All of them walk a spanning tree of the dual
graph per connected component, placing each face from its parent across their shared edge (the hinge) with the
interpolated lengths and normal.
*/
enum class Reconstruction_method
{
  /// the exact method of Theorem 1 for triangulated 3D polygons: the dual graph is a tree, every vertex is
  /// placed once, uniquely, \f$ \Theta(n) \f$ per frame. The input must pass `check_triangulated_polygon()`.
  polygon,
  /// walks the minimum spanning tree of the dual (arc weight: change of dihedral angle between the poses),
  /// every face placed as an exact triangle from its parent's copy of the hinge; each vertex takes the first
  /// position the walk gives it. \f$ \Theta(n) \f$ per frame.
  tree,
  /// the same walk, each vertex at the mean of the copies of its incident faces (the paper's averaging with one
  /// candidate per incident face). \f$ \Theta(n) \f$ per frame.
  average,
  /// the paper's algorithm: a vertex placed across a tree arc gets one candidate for every pair of candidates
  /// of the hinge's two endpoints, and ends at the mean of all its candidates. Exponential in the worst case;
  /// the number of candidates is bounded by the named parameter `candidate_budget`.
  exponential,
  /// beyond the paper: every face gets a target triangle from the shape-space point (the interpolated lengths
  /// and normal, its in-plane orientation from the tree walk), and the vertex positions are the least-squares
  /// fit of all faces' edge vectors at once. The system matrix depends on the mesh only: it is factored once
  /// (sparse Cholesky), and a frame costs the walk and one back-substitution.
  least_squares,
  /// beyond the paper, the default for meshes that are not triangulated polygons. Where the walk's copies fit
  /// together exactly (the shape-space line is realised: a triangulated polygon, a rigid motion, a folding;
  /// tested once, at setup) it is `least_squares`, and exact. Elsewhere every face gets its own target: its
  /// shape interpolated linearly between its source and target shapes, turned by its own rotation from source
  /// to target interpolated by slerp in the world. These targets do not drift along a tree, so neighbours agree
  /// to first order; their least-squares fit (one back-substitution) is the start. Local and global steps then
  /// lower \f$ E = \sum_f \sum_{ij \in f} |x_j - x_i - R_f e_{ij}|^2 \f$ over positions \f$ x \f$ and face
  /// rotations \f$ R_f \f$, \f$ e_{ij} \f$ the edges of the face's target: the local step fits each
  /// \f$ R_f \f$ to the current positions (in closed form), the global step refits the positions (the same
  /// factorization). It stops when \f$ E \f$ drops by less than a relative tolerance, or after an iteration
  /// budget (the named parameters `refinement_tolerance` and `refinement_iterations` of `Isometric_morph`).
  refined,
  /// beyond the paper: minimizes the isometric energy of each frame,
  /// \f$ E(x) = \sum_e r_e^2 + w^2 \sum_h (\theta_h(x) - \Theta_h(t))^2 \f$ (\f$ r_e \f$ the relative error of
  /// the edge length against the interpolated one, \f$ \theta_h \f$ the signed dihedral angle of an interior
  /// edge, \f$ \Theta_h(t) \f$ its interpolation, \f$ w \f$ the named parameter `bending_weight` of `Isometric_morph`), by
  /// Levenberg-Marquardt steps solved inexactly by preconditioned conjugate gradients. A frame starts from the
  /// better by \f$ E \f$ of the `refined` and `least_squares` frames plus a correction that the constructor
  /// computes once: long fits at 7 anchor times \f$ k/8 \f$, each started from the anchors already fitted,
  /// interpolated smoothly in \f$ t \f$; a frame whose start is within 1.1x of the minimum's \f$ E \f$
  /// estimated from the anchors takes no step. Through more than two keys the targets are the keyframe path's
  /// (its C1 curves of lengths and of dihedral angles through the keys), every segment between two keys has its
  /// 7 anchors, and the correction is zero at the keys. Where `refined` is exact it is `refined`. Slower than
  /// `refined`, with a setup of seconds on large meshes, and more isometric: see the manual's section on this
  /// method.
  gauss_newton,
  /// `polygon` when the input is a triangulated polygon (`is_triangulated_polygon()`), `refined` otherwise.
  /// (The last value: a new method goes before it.)
  automatic
};

/*!
\ingroup PkgIsometricMorphingReconstruction

returns the name of `method` as the command-line tool spells it ("polygon", "tree", "average", "exponential",
"least-squares", "refined", "gauss-newton", "auto").
*/
inline const char* method_name(Reconstruction_method method)
{
  switch(method) {
  case Reconstruction_method::polygon: return "polygon";
  case Reconstruction_method::tree: return "tree";
  case Reconstruction_method::average: return "average";
  case Reconstruction_method::exponential: return "exponential";
  case Reconstruction_method::least_squares: return "least-squares";
  case Reconstruction_method::refined: return "refined";
  case Reconstruction_method::gauss_newton: return "gauss-newton";
  case Reconstruction_method::automatic: return "auto";
  }
  return "unknown";
}

/*!
\ingroup PkgIsometricMorphingReconstruction

writes the name of `method` to `out`.
*/
inline std::ostream& operator<<(std::ostream& out, Reconstruction_method method) { return out << method_name(method); }

/*!
\ingroup PkgIsometricMorphingReconstruction

is thrown by the exponential method when the candidate positions would exceed the budget.
*/
class Candidate_budget_exceeded : public std::runtime_error
{
public:
  /// constructs the exception with its message.
  explicit Candidate_budget_exceeded(const std::string& message) : std::runtime_error(message) {}
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_RECONSTRUCTION_METHOD_H
