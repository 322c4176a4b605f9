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

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#ifdef ISOMETRIC_MORPHING_WITH_CHOLMOD
#include <cholmod.h>
#endif

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/// \ingroup PkgIsometricMorphingRef
/// The sparse solver of `Isometric_morph` by default: Eigen's sparse LDL^T factorization. Where the package is
/// built with CHOLMOD (the macro `ISOMETRIC_MORPHING_WITH_CHOLMOD` defined, `libcholmod` linked), a matrix of
/// 300,000 rows or more (a mesh of about 600k faces) is factored by CHOLMOD's supernodal Cholesky instead, which
/// is faster there (1.4x on the graph Laplacian of a 1M-face mesh); the frames are the same up to rounding.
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

#ifdef ISOMETRIC_MORPHING_WITH_CHOLMOD
// CHOLMOD's supernodal Cholesky factorization (SuiteSparse, on the machine's BLAS), converted to the simplicial
// LDL^T form that Sparse_factorization<Default_solver_traits> solves with: on large meshes it factors faster than
// Eigen's simplicial one. Movable, not copyable (CHOLMOD's workspace and factor are owned).
class Supernodal_factor
{
public:
  Supernodal_factor() : m_common(std::make_unique<cholmod_common>())
  {
    cholmod_start(m_common.get());
    m_common->supernodal = CHOLMOD_SUPERNODAL;
    m_common->print = 0;  // a failure is the caller's to report
  }
  Supernodal_factor(Supernodal_factor&&) = default;
  Supernodal_factor& operator=(Supernodal_factor&&) = delete;
  ~Supernodal_factor()
  {
    if(!m_common) return;  // moved from
    if(m_factor) cholmod_free_factor(&m_factor, m_common.get());
    cholmod_finish(m_common.get());
  }

  // Factors the lower triangle of `matrix`; false if it is not numerically positive definite.
  bool factor(const Eigen::SparseMatrix<double>& matrix)
  {
    const Eigen::SparseMatrix<double> lower = matrix.triangularView<Eigen::Lower>();
    cholmod_sparse a{};
    a.nrow = a.ncol = std::size_t(lower.rows());
    a.nzmax = std::size_t(lower.nonZeros());
    a.p = const_cast<int*>(lower.outerIndexPtr());
    a.i = const_cast<int*>(lower.innerIndexPtr());
    a.x = const_cast<double*>(lower.valuePtr());
    a.stype = -1;  // symmetric, the lower triangle stored
    a.itype = CHOLMOD_INT;
    a.xtype = CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    m_factor = cholmod_analyze(&a, m_common.get());
    const bool done = m_factor && cholmod_factorize(&a, m_factor, m_common.get()) &&
                      m_factor->minor == m_factor->n &&
                      cholmod_change_factor(CHOLMOD_REAL, /* to_ll */ false, /* to_super */ false,
                                            /* to_packed */ true, /* to_monotonic */ true, m_factor, m_common.get());
    if(m_common->status == CHOLMOD_OUT_OF_MEMORY) throw std::bad_alloc();  // as Eigen's factorization would
    return done;
  }

  // The factor by columns, the pivot D_jj first in each column; Perm[k] = the row of A that is row k of P A P^T.
  const int* column_start() const { return static_cast<const int*>(m_factor->p); }
  const int* row() const { return static_cast<const int*>(m_factor->i); }
  const double* value() const { return static_cast<const double*>(m_factor->x); }
  const int* permutation() const { return static_cast<const int*>(m_factor->Perm); }

private:
  std::unique_ptr<cholmod_common> m_common;
  cholmod_factor* m_factor = nullptr;
};
#endif

// The default solver, used directly: its pivots are checked (a singular Laplacian's last pivot is rounding, not
// zero), and the factor's arrays are read for solves with several right-hand sides at once. With CHOLMOD
// (ISOMETRIC_MORPHING_WITH_CHOLMOD), a matrix of at least supernodal_rows() rows is factored by CHOLMOD's
// supernodal method instead (the same LDL^T solves, other roundings: another ordering of the unknowns).
template <>
class Sparse_factorization<Default_solver_traits>
{
public:
  static constexpr bool concurrent_solves = true;

  // The size from which CHOLMOD factors, where it is there (tests lower it). On the graph Laplacians of rolled
  // plates (the edge fit's matrix), CHOLMOD against Eigen, triplets to factor: 3.0-3.2 s against 4.4 s at 501k
  // rows (1M faces), 1.47 against 1.62 s at 251k, 0.79 against 0.64 s at 161k, and its solves are slower below
  // about 500k rows (0.047 against 0.038 s at 251k).
  static std::size_t& supernodal_rows()
  {
    static std::size_t rows = 300000;
    return rows;
  }

  bool factor(std::size_t n, const std::vector<Eigen::Triplet<double> >& entries, double minimum_pivot_ratio = 0)
  {
    Eigen::SparseMatrix<double> matrix(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    matrix.setFromTriplets(entries.begin(), entries.end());
    m_n = n;
    std::vector<double> pivots(n);
#ifdef ISOMETRIC_MORPHING_WITH_CHOLMOD
    m_supernodal.reset();
    if(n >= supernodal_rows()) {
      m_ldlt.reset();
      m_supernodal.emplace();
      if(!m_supernodal->factor(matrix)) return false;
      m_permutation.resize(n);
      for(std::size_t k = 0; k < n; ++k) m_permutation[std::size_t(m_supernodal->permutation()[k])] = int(k);
    } else
#endif
    {
      m_ldlt.emplace(matrix);
      if(m_ldlt->info() != Eigen::Success) return false;
      const int* permutation = m_ldlt->permutationP().indices().data();
      m_permutation.assign(permutation, permutation + n);
      const Eigen::VectorXd d = m_ldlt->vectorD();  // a copy
      pivots.assign(d.data(), d.data() + n);
    }
#ifdef ISOMETRIC_MORPHING_WITH_CHOLMOD
    if(m_supernodal) {
      const Factor_view factor = view();
      for(std::size_t j = 0; j < n; ++j) pivots[j] = factor.value[factor.start[j]];
    }
#endif
    const auto [smallest, largest] = std::minmax_element(pivots.begin(), pivots.end());
    if(minimum_pivot_ratio > 0 && n > 0 && !(*smallest > minimum_pivot_ratio * *largest)) return false;
    m_inverse_pivot.resize(n);
    for(std::size_t j = 0; j < n; ++j) m_inverse_pivot[j] = 1.0 / pivots[j];
    return true;
  }

  std::size_t rows() const { return m_n; }

  // x = A^-1 b (3 columns at once, others one at a time)
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const
  {
    x.resize(b.rows(), b.cols());
    thread_local std::vector<Eigen::Vector3d> y3;
    thread_local std::vector<Eigen::Matrix<double, 1, 1> > y1;
    if(b.cols() == 3) {
      y3.resize(m_n);
      for(std::size_t v = 0; v < m_n; ++v) y3[std::size_t(m_permutation[v])] = b.row(Eigen::Index(v)).transpose();
      solve_permuted(y3);
      for(std::size_t v = 0; v < m_n; ++v) x.row(Eigen::Index(v)) = y3[std::size_t(m_permutation[v])].transpose();
      return;
    }
    y1.resize(m_n);
    for(Eigen::Index c = 0; c < b.cols(); ++c) {
      for(std::size_t v = 0; v < m_n; ++v) y1[std::size_t(m_permutation[v])][0] = b(Eigen::Index(v), c);
      solve_permuted(y1);
      for(std::size_t v = 0; v < m_n; ++v) x(Eigen::Index(v), c) = y1[std::size_t(m_permutation[v])][0];
    }
  }

  // P^T L^-T D^-1 L^-1 P r for the C coordinates at once, minus its mean: one pass over the factor instead of C.
  template <int C>
  void solve_coordinates(const Eigen::VectorXd& r, Eigen::VectorXd& z, int first) const
  {
    typedef Eigen::Matrix<double, C, 1> Coordinates;
    thread_local std::vector<Coordinates> y;
    y.resize(m_n);
    for(std::size_t v = 0; v < m_n; ++v) y[std::size_t(m_permutation[v])] = r.segment<C>(3 * v + first);
    solve_permuted(y);
    Coordinates mean = Coordinates::Zero();
    for(const Coordinates& q : y) mean += q;
    mean /= double(m_n);
    for(std::size_t v = 0; v < m_n; ++v) z.segment<C>(3 * v + first) = y[std::size_t(m_permutation[v])] - mean;
  }

private:
  // The factor L by columns: column j's entries below its pivot are start[j] + pivot_first .. start[j + 1] - 1
  // (pivot_first = 1 where a column starts with its pivot).
  struct Factor_view
  {
    const int* start;
    const int* row;
    const double* value;
    int pivot_first;
  };

  Factor_view view() const
  {
#ifdef ISOMETRIC_MORPHING_WITH_CHOLMOD
    if(m_supernodal) return {m_supernodal->column_start(), m_supernodal->row(), m_supernodal->value(), 1};
#endif
    const Eigen::SparseMatrix<double>& factor = m_ldlt->matrixL().nestedExpression();
    return {factor.outerIndexPtr(), factor.innerIndexPtr(), factor.valuePtr(), 0};
  }

  // y = L^-T D^-1 L^-1 y, y in the factor's order (L unit lower).
  template <class Coordinates>
  void solve_permuted(std::vector<Coordinates>& y) const
  {
    const auto [start, row, value, pivot_first] = view();
    // y[j] is held in a local in both passes (the compiler cannot tell it from the y[row] written or read, and
    // would store and reload it at every entry).
    for(std::size_t j = 0; j < m_n; ++j) {
      const Coordinates y_j = y[j];
      for(int p = start[j] + pivot_first; p < start[j + 1]; ++p) y[std::size_t(row[p])] -= value[p] * y_j;
    }
    for(std::size_t j = 0; j < m_n; ++j) y[j] *= m_inverse_pivot[j];
    for(std::size_t j = m_n; j-- > 0;) {
      Coordinates y_j = y[j];
      for(int p = start[j] + pivot_first; p < start[j + 1]; ++p) y_j -= value[p] * y[std::size_t(row[p])];
      y[j] = y_j;
    }
  }

  std::size_t m_n = 0;
  std::optional<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > m_ldlt;
#ifdef ISOMETRIC_MORPHING_WITH_CHOLMOD
  std::optional<Supernodal_factor> m_supernodal;
#endif
  std::vector<int> m_permutation;  // row v of A is row m_permutation[v] of P A P^T
  std::vector<double> m_inverse_pivot;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_SPARSE_FACTORIZATION_H
