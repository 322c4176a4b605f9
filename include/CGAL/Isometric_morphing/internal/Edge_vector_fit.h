// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_EDGE_VECTOR_FIT_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_EDGE_VECTOR_FIT_H

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/internal/Sparse_factorization.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The least-squares fit of vertex positions x to target vectors of directed edges:
//   minimize  sum over edges k = (i -> j) of |x_j - x_i - e_k|^2,  with x fixed at some pinned vertices.
// The normal equations' matrix (a graph Laplacian) depends on the edges only: it is factored once, by the
// constructor, by the sparse solver (Sparse_factorization.h); each fit is then one solve with three right-hand
// sides. One pinned vertex per connected component removes the translations, the only gauge freedom.
template <class SolverTraits = Default_solver_traits>
class Edge_vector_fit
{
public:
  typedef Eigen::Vector3d Vector3;
  typedef std::array<std::uint32_t, 2> Edge;  // (i, j): the target is x_j - x_i

  Edge_vector_fit() = default;

  Edge_vector_fit(std::size_t number_of_vertices, const std::vector<Edge>& edges, const std::vector<std::uint32_t>& pinned)
    : m_edges(edges), m_free_index(number_of_vertices, not_free)
  {
    std::vector<bool> is_pinned(number_of_vertices, false);
    for(std::uint32_t v : pinned) is_pinned[v] = true;
    std::uint32_t n = 0;
    for(std::size_t v = 0; v < number_of_vertices; ++v)
      if(!is_pinned[v]) m_free_index[v] = n++;

    std::vector<Eigen::Triplet<double> > entries;
    entries.reserve(4 * edges.size());
    for(const Edge& e : edges) {
      const std::uint32_t i = m_free_index[e[0]], j = m_free_index[e[1]];
      if(i != not_free) entries.emplace_back(i, i, 1.0);
      if(j != not_free) entries.emplace_back(j, j, 1.0);
      if(i != not_free && j != not_free) {
        entries.emplace_back(i, j, -1.0);
        entries.emplace_back(j, i, -1.0);
      }
    }
    if(n == 0)
      return;  // every vertex pinned: nothing to solve
    ++m_factorizations;
    // A component without a pinned vertex makes the matrix singular. Its last pivot is then zero, or rounding
    // away from zero: pivots of a pinned graph Laplacian are at least about 1 / (number of vertices).
    if(!m_factorization.factor(n, entries, 1e-12))
      throw Invalid_input("the sparse Cholesky factorization of the edge system failed: the system is singular (a "
                          "vertex on no face, or a connected component without a pinned vertex)");
  }

  std::size_t number_of_factorizations() const { return m_factorizations; }

  // Writes into x the positions that fit `targets` (one per edge, in the order given to the constructor); the
  // pinned vertices keep the positions x has on entry.
  void fit(const std::vector<Vector3>& targets, std::vector<Vector3>& x) const
  {
    if(m_factorizations == 0)
      return;
    // Buffers of the calling thread, reused from fit to fit (no allocation, no page faults, on large meshes).
    thread_local Eigen::MatrixXd b, solution;
    b.setZero(Eigen::Index(m_factorization.rows()), 3);
    for(std::size_t k = 0; k < m_edges.size(); ++k) {
      const std::uint32_t vi = m_edges[k][0], vj = m_edges[k][1];
      const std::uint32_t i = m_free_index[vi], j = m_free_index[vj];
      // Row of x_j: + (x_j - x_i - e); row of x_i: - (x_j - x_i - e). Pinned terms move to the right.
      if(j != not_free) {
        b.row(j) += targets[k].transpose();
        if(i == not_free) b.row(j) += x[vi].transpose();
      }
      if(i != not_free) {
        b.row(i) -= targets[k].transpose();
        if(j == not_free) b.row(i) += x[vj].transpose();
      }
    }
    m_factorization.solve(b, solution);
    for(std::size_t v = 0; v < x.size(); ++v)
      if(m_free_index[v] != not_free) x[v] = solution.row(m_free_index[v]).transpose();
  }

private:
  static constexpr std::uint32_t not_free = std::uint32_t(-1);
  std::vector<Edge> m_edges;
  std::vector<std::uint32_t> m_free_index;
  Sparse_factorization<SolverTraits> m_factorization;
  std::size_t m_factorizations = 0;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_EDGE_VECTOR_FIT_H
