// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_SPARSE_FACTORIZATION_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_SPARSE_FACTORIZATION_H

// The one place where the package meets a sparse solver. A reconstruction factors a symmetric positive definite
// matrix once and solves with it at every frame; the solver is a model of CGAL's concept
// `SparseLinearAlgebraWithFactorTraits_d` (a template parameter of Isometric_morph), used through factor() and
// linear_solver(B, X). The default, Eigen's sparse LDL^T factorization, is specialized below: it solves all the
// right-hand sides of a frame in one pass over the factor.

#include <CGAL/Isometric_morphing/Invalid_input.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/use.h>

#include <boost/iterator/filter_iterator.hpp>

#include <Eigen/Core>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <array>
#include <cstddef>
#include <numeric>
#include <optional>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/// \ingroup PkgIsometricMorphingRef
/// The sparse solver of `Isometric_morph` by default: Eigen's sparse LDL^T factorization.
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >
  Default_solver_traits;

namespace internal {

// A symmetric positive definite matrix, factored once by factor(); solve() and solve_coordinates() are const and
// may run on several threads at once when `concurrent_solves` is true (otherwise the caller runs them on one).
template <class SolverTraits>
class Sparse_factorization
{
  typedef typename SolverTraits::Matrix Matrix;
  typedef typename SolverTraits::Vector Vector;

public:
  // Factors the n x n matrix of `entries` (repeated entries are summed); false if the solver refuses it, or if
  // it tells its pivots and one is below `minimum_pivot_ratio` times the largest. `for_two_threads` asks for an
  // order in which solve_points() can use two threads, where the solver allows it.
  bool factor(std::size_t n, const std::vector<Eigen::Triplet<double> >& entries, double minimum_pivot_ratio = 0,
              bool for_two_threads = false)
  {
    CGAL_USE(minimum_pivot_ratio);
    CGAL_USE(for_two_threads);
    m_n = n;
    m_matrix.emplace(n);  // square (CGAL 5.5's rectangular constructor of Eigen_sparse_matrix reads a member unset)
    for(const Eigen::Triplet<double>& e : entries) m_matrix->add_coef(e.row(), e.col(), e.value());
    typename SolverTraits::NT denominator = 1;
    return m_solver.factor(*m_matrix, denominator) && denominator == 1;
  }

  std::size_t rows() const { return m_n; }

  // x = A^-1 b, column by column.
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const
  {
    x.resize(b.rows(), b.cols());
    Vector column(m_n), solution(m_n);
    for(Eigen::Index c = 0; c < b.cols(); ++c) {
      for(std::size_t i = 0; i < m_n; ++i) column[i] = b(Eigen::Index(i), c);
      if(!m_solver.linear_solver(column, solution))
        throw Invalid_input("a sparse solve failed");
      for(std::size_t i = 0; i < m_n; ++i) x(Eigen::Index(i), c) = solution[i];
    }
  }

  // For each coordinate of the n points of r (3 a point): z = A^-1 r minus its mean, written at the same places
  // of z (sized by the caller). On the calling thread: a model's linear_solver() need not be thread-safe.
  template <class Team>
  void solve_points(const Eigen::VectorXd& r, Eigen::VectorXd& z, Team&) const
  {
    Vector column(m_n), solution(m_n);
    for(int c = 0; c < 3; ++c) {
      for(std::size_t v = 0; v < m_n; ++v) column[v] = r[3 * v + c];
      if(!m_solver.linear_solver(column, solution))
        throw Invalid_input("a sparse solve failed");
      double mean = 0;
      for(std::size_t v = 0; v < m_n; ++v) mean += solution[v];
      mean /= double(m_n);
      for(std::size_t v = 0; v < m_n; ++v) z[3 * v + c] = solution[v] - mean;
    }
  }

private:
  std::size_t m_n = 0;
  std::optional<Matrix> m_matrix;    // the solver may keep a pointer to it
  mutable SolverTraits m_solver;     // linear_solver() is not const in the concept
};

// The default solver, used directly: its pivots are checked (a singular Laplacian's last pivot is rounding, not
// zero), and the factor's arrays are read for solves with several right-hand sides at once, in buffers of the
// calling thread (a frame's solves allocate nothing: on large meshes fresh pages cost more than the solve).
//
// The order is AMD's, as Eigen's LDL^T computes it. For solve_points() on two threads it is rearranged (the same
// factor, the same fill, columns renumbered): two independent subtrees of the elimination tree, of about equal
// size, come first, and the columns above them (the top: 6% of the factor's entries for the 1M-face rolled
// plate's Laplacian, 11% at 125k faces) last. The column of a subtree has its entries in its own subtree and in
// the top only, so each subtree's forward and backward substitutions can run on a thread of their own, and each
// thread reads half the factor.
template <>
class Sparse_factorization<Default_solver_traits>
{
  typedef Eigen::Vector3d Point;

public:
  bool factor(std::size_t n, const std::vector<Eigen::Triplet<double> >& entries, double minimum_pivot_ratio = 0,
              bool for_two_threads = false)
  {
    typedef Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Permutation;
    // The factorization reads the lower triangle only: the entries above the diagonal are not gathered.
    auto is_lower = [](const Eigen::Triplet<double>& e) { return e.row() >= e.col(); };
    Eigen::SparseMatrix<double> lower(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    lower.setFromTriplets(boost::make_filter_iterator(is_lower, entries.begin(), entries.end()),
                          boost::make_filter_iterator(is_lower, entries.end(), entries.end()));
    Permutation order;  // vertex -> column
    {
      Permutation inverse;
      const Eigen::SparseMatrix<double> full = lower.selfadjointView<Eigen::Lower>();
      Eigen::AMDOrdering<int>()(full, inverse);
      order = inverse.inverse();
    }
    // The upper triangle in the order, as Eigen's LDL^T permutes it (the same entries in the same order: the same
    // factor, bit for bit), which it then factors in place.
    Eigen::SparseMatrix<double> ordered(lower.rows(), lower.cols());
    ordered.selfadjointView<Eigen::Upper>() = lower.selfadjointView<Eigen::Lower>().twistedBy(order);
    m_subtree_ends = {n, n};
    if(for_two_threads) {
      m_ldlt.analyzePattern(ordered);
      const std::vector<int> renumbered = subtree_order(m_ldlt.elimination_tree(), m_ldlt.column_counts());
      for(Eigen::Index v = 0; v < order.size(); ++v) order.indices()[v] = renumbered[std::size_t(order.indices()[v])];
      ordered.selfadjointView<Eigen::Upper>() = lower.selfadjointView<Eigen::Lower>().twistedBy(order);
    }
    m_ldlt.compute(ordered);
    if(m_ldlt.info() != Eigen::Success) return false;
    const Eigen::VectorXd pivots = m_ldlt.vectorD();  // a copy
    if(minimum_pivot_ratio > 0 && !(pivots.minCoeff() > minimum_pivot_ratio * pivots.maxCoeff())) return false;
    m_inverse_pivot.resize(n);
    for(std::size_t j = 0; j < n; ++j) m_inverse_pivot[j] = 1.0 / pivots[Eigen::Index(j)];
    m_column.assign(order.indices().data(), order.indices().data() + n);
    m_vertex.resize(n);
    for(std::size_t v = 0; v < n; ++v) m_vertex[std::size_t(m_column[v])] = int(v);
    return true;
  }

  std::size_t rows() const { return m_vertex.size(); }

  // The ends of the two subtrees' columns (see above): [0, end 0) and [end 0, end 1); both n where the order was
  // not rearranged.
  const std::array<std::size_t, 2>& subtree_ends() const { return m_subtree_ends; }

  // x = A^-1 b (3 columns at once, others one at a time)
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const
  {
    const std::size_t n = rows();
    x.resize(b.rows(), b.cols());
    if(b.cols() == 3) {
      thread_local std::vector<Point> y;
      y.resize(n);
      for(std::size_t v = 0; v < n; ++v) y[std::size_t(m_column[v])] = b.row(Eigen::Index(v)).transpose();
      substitute(y, 0, n);
      for(std::size_t v = 0; v < n; ++v) x.row(Eigen::Index(v)) = y[std::size_t(m_column[v])].transpose();
      return;
    }
    thread_local std::vector<Eigen::Matrix<double, 1, 1> > y;
    y.resize(n);
    for(Eigen::Index c = 0; c < b.cols(); ++c) {
      for(std::size_t v = 0; v < n; ++v) y[std::size_t(m_column[v])][0] = b(Eigen::Index(v), c);
      substitute(y, 0, n);
      for(std::size_t v = 0; v < n; ++v) x(Eigen::Index(v), c) = y[std::size_t(m_column[v])][0];
    }
  }

  // For each coordinate of the n points of r (3 a point): z = A^-1 r minus its mean, written at the same places
  // of z (sized by the caller), the three at once. On the threads of `team` (Thread_team), two at most: a
  // subtree each, then the top on the calling thread (see the class comment). The arithmetic depends on the
  // order only, so the result is the same for any number of threads.
  template <class Team>
  void solve_points(const Eigen::VectorXd& r, Eigen::VectorXd& z, Team& team) const
  {
    // The calling thread's buffers, named by references: the team's other threads must see these.
    thread_local std::vector<Point> y_buffer, top_updates_buffer;
    std::vector<Point>& y = y_buffer;
    std::vector<Point>& top_updates = top_updates_buffer;  // the second subtree's to the top's columns
    const std::size_t n = rows(), top = m_subtree_ends[1];
    y.resize(n);
    top_updates.assign(n - top, Point::Zero());
    Point sums[3];  // of the solution, by subtree and in the top
    team.run([&](std::size_t part, std::size_t parts) {
      for(std::size_t s = part; s < 2; s += parts) forward_subtree(s, r, y, top_updates);
    });
    for(std::size_t j = top; j < n; ++j) y[j] += top_updates[j - top];
    substitute(y, top, n);
    sums[2] = sum(y, top, n);
    team.run([&](std::size_t part, std::size_t parts) {
      for(std::size_t s = part; s < 2; s += parts) {
        const auto [first, end] = subtree(s);
        backward(y, first, end);
        sums[s] = sum(y, first, end);
      }
    });
    const Point mean = (sums[0] + sums[1] + sums[2]) / double(n);
    team.run([&](std::size_t part, std::size_t parts) {
      for(std::size_t v = n * part / parts; v < n * (part + 1) / parts; ++v)
        z.segment<3>(3 * v) = y[std::size_t(m_column[v])] - mean;
    });
  }

private:
  // Eigen's LDL^T of an upper triangle in its own order, the elimination tree of its symbolic analysis readable.
  class Ldlt : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int> >
  {
  public:
    const Eigen::VectorXi& elimination_tree() const { return m_parent; }  // a column's parent, -1 at a root
    const Eigen::VectorXi& column_counts() const { return m_nonZerosPerCol; }  // entries below the diagonal
  };

  // The renumbering of the columns that puts two subtrees first (see the class comment), each column's new
  // number by its old one; sets m_subtree_ends. From the roots down, the heaviest subtree (by entries) is moved
  // to the top while it outweighs all the others together; the subtrees left are then dealt, heaviest first, to
  // the lighter of the two (longest processing time first). Where that would put more than a quarter of the
  // factor in the top (a path-like tree, which has no two large independent subtrees) nothing is renumbered.
  std::vector<int> subtree_order(const Eigen::VectorXi& parent, const Eigen::VectorXi& counts)
  {
    const std::size_t n = std::size_t(parent.size());
    std::vector<double> weight(n);  // of the subtree of each column
    for(std::size_t j = 0; j < n; ++j) weight[j] = 1.0 + counts[Eigen::Index(j)];
    for(std::size_t j = 0; j < n; ++j)
      if(parent[Eigen::Index(j)] >= 0) weight[std::size_t(parent[Eigen::Index(j)])] += weight[j];
    std::vector<int> first_child(n + 1, 0), children(n);  // column j's children: [first_child[j], first_child[j + 1])
    for(std::size_t j = 0; j < n; ++j)
      if(parent[Eigen::Index(j)] >= 0) ++first_child[std::size_t(parent[Eigen::Index(j)]) + 1];
    std::partial_sum(first_child.begin(), first_child.end(), first_child.begin());
    typedef std::pair<double, int> Subtree;  // (weight, root)
    std::priority_queue<Subtree> frontier;
    double total = 0;
    {
      std::vector<int> next(first_child.begin(), first_child.end() - 1);
      for(std::size_t j = 0; j < n; ++j) {
        if(parent[Eigen::Index(j)] >= 0) {
          children[std::size_t(next[std::size_t(parent[Eigen::Index(j)])]++)] = int(j);
        } else {
          frontier.emplace(weight[j], int(j));
          total += weight[j];
        }
      }
    }
    const int in_top = 2, unassigned = -1;
    std::vector<int> part(n, unassigned);  // 0 or 1: a subtree, or in_top
    double top_weight = 0;
    while(!frontier.empty() && 2 * frontier.top().first > total - top_weight) {
      const int root = frontier.top().second;
      frontier.pop();
      top_weight += 1.0 + counts[root];
      if(4 * top_weight > total) {
        std::vector<int> unchanged(n);
        std::iota(unchanged.begin(), unchanged.end(), 0);
        return unchanged;
      }
      part[std::size_t(root)] = in_top;
      for(int c = first_child[std::size_t(root)]; c < first_child[std::size_t(root) + 1]; ++c)
        frontier.emplace(weight[std::size_t(children[std::size_t(c)])], children[std::size_t(c)]);
    }
    double load[2] = {0, 0};
    for(; !frontier.empty(); frontier.pop()) {
      const int s = load[1] < load[0] ? 1 : 0;
      load[s] += frontier.top().first;
      part[std::size_t(frontier.top().second)] = s;
    }
    for(std::size_t j = n; j-- > 0;)  // a parent comes after its children
      if(part[j] == unassigned) part[j] = part[std::size_t(parent[Eigen::Index(j)])];
    std::vector<int> renumbered(n);
    int next = 0;
    for(int p : {0, 1, in_top}) {
      for(std::size_t j = 0; j < n; ++j)
        if(part[j] == p) renumbered[j] = next++;
      if(p < in_top) m_subtree_ends[std::size_t(p)] = std::size_t(next);
    }
    return renumbered;
  }

  // The columns [first, end) of subtree s.
  std::pair<std::size_t, std::size_t> subtree(std::size_t s) const
  {
    return {s == 0 ? 0 : m_subtree_ends[0], m_subtree_ends[s]};
  }

  // Subtree s's part of y = L^-1 P r: its columns gathered from r, then eliminated. Its updates of the top's
  // columns go to y (the first subtree, which therefore gathers the top too) or to `top_updates` (the second).
  void forward_subtree(std::size_t s, const Eigen::VectorXd& r, std::vector<Point>& y,
                       std::vector<Point>& top_updates) const
  {
    const auto [first, end] = subtree(s);
    const std::size_t top = m_subtree_ends[1];
    for(std::size_t j = first; j < end; ++j) y[j] = r.segment<3>(3 * std::size_t(m_vertex[j]));
    if(s == 0)
      for(std::size_t j = top; j < rows(); ++j) y[j] = r.segment<3>(3 * std::size_t(m_vertex[j]));
    Point* to_top = s == 0 ? y.data() + top : top_updates.data();
    const Eigen::SparseMatrix<double>& factor = m_ldlt.matrixL().nestedExpression();
    const int* start = factor.outerIndexPtr();
    const int* row = factor.innerIndexPtr();
    const double* value = factor.valuePtr();
    Point* x = y.data();
    for(std::size_t j = first; j < end; ++j) {
      const Point y_j = x[j];
      // the rows of a column are sorted: the subtree's, then the top's
      int p = start[j];
      int in_top = start[j + 1];
      while(in_top > p && std::size_t(row[in_top - 1]) >= top) --in_top;
      for(; p < in_top; ++p) x[row[p]] -= value[p] * y_j;
      for(; p < start[j + 1]; ++p) to_top[std::size_t(row[p]) - top] -= value[p] * y_j;
    }
  }

  // The columns [first, end) of y = L^-T D^-1 y, once the columns after them are final.
  template <class Coordinates>
  void backward(std::vector<Coordinates>& y, std::size_t first, std::size_t end) const
  {
    const Eigen::SparseMatrix<double>& factor = m_ldlt.matrixL().nestedExpression();
    const int* start = factor.outerIndexPtr();
    const int* row = factor.innerIndexPtr();
    const double* value = factor.valuePtr();
    Coordinates* x = y.data();
    for(std::size_t j = first; j < end; ++j) x[j] *= m_inverse_pivot[j];
    for(std::size_t j = end; j-- > first;) {
      Coordinates y_j = x[j];
      for(int p = start[j]; p < start[j + 1]; ++p) y_j -= value[p] * x[row[p]];
      x[j] = y_j;
    }
  }

  // The columns [first, n) of y = L^-T D^-1 L^-1 y, where no column before them has an entry; all of y, in the
  // factor's order, from 0 (L unit lower, stored by columns, the diagonal implied): the same operations in the
  // same order as Eigen's solve. y[j] is held in a local in both passes (the compiler cannot tell it from the
  // y[row] written or read, and would store and reload it at every entry).
  template <class Coordinates>
  void substitute(std::vector<Coordinates>& y, std::size_t first, std::size_t n) const
  {
    const Eigen::SparseMatrix<double>& factor = m_ldlt.matrixL().nestedExpression();
    const int* start = factor.outerIndexPtr();
    const int* row = factor.innerIndexPtr();
    const double* value = factor.valuePtr();
    for(std::size_t j = first; j < n; ++j) {
      const Coordinates y_j = y[j];
      for(int p = start[j]; p < start[j + 1]; ++p) y[std::size_t(row[p])] -= value[p] * y_j;
    }
    backward(y, first, n);
  }

  static Point sum(const std::vector<Point>& y, std::size_t first, std::size_t end)
  {
    Point total = Point::Zero();
    for(std::size_t j = first; j < end; ++j) total += y[j];
    return total;
  }

  Ldlt m_ldlt;
  std::vector<double> m_inverse_pivot;  // by column
  std::vector<int> m_column, m_vertex;  // the order: a vertex's column, a column's vertex
  std::array<std::size_t, 2> m_subtree_ends{};  // the subtrees are the columns [0, end 0) and [end 0, end 1)
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_SPARSE_FACTORIZATION_H
