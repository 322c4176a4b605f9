// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ANDERSON_ACCELERATION_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ANDERSON_ACCELERATION_H

#include <Eigen/Core>
#include <Eigen/QR>

#include <algorithm>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Anderson acceleration of a fixed-point iteration x <- G(x) (Peng, Deng, Zhang, Liu 2018, "Anderson
// acceleration for geometry optimization and physics simulation"): the next x combines the last few images
// G(x) so as to cancel their residuals G(x) - x, by a small least-squares problem.
class Anderson_acceleration
{
public:
  static constexpr Eigen::Index history = 5;

  // Starts a new iteration on vectors of `size` coordinates (keeps the storage of earlier ones).
  void start(Eigen::Index size)
  {
    m_residual_changes.resize(size, history);
    m_image_changes.resize(size, history);
    m_stored = 0;
    m_column = 0;
    m_have_previous = false;
  }

  // Forgets the history (after a rejected step). The next column to write is kept.
  void restart()
  {
    m_stored = 0;
    m_have_previous = false;
  }

  bool has_previous() const { return m_have_previous; }

  // Records the image G(x) and its residual G(x) - x; returns whether there is history to combine.
  bool record(const Eigen::VectorXd& image, const Eigen::VectorXd& residual)
  {
    if(m_have_previous) {
      m_residual_changes.col(m_column) = residual - m_previous_residual;
      m_image_changes.col(m_column) = image - m_previous_image;
      m_column = (m_column + 1) % history;
      m_stored = std::min(m_stored + 1, history);
    }
    m_previous_residual = residual;
    m_previous_image = image;
    m_have_previous = true;
    return m_stored > 0;
  }

  // The accelerated x after record(): the image corrected by the stored changes.
  Eigen::VectorXd accelerated(const Eigen::VectorXd& image, const Eigen::VectorXd& residual) const
  {
    const Eigen::VectorXd gamma =
      m_residual_changes.leftCols(m_stored).completeOrthogonalDecomposition().solve(residual);
    return image - m_image_changes.leftCols(m_stored) * gamma;
  }

private:
  Eigen::MatrixXd m_residual_changes, m_image_changes;
  Eigen::VectorXd m_previous_residual, m_previous_image;
  Eigen::Index m_stored = 0, m_column = 0;
  bool m_have_previous = false;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_ANDERSON_ACCELERATION_H
