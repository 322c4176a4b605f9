// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_CANONICAL_FRAME_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_CANONICAL_FRAME_H

#include <Eigen/Core>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The canonical frame of one pose: the rigid motion that puts the first vertex of the root face at the origin, its
// first edge on the positive x-axis and the face in the xy-plane with outer normal +z. "First" refers to
// halfedge(root, mesh): its source is the first vertex, the halfedge itself the first edge, and the face is
// oriented by it.
struct Canonical_frame
{
  // rows are the canonical axes x, y, z expressed in world coordinates (world to canonical rotation).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  // world position of the root face's first vertex.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();

  // returns the canonical coordinates of the world point `p`.
  Eigen::Vector3d to_canonical(const Eigen::Vector3d& p) const { return rotation * (p - origin); }
  // returns the world coordinates of the canonical point `q`.
  Eigen::Vector3d to_world(const Eigen::Vector3d& q) const { return rotation.transpose() * q + origin; }
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_CANONICAL_FRAME_H
