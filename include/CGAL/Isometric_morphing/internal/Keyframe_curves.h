// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_KEYFRAME_CURVES_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_KEYFRAME_CURVES_H

// The shape-space curves of a keyframe path (Shape_path.h, World_placement.h, Refined_reconstruction.h): edge
// lengths and face normals that pass through K >= 2 keys at increasing times, with a velocity that is continuous at
// every key (C1), where chaining two-pose morphs key to key has a kink.
//
// Both curves are a correction on top of the chained two-pose morph of each segment (lerp for lengths, the
// slerp of `Direction_interpolation`, with its antipodal rule, for normals), written in cubic Hermite form:
//
//   c(u) = chain(u) + h (H1(u) (m_k - s_k(0)) + H2(u) (m_k+1 - s_k(1))),   u = (t - t_k) / h,  h = t_k+1 - t_k,
//   H1(u) = u (1 - u)^2,  H2(u) = -u^2 (1 - u),
//
// s_k the chained path's own velocity and m_k the velocity the curve has at key k. H1 and H2 vanish at both ends
// (the keys are passed exactly) and their derivatives are (1, 0) at u = 0 and (0, 1) at u = 1, so the velocity
// at key k is m_k on both sides. m_k is Bessel's tangent, the velocities of the two segments at the key weighted
// by the other segment's duration (the derivative of the parabola through three keys: a quadratic motion is
// reproduced exactly on interior segments); at the first and last key it is the segment's own velocity. With
// K = 2 both corrections are exactly zero and the curves are today's two-pose morph, bit for bit.
//
// Lengths stay valid triangles. A cubic through valid keys can leave the triangle-inequality cone (its Hermite
// weights are negative in places); a cubic lies in the convex hull of its Bezier control points P_k,
// P_k + h m_k / 3, P_k+1 - h m_k+1 / 3, P_k+1, and the cone is convex, so it suffices that the control points are
// in the cone. Each key's velocity is scaled by one factor in [0, 1] (the same on both sides of the key: C1 is
// kept), the largest for which every face's triangle-inequality slack at both control points next to the key is
// at least half its slack at the key. Every frame then has every slack at least half the smaller key's: no face
// degenerates, and no length reaches zero.
//
// Normals: the correction is applied through the exponential map of the sphere at the chained point (the
// correction projected onto its tangent plane), so every value is a unit vector whatever its size. The rigid
// motion of a component (its world placement) follows the same scheme on screws (Keyframe_motion_curve).

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/interpolation.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The times of the keys, strictly increasing, and the segment of a time.
class Key_timeline
{
public:
  struct Location
  {
    std::size_t segment;  // from key `segment` to key `segment + 1`
    double u;             // in [0, 1]
  };

  explicit Key_timeline(std::vector<double> times) : m_times(std::move(times))
  {
    if(m_times.size() < 2)
      throw Invalid_input("a keyframe path needs at least two keys, not " + std::to_string(m_times.size()));
    for(std::size_t k = 0; k < m_times.size(); ++k) {
      if(!std::isfinite(m_times[k]))
        throw Invalid_input("the time of key " + std::to_string(k) + " is not a finite number");
      if(k > 0 && !(m_times[k] > m_times[k - 1]))
        throw Invalid_input("the time of key " + std::to_string(k) + " (" + number(m_times[k]) +
                            ") is not greater than the time of key " + std::to_string(k - 1) + " (" +
                            number(m_times[k - 1]) + ")");
    }
  }

  // K keys at k / (K - 1): the first at 0, the last at 1 exactly.
  static Key_timeline uniform(std::size_t keys)
  {
    std::vector<double> times;
    for(std::size_t k = 0; k < keys; ++k) times.push_back(keys < 2 ? 0.0 : double(k) / double(keys - 1));
    return Key_timeline(std::move(times));
  }

  std::size_t number_of_keys() const { return m_times.size(); }
  double time(std::size_t key) const { return m_times[key]; }
  double duration(std::size_t segment) const { return m_times[segment + 1] - m_times[segment]; }

  // A key's own time gives u = 0 in the segment that starts there (u = 1 in the last segment for the last key).
  Location locate(double t) const
  {
    if(!(t >= m_times.front() && t <= m_times.back()))
      throw Invalid_input("the time " + number(t) + " is outside the keys' times [" + number(m_times.front()) +
                          ", " + number(m_times.back()) + "]");
    const std::size_t last = m_times.size() - 2;
    const std::size_t segment =
      std::min<std::size_t>(std::upper_bound(m_times.begin(), m_times.end(), t) - m_times.begin() - 1, last);
    return {segment, (t - m_times[segment]) / duration(segment)};
  }

private:
  static std::string number(double x)
  {
    std::ostringstream out;
    out.precision(17);
    out << x;
    return out.str();
  }

  std::vector<double> m_times;
};

// The Hermite weights of the corrections above and their derivatives in u.
inline double start_weight(double u) { return u * (1 - u) * (1 - u); }
inline double end_weight(double u) { return -u * u * (1 - u); }
inline double start_weight_derivative(double u) { return (1 - u) * (1 - 3 * u); }
inline double end_weight_derivative(double u) { return u * (3 * u - 2); }

// Bessel's velocity at a key between a segment of duration `before` ending with velocity `incoming` and one of
// duration `after` starting with velocity `outgoing`.
template <class Value>
Value bessel_velocity(const Value& incoming, double before, const Value& outgoing, double after)
{
  return (after * incoming + before * outgoing) / (before + after);
}

// The edge lengths of a keyframe path (see the top of this file).
class Keyframe_length_curve
{
public:
  // `key_lengths[k][e]` is the length of edge e in key k; `face_edges` the three edges of every face.
  Keyframe_length_curve(const Key_timeline& timeline, std::vector<std::vector<double> > key_lengths,
                        const std::vector<std::array<std::uint32_t, 3> >& face_edges)
    : m_timeline(timeline), m_keys(std::move(key_lengths))
  {
    const std::size_t K = m_timeline.number_of_keys();
    if(m_keys.size() != K)
      throw Invalid_input(std::to_string(m_keys.size()) + " keys of lengths for " + std::to_string(K) + " key times");
    const std::size_t edges = m_keys.front().size();
    for(std::size_t k = 0; k < K; ++k) {
      if(m_keys[k].size() != edges)
        throw Invalid_input("key " + std::to_string(k) + " has " + std::to_string(m_keys[k].size()) +
                            " edge lengths, key 0 has " + std::to_string(edges));
      for(const auto& face : face_edges)
        for(int i = 0; i < 3; ++i)
          if(!(slack(m_keys[k], face, i) > 0))
            throw Invalid_input("the lengths of a face of key " + std::to_string(k) +
                                " violate the triangle inequality");
    }

    // The velocity of every edge at every key, before scaling: the segments' own at the ends, Bessel's inside.
    m_velocities.assign(K, std::vector<double>(edges));
    for(std::size_t e = 0; e < edges; ++e) {
      m_velocities[0][e] = secant(0, e);
      m_velocities[K - 1][e] = secant(K - 2, e);
      for(std::size_t k = 1; k + 1 < K; ++k)
        m_velocities[k][e] = bessel_velocity(secant(k - 1, e), m_timeline.duration(k - 1), secant(k, e),
                                             m_timeline.duration(k));
    }
    // With two keys the velocities are the secant: the path is the line, valid as is.
    m_scale.assign(K, 1.0);
    if(K > 2)
      for(std::size_t k = 0; k < K; ++k) {
        m_scale[k] = valid_scale(k, face_edges);
        for(double& v : m_velocities[k]) v *= m_scale[k];
      }
  }

  const Key_timeline& timeline() const { return m_timeline; }
  std::size_t number_of_edges() const { return m_keys.front().size(); }

  // The factor in [0, 1] of key k's velocities that keeps every frame's triangles valid (1: unchanged).
  double velocity_scale(std::size_t key) const { return m_scale[key]; }

  double length(std::size_t e, double t) const
  {
    const Key_timeline::Location at = m_timeline.locate(t);
    return length(e, at.segment, at.u);
  }

  // On segment s at parameter u in [0, 1].
  double length(std::size_t e, std::size_t s, double u) const
  {
    const double h = m_timeline.duration(s), chord = secant(s, e);
    return interpolate_length(m_keys[s][e], m_keys[s + 1][e], u) +
           h * (start_weight(u) * (m_velocities[s][e] - chord) + end_weight(u) * (m_velocities[s + 1][e] - chord));
  }

  // d length / dt on segment s at parameter u.
  double velocity(std::size_t e, std::size_t s, double u) const
  {
    const double chord = secant(s, e);
    return chord + start_weight_derivative(u) * (m_velocities[s][e] - chord) +
           end_weight_derivative(u) * (m_velocities[s + 1][e] - chord);
  }

  void lengths(double t, std::vector<double>& out) const
  {
    const Key_timeline::Location at = m_timeline.locate(t);
    out.resize(m_keys.front().size());
    for(std::size_t e = 0; e < out.size(); ++e) out[e] = length(e, at.segment, at.u);
  }

private:
  double secant(std::size_t s, std::size_t e) const
  {
    return (m_keys[s + 1][e] - m_keys[s][e]) / m_timeline.duration(s);
  }

  // The slack of the triangle inequality opposite corner i: l_i+1 + l_i+2 - l_i.
  template <class Lengths>
  static double slack(const Lengths& l, const std::array<std::uint32_t, 3>& face, int i)
  {
    return l[face[(i + 1) % 3]] + l[face[(i + 2) % 3]] - l[face[i]];
  }

  // The largest factor beta <= 1 with slack(P_k +- beta h m_k / 3) >= slack(P_k) / 2 for every face and corner,
  // on each side of the key that has a segment.
  double valid_scale(std::size_t k, const std::vector<std::array<std::uint32_t, 3> >& face_edges) const
  {
    const std::size_t K = m_timeline.number_of_keys();
    double beta = 1.0;
    for(const auto& face : face_edges)
      for(int i = 0; i < 3; ++i) {
        const double room = 0.5 * slack(m_keys[k], face, i), rate = slack(m_velocities[k], face, i);
        // The control point after the key moves by +h m / 3, the one before by -h m / 3.
        if(k + 1 < K && rate < 0) beta = std::min(beta, room / (-rate * m_timeline.duration(k) / 3));
        if(k > 0 && rate > 0) beta = std::min(beta, room / (rate * m_timeline.duration(k - 1) / 3));
      }
    return beta;
  }

  Key_timeline m_timeline;
  std::vector<std::vector<double> > m_keys;        // [key][edge]
  std::vector<std::vector<double> > m_velocities;  // [key][edge], scaled
  std::vector<double> m_scale;                     // [key]
};

// The path of one face normal through the keys (see the top of this file).
class Keyframe_direction_curve
{
public:
  // `segments[k]` is the two-pose path of the normal from key k to key k + 1.
  Keyframe_direction_curve(const Key_timeline& timeline, std::vector<Direction_interpolation> segments)
    : m_timeline(timeline), m_segments(std::move(segments))
  {
    const std::size_t K = m_timeline.number_of_keys();
    if(m_segments.size() + 1 != K)
      throw Invalid_input(std::to_string(m_segments.size()) + " normal paths for " + std::to_string(K) + " keys");
    std::vector<Eigen::Vector3d> velocity(K);
    velocity[0] = segment_velocity(0, 0.0);
    velocity[K - 1] = segment_velocity(K - 2, 1.0);
    for(std::size_t k = 1; k + 1 < K; ++k) {
      const Eigen::Vector3d n = m_segments[k].at(0.0);
      const Eigen::Vector3d v = bessel_velocity(segment_velocity(k - 1, 1.0), m_timeline.duration(k - 1),
                                                segment_velocity(k, 0.0), m_timeline.duration(k));
      velocity[k] = v - v.dot(n) * n;  // tangent at the key
    }
    // What the curve adds to each segment's own velocity at its start and end (exactly zero with two keys).
    for(std::size_t s = 0; s + 1 < K; ++s) {
      m_start_correction.push_back(velocity[s] - segment_velocity(s, 0.0));
      m_end_correction.push_back(velocity[s + 1] - segment_velocity(s, 1.0));
    }
  }

  Eigen::Vector3d at(double t) const
  {
    const Key_timeline::Location location = m_timeline.locate(t);
    return at(location.segment, location.u);
  }

  // On segment s at parameter u in [0, 1].
  Eigen::Vector3d at(std::size_t s, double u) const
  {
    const Eigen::Vector3d p = m_segments[s].at(u);
    if(m_start_correction[s].isZero(0) && m_end_correction[s].isZero(0))
      return p;
    Eigen::Vector3d d = m_timeline.duration(s) *
                        (start_weight(u) * m_start_correction[s] + end_weight(u) * m_end_correction[s]);
    d -= d.dot(p) * p;
    const double angle = d.norm();
    return angle == 0 ? p : Eigen::Vector3d(std::cos(angle) * p + std::sin(angle) / angle * d);
  }

private:
  // d n / dt of segment s's own path at parameter u.
  Eigen::Vector3d segment_velocity(std::size_t s, double u) const
  {
    return m_segments[s].derivative(u) / m_timeline.duration(s);
  }

  Key_timeline m_timeline;
  std::vector<Direction_interpolation> m_segments;
  std::vector<Eigen::Vector3d> m_start_correction, m_end_correction;  // by segment
};

// The rigid motion of a component through K key motions (the world placement of a keyframe path), C1: on each
// segment the screw from one key motion to the next (`Screw_motion_interpolation`, in the frame of the first),
// times a small motion E(d(u)) with d(u) = h (H1(u) a + H2(u) b) a velocity correction as above. E(w, v) is the
// turn by |w| about w followed by the translation v: the identity at 0, with derivative (w, v) there, so the
// velocity M^-1 dM/dt at key k is the same from both sides (Bessel's of the two screws', which are both
// constant and both in the frame of key k). With two keys the path is the screw, unchanged.
class Keyframe_motion_curve
{
  typedef Eigen::Matrix<double, 6, 1> Twist;  // angular velocity, then linear

public:
  Keyframe_motion_curve(const Key_timeline& timeline, std::vector<Eigen::Isometry3d> key_motions)
    : m_timeline(timeline), m_keys(std::move(key_motions))
  {
    const std::size_t K = m_timeline.number_of_keys();
    if(m_keys.size() != K)
      throw Invalid_input(std::to_string(m_keys.size()) + " key motions for " + std::to_string(K) + " keys");
    std::vector<Twist> segment_velocity;
    for(std::size_t s = 0; s + 1 < K; ++s) {
      m_segments.emplace_back(m_keys[s].inverse(Eigen::Isometry) * m_keys[s + 1]);
      segment_velocity.push_back(m_segments.back().velocity() / m_timeline.duration(s));
    }
    std::vector<Twist> velocity(K);
    velocity[0] = segment_velocity[0];
    velocity[K - 1] = segment_velocity[K - 2];
    for(std::size_t k = 1; k + 1 < K; ++k)
      velocity[k] = bessel_velocity(segment_velocity[k - 1], m_timeline.duration(k - 1), segment_velocity[k],
                                    m_timeline.duration(k));
    for(std::size_t s = 0; s + 1 < K; ++s) {
      m_start_correction.push_back(velocity[s] - segment_velocity[s]);
      m_end_correction.push_back(velocity[s + 1] - segment_velocity[s]);
    }
  }

  Eigen::Isometry3d at(double t) const
  {
    const Key_timeline::Location location = m_timeline.locate(t);
    return at(location.segment, location.u);
  }

  // On segment s at parameter u in [0, 1].
  Eigen::Isometry3d at(std::size_t s, double u) const
  {
    const Eigen::Isometry3d chained = m_keys[s] * m_segments[s].at(u);
    if(m_start_correction[s].isZero(0) && m_end_correction[s].isZero(0))
      return chained;
    const Twist d = m_timeline.duration(s) *
                    (start_weight(u) * m_start_correction[s] + end_weight(u) * m_end_correction[s]);
    Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
    const double angle = d.head<3>().norm();
    if(angle > 0) correction.linear() = Eigen::AngleAxisd(angle, d.head<3>() / angle).toRotationMatrix();
    correction.translation() = d.tail<3>();
    return chained * correction;
  }

private:
  Key_timeline m_timeline;
  std::vector<Eigen::Isometry3d> m_keys;
  std::vector<Screw_motion_interpolation> m_segments;    // from key s to key s + 1, in the frame of key s
  std::vector<Twist> m_start_correction, m_end_correction;  // by segment
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_KEYFRAME_CURVES_H
