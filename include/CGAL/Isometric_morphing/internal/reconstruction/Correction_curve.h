// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_CORRECTION_CURVE_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_CORRECTION_CURVE_H

#include <CGAL/Isometric_morphing/internal/Keyframe_curves.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// A value per item (a fixed-size Eigen vector: a displacement per vertex in Correction_curve) as a function of t:
// zero at t = 0 and t = 1 and outside (0, 1), given at a few node times in between, and in between them the C1
// cubic in Hermite form of Keyframe_curves.h: Bessel's velocity at a node, and at 0 and 1 the velocity of the
// parabola through that end and the next two nodes, so that the curve is exact for a parabola in t everywhere.
// (With the secant there, the error near the ends stayed at the correction's curvature: 12% of the cactus's
// correction near t = 0, and its frame at t = 0.025 at 1.95x the minimum's E.) Nodes can be added in any order
// (the curve depends on the set of nodes only); an addition changes the curve on the segments next to the new
// node and next to its neighbours (their velocities change).
template <class Value>
class Node_curve
{
public:
  bool empty() const { return m_nodes.empty(); }

  // Adds the node (t, a value per item), 0 < t < 1, at a time not already given.
  void insert(double t, std::vector<Value> values)
  {
    const auto after = std::upper_bound(m_nodes.begin(), m_nodes.end(), t,
                                        [](double s, const Node& node) { return s < node.t; });
    m_nodes.insert(after, Node{t, std::move(values)});
  }

  // p += the curve at t
  void add_to(double t, std::vector<Value>& p) const
  {
    if(!(t > 0 && t < 1) || m_nodes.empty()) return;
    std::size_t s = 0;  // the segment from node s to node s + 1 (see time())
    while(time(s + 1) < t) ++s;
    const double h = duration(s), u = (t - time(s)) / h;
    const double w_start = start_weight(u), w_end = end_weight(u);
    for(std::size_t v = 0; v < p.size(); ++v) {
      const Value a = value(s, v), b = value(s + 1, v), secant = chord(s, v);
      p[v] += (1 - u) * a + u * b + h * (w_start * (velocity(s, v) - secant) + w_end * (velocity(s + 1, v) - secant));
    }
  }

private:
  // Item v's velocity at node k: Bessel's inside, the end parabola's at t = 0 and 1.
  Value velocity(std::size_t k, std::size_t v) const
  {
    if(k == 0) return end_velocity(chord(0, v), duration(0), chord(1, v), duration(1));
    if(k == m_nodes.size() + 1)
      return end_velocity(chord(k - 1, v), -duration(k - 1), chord(k - 2, v), -duration(k - 2));
    return bessel_velocity(chord(k - 1, v), duration(k - 1), chord(k, v), duration(k));
  }

  // The velocity at an end of the parabola through that end and the next two nodes: `first` is the secant of
  // the end's segment, of signed duration `h_first` (negative at t = 1, going backwards), `second` the next
  // segment's.
  static Value end_velocity(const Value& first, double h_first, const Value& second, double h_second)
  {
    return first - h_first * (second - first) / (h_first + h_second);
  }

  struct Node
  {
    double t;
    std::vector<Value> values;
  };

  // nodes 0 .. m_nodes.size() + 1: t = 0, the given ones, t = 1
  double time(std::size_t k) const { return k == 0 ? 0.0 : k > m_nodes.size() ? 1.0 : m_nodes[k - 1].t; }
  double duration(std::size_t s) const { return time(s + 1) - time(s); }  // of segment s
  // item v's secant on segment s
  Value chord(std::size_t s, std::size_t v) const { return (value(s + 1, v) - value(s, v)) / duration(s); }
  Value value(std::size_t k, std::size_t v) const
  {
    return k == 0 || k > m_nodes.size() ? Value::Zero() : m_nodes[k - 1].values[v];
  }

  std::vector<Node> m_nodes;  // by time
};

// The displacement of every vertex.
typedef Node_curve<Eigen::Vector3d> Correction_curve;

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_CORRECTION_CURVE_H
