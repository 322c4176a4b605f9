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
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cstddef>
#include <optional>
#include <string>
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
  static constexpr bool concurrent_solves = false;  // a model's linear_solver() need not be thread-safe

  // Factors the n x n matrix of `entries` (repeated entries are summed); false if the solver refuses it, or if
  // it tells its pivots and one is below `minimum_pivot_ratio` times the largest.
  bool factor(std::size_t n, const std::vector<Eigen::Triplet<double> >& entries, double minimum_pivot_ratio = 0)
  {
    CGAL_USE(minimum_pivot_ratio);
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

  // For C coordinates of each of the n points of r (3 a point, from coordinate `first`): z = A^-1 r minus its
  // mean, written at the same places of z.
  template <int C>
  void solve_coordinates(const Eigen::VectorXd& r, Eigen::VectorXd& z, int first) const
  {
    Vector column(m_n), solution(m_n);
    for(int c = first; c < first + C; ++c) {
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
template <>
class Sparse_factorization<Default_solver_traits>
{
public:
  static constexpr bool concurrent_solves = true;

  bool factor(std::size_t n, const std::vector<Eigen::Triplet<double> >& entries, double minimum_pivot_ratio = 0)
  {
    // The factorization reads the lower triangle only: the entries above the diagonal are not gathered.
    auto is_lower = [](const Eigen::Triplet<double>& e) { return e.row() >= e.col(); };
    Eigen::SparseMatrix<double> matrix(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    matrix.setFromTriplets(boost::make_filter_iterator(is_lower, entries.begin(), entries.end()),
                           boost::make_filter_iterator(is_lower, entries.end(), entries.end()));
    m_ldlt.compute(matrix);
    if(m_ldlt.info() != Eigen::Success) return false;
    const Eigen::VectorXd pivots = m_ldlt.vectorD();  // a copy
    if(minimum_pivot_ratio > 0 && !(pivots.minCoeff() > minimum_pivot_ratio * pivots.maxCoeff())) return false;
    m_inverse_pivot.resize(n);
    for(std::size_t v = 0; v < n; ++v) m_inverse_pivot[v] = 1.0 / pivots[Eigen::Index(v)];
    return true;
  }

  std::size_t rows() const { return std::size_t(m_ldlt.rows()); }

  // x = A^-1 b (3 columns at once, others one at a time)
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const
  {
    const int* permutation = m_ldlt.permutationP().indices().data();
    const std::size_t n = rows();
    x.resize(b.rows(), b.cols());
    if(b.cols() == 3) {
      thread_local std::vector<Eigen::Vector3d> y;
      y.resize(n);
      for(std::size_t v = 0; v < n; ++v) y[std::size_t(permutation[v])] = b.row(Eigen::Index(v)).transpose();
      solve_permuted(y);
      for(std::size_t v = 0; v < n; ++v) x.row(Eigen::Index(v)) = y[std::size_t(permutation[v])].transpose();
      return;
    }
    thread_local std::vector<Eigen::Matrix<double, 1, 1> > y;
    y.resize(n);
    for(Eigen::Index c = 0; c < b.cols(); ++c) {
      for(std::size_t v = 0; v < n; ++v) y[std::size_t(permutation[v])][0] = b(Eigen::Index(v), c);
      solve_permuted(y);
      for(std::size_t v = 0; v < n; ++v) x(Eigen::Index(v), c) = y[std::size_t(permutation[v])][0];
    }
  }

  // P^T L^-T D^-1 L^-1 P r for the C coordinates at once, minus its mean: one pass over the factor instead of C.
  template <int C>
  void solve_coordinates(const Eigen::VectorXd& r, Eigen::VectorXd& z, int first) const
  {
    typedef Eigen::Matrix<double, C, 1> Coordinates;
    const int* permutation = m_ldlt.permutationP().indices().data();
    const std::size_t n = rows();
    thread_local std::vector<Coordinates> y;
    y.resize(n);
    for(std::size_t v = 0; v < n; ++v) y[std::size_t(permutation[v])] = r.segment<C>(3 * v + first);
    solve_permuted(y);
    Coordinates mean = Coordinates::Zero();
    for(const Coordinates& q : y) mean += q;
    mean /= double(n);
    for(std::size_t v = 0; v < n; ++v) z.segment<C>(3 * v + first) = y[std::size_t(permutation[v])] - mean;
  }

private:
  // y = L^-T D^-1 L^-1 y, y in the factor's order (L unit lower, stored by columns, the diagonal implied). The
  // same operations in the same order as Eigen's solve.
  template <class Coordinates>
  void solve_permuted(std::vector<Coordinates>& y) const
  {
    const Eigen::SparseMatrix<double>& factor = m_ldlt.matrixL().nestedExpression();
    const int* start = factor.outerIndexPtr();
    const int* row = factor.innerIndexPtr();
    const double* value = factor.valuePtr();
    const std::size_t n = rows();
    // y[j] is held in a local in both passes (the compiler cannot tell it from the y[row] written or read, and
    // would store and reload it at every entry).
    for(std::size_t j = 0; j < n; ++j) {
      const Coordinates y_j = y[j];
      for(int p = start[j]; p < start[j + 1]; ++p) y[std::size_t(row[p])] -= value[p] * y_j;
    }
    for(std::size_t j = 0; j < n; ++j) y[j] *= m_inverse_pivot[j];
    for(std::size_t j = n; j-- > 0;) {
      Coordinates y_j = y[j];
      for(int p = start[j]; p < start[j + 1]; ++p) y_j -= value[p] * y[std::size_t(row[p])];
      y[j] = y_j;
    }
  }

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > m_ldlt;
  std::vector<double> m_inverse_pivot;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_SPARSE_FACTORIZATION_H
