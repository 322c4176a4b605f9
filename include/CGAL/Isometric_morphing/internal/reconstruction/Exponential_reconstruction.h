// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_EXPONENTIAL_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_EXPONENTIAL_RECONSTRUCTION_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>

#include <Eigen/Core>

#include <sstream>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Reconstruction_method::exponential, the paper's algorithm: a vertex placed across a tree arc gets one
// candidate for every pair of candidates of the hinge's two endpoints, and ends at the mean of its candidates.
// The candidates of vertex x are candidates[first[x] .. first[x] + count[x]).
class Exponential_reconstruction : public Reconstruction_defaults
{
public:
  static constexpr Reconstruction_method method = Reconstruction_method::exponential;

  // Counts the candidates and lays them out; throws Candidate_budget_exceeded beyond the budget.
  explicit Exponential_reconstruction(const Reconstruction_input& input)
  {
    const Tree_walk& walk = input.walk;
    const double budget = input.candidate_budget;
    std::vector<std::size_t> count(walk.number_of_vertices, 0);
    double total = 0;
    for(const Root_placement& r : walk.roots) {
      count[r.a] = count[r.b] = count[r.c] = 1;
      total += 3;
    }
    std::vector<std::size_t> c_before(walk.steps.size());
    for(std::size_t i = 0; i < walk.steps.size(); ++i) {
      const Walk_step& s = walk.steps[i];
      const double added = double(count[s.u]) * double(count[s.v]);
      total += added;
      if(total > budget) {
        std::ostringstream why;
        why << "the exponential method needs more than its budget of " << budget
            << " candidate positions on this mesh (" << walk.steps.size() << " tree arcs); raise the budget, or "
            << "use the tree or average method";
        throw Candidate_budget_exceeded(why.str());
      }
      c_before[i] = count[s.c];
      count[s.c] += std::size_t(added);
    }
    m_first.assign(walk.number_of_vertices, 0);
    std::size_t offset = 0;
    for(std::size_t x = 0; x < walk.number_of_vertices; ++x) {
      m_first[x] = offset;
      offset += count[x];
    }
    m_count = count;
    // Replay the counts to know how many candidates u and v have when each arc is crossed.
    std::vector<std::size_t> now(walk.number_of_vertices, 0);
    for(const Root_placement& r : walk.roots) now[r.a] = now[r.b] = now[r.c] = 1;
    for(std::size_t i = 0; i < walk.steps.size(); ++i) {
      const Walk_step& s = walk.steps[i];
      m_steps.push_back({m_first[s.u], now[s.u], m_first[s.v], now[s.v], m_first[s.c] + c_before[i], m_first[s.o]});
      now[s.c] += now[s.u] * now[s.v];
    }
  }

  std::size_t number_of_candidates(std::size_t x) const { return m_count[x]; }

  void positions(const Tree_walk& walk, const World_placement&, const Path_point& x,
                 std::vector<Eigen::Vector3d>& p) const
  {
    thread_local std::vector<Eigen::Vector3d> candidate;
    candidate.resize(m_first.empty() ? 0 : m_first.back() + m_count.back());
    for(const Root_placement& r : walk.roots)
      Hinge_step::place_root(r, x, candidate[m_first[r.a]], candidate[m_first[r.b]], candidate[m_first[r.c]]);
    for(std::size_t i = 0; i < walk.steps.size(); ++i) {
      const Candidate_step& c = m_steps[i];
      const Eigen::Vector3d& n = x.normals[i];
      std::size_t out = c.c_first;
      for(std::size_t a = 0; a < c.u_count; ++a)
        for(std::size_t b = 0; b < c.v_count; ++b)
          candidate[out++] = Hinge_step::place<Hinge_step::Hinge::measured>(
            walk.steps[i], n, candidate[c.u_first + a], candidate[c.v_first + b], candidate[c.o_first], x);
    }
    p.assign(p.size(), Eigen::Vector3d::Zero());
    for(std::size_t v = 0; v < p.size(); ++v) {
      for(std::size_t i = 0; i < m_count[v]; ++i) p[v] += candidate[m_first[v] + i];
      p[v] /= double(m_count[v]);
    }
  }

private:
  // A step combines the u_count first candidates of u with the v_count first of v into u_count * v_count new
  // candidates of c.
  struct Candidate_step
  {
    std::size_t u_first, u_count, v_first, v_count, c_first, o_first;
  };

  std::vector<Candidate_step> m_steps;
  std::vector<std::size_t> m_first, m_count;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_EXPONENTIAL_RECONSTRUCTION_H
