// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_RECONSTRUCTION_H

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_fit.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Isometric_energy_terms.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Refined_fit.h>

#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Reconstruction_method::gauss_newton (documented there): the refined method's frame or the least-squares fit
// of the walk's copies, whichever has the lower isometric energy E, moved to a lower E by the Gauss-Newton fit.
// Where the refined method is exact (E = 0 along the whole line) its frame is returned as it is.
class Gauss_newton_reconstruction : public Reconstruction_defaults
{
  typedef Eigen::Vector3d Vector3;

public:
  static constexpr Reconstruction_method method = Reconstruction_method::gauss_newton;

  explicit Gauss_newton_reconstruction(const Reconstruction_input& input) : m_refined(input)
  {
    if(!(std::isfinite(input.bending_weight) && input.bending_weight >= 0))
      throw Invalid_input("the bending weight must be a finite number of at least 0, got " +
                          number_text(input.bending_weight));
    if(m_refined.uses_exact_walk()) return;
    // Its energy's targets are the line's (Isometric_energy_terms): not yet a path through more keys.
    if(input.key_positions.size() != 2)
      throw Invalid_input("the Gauss-Newton method morphs two poses only, not " +
                          std::to_string(input.key_positions.size()) + " keys: choose another method");
    m_terms.emplace(input.walk.face_vertices, input.key_positions.front(), input.key_positions.back());
    Gauss_newton_options options;
    options.bending_weight = input.bending_weight;
    try {
      m_fit.emplace(input.walk.number_of_vertices, m_terms->edge_ends, m_terms->hinges, m_terms->mean_lengths(),
                    options);
    } catch(const Gauss_newton_failure& failure) {
      throw Invalid_input(std::string("the Gauss-Newton method cannot be set up: ") + failure.what());
    }
  }

  bool uses_exact_walk() const { return m_refined.uses_exact_walk(); }
  // The edge-vector fit's and, where the walk is not exact, the preconditioner's.
  std::size_t number_of_factorizations() const { return m_refined.number_of_factorizations() + (m_fit ? 1 : 0); }

  void positions(const Tree_walk& walk, const World_placement& placement, const Path_point& x,
                 std::vector<Vector3>& p) const
  {
    const double t = x.t;
    m_refined.positions(walk, placement, x, p);
    if(!m_fit) return;  // exact
    thread_local std::vector<double> lengths, angles;
    thread_local std::vector<Vector3> copies_fit, targets;
    lengths = m_terms->lengths_at(t);
    angles = m_terms->angles_at(t);
    copies_fit.assign(p.size(), Vector3::Zero());
    m_refined.face_copy_fit().fit_copies(walk, x, targets, copies_fit);
    if(m_fit->energy(lengths, angles, copies_fit) < m_fit->energy(lengths, angles, p))
      p.swap(copies_fit);
    try {
      m_fit->fit(lengths, angles, p);
    } catch(const Gauss_newton_failure& failure) {
      throw Invalid_input("the Gauss-Newton method fails at t = " + number_text(t) + ": " + failure.what());
    }
  }

private:
  static std::string number_text(double x) { return (std::ostringstream() << x).str(); }

  Refined_fit m_refined;
  std::optional<Isometric_energy_terms> m_terms;  // where the walk is not exact
  std::optional<Gauss_newton_fit> m_fit;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_RECONSTRUCTION_H
