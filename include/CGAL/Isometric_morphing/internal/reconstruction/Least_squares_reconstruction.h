// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_LEAST_SQUARES_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_LEAST_SQUARES_RECONSTRUCTION_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/Edge_vector_fit.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Face_copy_walk.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The positions that fit the edge vectors of all faces at once: the three directed edges of every face, in
// the order of faces(mesh) (which keeps the fit's memory accesses as local as the mesh's own order), with one
// pinned vertex per component (its root's first vertex, at the origin of the canonical frame), factored once.
// The face copies of the walk reach their face's edges through `m_slot_edge`.
template <class SolverTraits>
class Face_copy_fit
{
public:
  typedef Eigen::Vector3d Vector3;

  explicit Face_copy_fit(const Tree_walk& walk) : m_copies(walk)
  {
    const std::vector<std::uint32_t>& corners = walk.face_vertices;
    std::vector<typename Edge_vector_fit<SolverTraits>::Edge> fit_edges;
    fit_edges.reserve(corners.size());
    for(std::size_t corner = 0; corner < corners.size(); corner += 3)
      for(std::size_t j = 0; j < 3; ++j) fit_edges.push_back({corners[corner + j], corners[corner + (j + 1) % 3]});
    std::vector<std::uint32_t> pinned;
    for(const Root_placement& r : walk.roots) pinned.push_back(r.a);
    m_edge_fit.emplace(walk.number_of_vertices, fit_edges, pinned);

    // A copy's corners follow its face's cycle from another start: find it.
    const std::vector<std::uint32_t>& slot_vertex = m_copies.slot_vertex();
    m_slot_edge.assign(slot_vertex.size(), 0);
    for(std::size_t k = 0; k < walk.face_of_walk.size(); ++k) {
      const std::size_t first = 3 * std::size_t(walk.face_of_walk[k]);
      std::size_t shift = 0;
      while(corners[first + shift] != slot_vertex[3 * k]) ++shift;
      for(std::size_t j = 0; j < 3; ++j) m_slot_edge[3 * k + j] = std::uint32_t(first + (j + shift) % 3);
    }
  }

  const Edge_vector_fit<SolverTraits>& edge_fit() const { return *m_edge_fit; }

  // The positions p that best fit the edge vectors of the walk's face copies at the path point x (written into
  // `targets`, by face).
  void fit_copies(const Tree_walk& walk, const Path_point& x, std::vector<Vector3>& targets,
                  std::vector<Vector3>& p) const
  {
    const std::vector<Vector3>& copy = m_copies.at(walk, x);
    targets.resize(copy.size());
    for(std::size_t slot = 0; slot < copy.size(); slot += 3)
      for(std::size_t j = 0; j < 3; ++j) targets[m_slot_edge[slot + j]] = copy[slot + (j + 1) % 3] - copy[slot + j];
    for(const Root_placement& r : walk.roots) p[r.a] = Vector3::Zero();  // the pinned vertices
    m_edge_fit->fit(targets, p);
  }

  // Whether the face copies fit together to rounding between the keys (tried at three times in each segment):
  // the path of the shape space is then realised (a triangulated polygon, an isometric path such as a rigid
  // motion or a folding) and the least-squares fit of the copies is its exact reconstruction.
  bool face_copies_fit_exactly(const Tree_walk& walk, const Shape_path& path) const
  {
    const std::vector<std::uint32_t>& corners = walk.face_vertices;
    std::vector<Vector3> p(walk.number_of_vertices, Vector3::Zero()), targets;
    Path_point x;
    const Key_timeline& keys = path.timeline();
    for(std::size_t s = 0; s < path.number_of_segments(); ++s)
      for(const double u : {0.25, 0.5, 0.75}) {
        path.evaluate(keys.time(s) + u * keys.duration(s), x);
        fit_copies(walk, x, targets, p);
        double misfit = 0, size = 0;
        for(std::size_t slot = 0; slot < targets.size(); slot += 3)
          for(std::size_t j = 0; j < 3; ++j) {
            const Vector3 edge = p[corners[slot + (j + 1) % 3]] - p[corners[slot + j]];
            misfit += (edge - targets[slot + j]).squaredNorm();
            size += targets[slot + j].squaredNorm();
          }
        if(!(misfit <= 1e-24 * size))
          return false;
      }
    return true;
  }

private:
  Face_copies m_copies;
  std::optional<Edge_vector_fit<SolverTraits> > m_edge_fit;  // not movable: built in place
  std::vector<std::uint32_t> m_slot_edge;  // by slot: the index of its edge among the faces' edges
};

// Reconstruction_method::least_squares: every face gets a target triangle from the walk (its copy), and the
// positions are the least-squares fit of all faces' edge vectors, one back-substitution a frame.
template <class SolverTraits>
class Least_squares_reconstruction : public Reconstruction_defaults
{
public:
  static constexpr Reconstruction_method method = Reconstruction_method::least_squares;

  explicit Least_squares_reconstruction(const Reconstruction_input& input) : m_fit(input.walk) {}

  std::size_t number_of_factorizations() const { return m_fit.edge_fit().number_of_factorizations(); }

  void positions(const Tree_walk& walk, const World_placement&, const Path_point& x,
                 std::vector<Eigen::Vector3d>& p) const
  {
    thread_local std::vector<Eigen::Vector3d> targets;
    p.assign(p.size(), Eigen::Vector3d::Zero());
    m_fit.fit_copies(walk, x, targets, p);
  }

private:
  Face_copy_fit<SolverTraits> m_fit;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_LEAST_SQUARES_RECONSTRUCTION_H
