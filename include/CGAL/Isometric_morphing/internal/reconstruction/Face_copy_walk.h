// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_FACE_COPY_WALK_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_FACE_COPY_WALK_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>

#include <CGAL/assertions.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Every face placed as an exact triangle from its parent's copy of the hinge: the copies of all corners.
// The copies of the corners of the face of walk index k are the slots 3k, 3k+1, 3k+2; a step reads its
// parent's slots of u, v and o.
class Face_copies
{
public:
  typedef Eigen::Vector3d Vector3;

  explicit Face_copies(const Tree_walk& walk)
  {
    const std::size_t roots = walk.roots.size();
    m_slot_vertex.assign(3 * (roots + walk.steps.size()), 0);
    for(std::size_t i = 0; i < roots; ++i) {
      const Root_placement& r = walk.roots[i];
      m_slot_vertex[3 * i] = r.a;
      m_slot_vertex[3 * i + 1] = r.b;
      m_slot_vertex[3 * i + 2] = r.c;
    }
    for(std::size_t i = 0; i < walk.steps.size(); ++i) {
      const Walk_step& s = walk.steps[i];
      const std::size_t k = roots + i;
      m_slot_vertex[3 * k] = s.u;
      m_slot_vertex[3 * k + 1] = s.v;
      m_slot_vertex[3 * k + 2] = s.c;
      const std::uint32_t parent = walk.parent_of_step[i];
      auto slot = [&](std::uint32_t vertex) {
        for(std::uint32_t j = 0; j < 3; ++j)
          if(m_slot_vertex[3 * parent + j] == vertex) return 3 * parent + j;
        CGAL_assertion(false);
        return 3 * parent;
      };
      m_copy_steps.push_back({slot(s.u), slot(s.v), slot(s.o)});
    }
  }

  // The vertex of every slot.
  const std::vector<std::uint32_t>& slot_vertex() const { return m_slot_vertex; }

  // The copies at the path point x, in a buffer of the calling thread reused from frame to frame.
  const std::vector<Vector3>& at(const Tree_walk& walk, const Path_point& x) const
  {
    thread_local std::vector<Vector3> copy;
    copy.resize(m_slot_vertex.size());
    for(std::size_t i = 0; i < walk.roots.size(); ++i)
      Hinge_step::place_root(walk.roots[i], x, copy[3 * i], copy[3 * i + 1], copy[3 * i + 2]);
    std::size_t k = 3 * walk.roots.size();
    for(std::size_t i = 0; i < walk.steps.size(); ++i, k += 3) {
      const Copy_step& c = m_copy_steps[i];
      copy[k] = copy[c.u];
      copy[k + 1] = copy[c.v];
      copy[k + 2] = Hinge_step::place<Hinge_step::Hinge::interpolated>(walk.steps[i], x.normals[i], copy[c.u],
                                                                      copy[c.v], copy[c.o], x);
    }
    return copy;
  }

private:
  struct Copy_step
  {
    std::uint32_t u, v, o;  // the parent's slots of the step's u, v and o
  };

  std::vector<Copy_step> m_copy_steps;
  std::vector<std::uint32_t> m_slot_vertex;
};

// Reconstruction_method::tree: each vertex at its first copy.
class Tree_reconstruction : public Reconstruction_defaults
{
public:
  static constexpr Reconstruction_method method = Reconstruction_method::tree;

  explicit Tree_reconstruction(const Reconstruction_input& input)
    : m_copies(input.walk), m_first_slot(input.walk.number_of_vertices, 0)
  {
    std::vector<bool> seen(m_first_slot.size(), false);
    const std::vector<std::uint32_t>& slot_vertex = m_copies.slot_vertex();
    for(std::uint32_t slot = 0; slot < slot_vertex.size(); ++slot)
      if(!seen[slot_vertex[slot]]) {
        seen[slot_vertex[slot]] = true;
        m_first_slot[slot_vertex[slot]] = slot;
      }
  }

  void positions(const Tree_walk& walk, const World_placement&, const Path_point& x,
                 std::vector<Eigen::Vector3d>& p) const
  {
    const std::vector<Eigen::Vector3d>& copy = m_copies.at(walk, x);
    for(std::size_t v = 0; v < p.size(); ++v) p[v] = copy[m_first_slot[v]];
  }

private:
  Face_copies m_copies;
  std::vector<std::uint32_t> m_first_slot;  // by vertex
};

// Reconstruction_method::average: each vertex at the mean of its copies.
class Average_reconstruction : public Reconstruction_defaults
{
public:
  static constexpr Reconstruction_method method = Reconstruction_method::average;

  explicit Average_reconstruction(const Reconstruction_input& input)
    : m_copies(input.walk), m_copies_per_vertex(input.walk.number_of_vertices, 0)
  {
    for(std::uint32_t v : m_copies.slot_vertex()) ++m_copies_per_vertex[v];
  }

  void positions(const Tree_walk& walk, const World_placement&, const Path_point& x,
                 std::vector<Eigen::Vector3d>& p) const
  {
    const std::vector<Eigen::Vector3d>& copy = m_copies.at(walk, x);
    p.assign(p.size(), Eigen::Vector3d::Zero());
    const std::vector<std::uint32_t>& slot_vertex = m_copies.slot_vertex();
    for(std::size_t slot = 0; slot < copy.size(); ++slot) p[slot_vertex[slot]] += copy[slot];
    for(std::size_t v = 0; v < p.size(); ++v) p[v] /= double(m_copies_per_vertex[v]);
  }

private:
  Face_copies m_copies;
  std::vector<std::uint32_t> m_copies_per_vertex;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_FACE_COPY_WALK_H
