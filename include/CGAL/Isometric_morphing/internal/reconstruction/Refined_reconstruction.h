// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_REFINED_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_REFINED_RECONSTRUCTION_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/Keyframe_curves.h>
#include <CGAL/Isometric_morphing/internal/Parallel_for.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Anderson_acceleration.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Least_squares_reconstruction.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Reconstruction_method::refined (documented there): the least-squares fit of the face copies where they fit
// together exactly; elsewhere the fit of per-face targets turned by each face's own interpolated rotation, then
// local/global iterations on E = sum_f sum_ij |x_j - x_i - R_f e_ij|^2, sped up by Anderson acceleration.
// Along a line (two keys) a face's rotation turns about a fixed axis and its shape is interpolated linearly;
// through more keys both follow C1 curves through the keys' rotations and shapes (Keyframe_curves.h).
template <class SolverTraits>
class Refined_reconstruction : public Reconstruction_defaults
{
  typedef Eigen::Vector3d Vector3;

public:
  static constexpr Reconstruction_method method = Reconstruction_method::refined;

  explicit Refined_reconstruction(const Reconstruction_input& input)
    : m_iterations(input.refinement_iterations), m_tolerance(input.refinement_tolerance)
  {
    if(input.number_of_threads > 1) {
      // The faces' rotations are built on a second thread while the fit is factored (on large meshes the
      // factorization is most of the setup), and dropped if the face copies fit exactly.
      parallel_for(2, input.number_of_threads, [&](std::size_t task) {
        if(task == 0) m_fit.emplace(input.walk);
        else build_face_rotations(input);
      });
      m_exact = m_fit->face_copies_fit_exactly(input.walk, input.path);
      if(m_exact) drop_face_rotations();
    } else {
      m_fit.emplace(input.walk);
      m_exact = m_fit->face_copies_fit_exactly(input.walk, input.path);
      if(!m_exact) build_face_rotations(input);
    }
  }

  bool uses_exact_walk() const { return m_exact; }
  std::size_t number_of_factorizations() const { return m_fit->edge_fit().number_of_factorizations(); }
  // The factored fit of the faces' edge vectors (the least-squares method's, shared by the Gauss-Newton method).
  const Face_copy_fit<SolverTraits>& face_copy_fit() const { return *m_fit; }

  void positions(const Tree_walk& walk, const World_placement& placement, const Path_point& x,
                 std::vector<Vector3>& p) const
  {
    thread_local std::vector<Vector3> targets;
    p.assign(p.size(), Vector3::Zero());
    if(m_exact) {
      m_fit->fit_copies(walk, x, targets, p);
      return;
    }
    rotated_face_targets(walk, placement, x, targets);
    for(const Root_placement& r : walk.roots) p[r.a] = Vector3::Zero();  // the pinned vertices
    m_fit->edge_fit().fit(targets, p);
    refine(walk, x, targets, p);
  }

private:
  // A face's rotation from source to target (a line) and its source plane's frame (u, v), in the world.
  struct Face_turn
  {
    Vector3 axis;
    double angle;  // in [0, pi]
    Vector3 u, v;
  };

  // The edges j -> j+1 of a face in 2D, in the frame (u, v) of its source plane: in the source, and in the
  // target turned back by the face's rotation. The local step reads these only: they are kept apart, small.
  struct Face_shape
  {
    Eigen::Vector2d source[3], target[3];
    Eigen::Vector2d at(std::size_t j, double t) const { return (1 - t) * source[j] + t * target[j]; }
  };

  // Through more keys: a face's edges in 2D as above, in every key turned back by its rotation from the source.
  struct Face_edges_2
  {
    Eigen::Vector2d edge[3];
  };

  // The rest edges of `face` at the path point x: its shape interpolated between the keys.
  void rest_edges(std::size_t face, const Path_point& x, Eigen::Vector2d (&rest)[3]) const
  {
    if(m_key_turns.empty()) {
      for(std::size_t j = 0; j < 3; ++j) rest[j] = m_face_shapes[face].at(j, x.t);
      return;
    }
    // The cubic Hermite curve through the keys' shapes with Bessel's velocities (Keyframe_curves.h).
    const std::size_t K = m_keys.number_of_keys(), s = x.segment;
    const double h = m_keys.duration(s), u = x.u;
    const Face_edges_2 &a = m_key_shapes[face * K + s], &b = m_key_shapes[face * K + s + 1];
    const Face_edges_2 &va = m_shape_velocities[face * K + s], &vb = m_shape_velocities[face * K + s + 1];
    for(std::size_t j = 0; j < 3; ++j) {
      const Eigen::Vector2d chord = (b.edge[j] - a.edge[j]) / h;
      rest[j] = (1 - u) * a.edge[j] + u * b.edge[j] +
                h * (start_weight(u) * (va.edge[j] - chord) + end_weight(u) * (vb.edge[j] - chord));
    }
  }

  // The local/global iterations x <- G(x), accelerated. An accelerated x whose energy is higher than the last
  // one is replaced by the plain G(x), and the history restarts: the energy never increases.
  void refine(const Tree_walk& walk, const Path_point& x, std::vector<Vector3>& targets, std::vector<Vector3>& p) const
  {
    const Eigen::Index size = Eigen::Index(3 * p.size());
    auto flat = [size](std::vector<Vector3>& v) { return Eigen::Map<Eigen::VectorXd>(v[0].data(), size); };
    thread_local std::vector<Vector3> plain;  // G(x)
    thread_local Anderson_acceleration anderson;
    anderson.start(size);
    bool accelerated = false;
    double previous_energy = std::numeric_limits<double>::infinity();
    for(std::size_t iteration = 0; iteration < m_iterations; ++iteration) {
      double energy = local_step(walk, x, p, targets);
      if(accelerated && energy > previous_energy) {
        p = plain;
        anderson.restart();
        energy = local_step(walk, x, p, targets);
      }
      if(iteration > 0 && previous_energy - energy <= m_tolerance * previous_energy)
        break;
      previous_energy = energy;

      // No acceleration now or later (the last iterations): the plain step, in place.
      const std::size_t left = m_iterations - iteration - 1;
      if(left == 0 || (left == 1 && !anderson.has_previous())) {
        m_fit->edge_fit().fit(targets, p);
        accelerated = false;
        continue;
      }
      plain = p;
      m_fit->edge_fit().fit(targets, plain);
      const Eigen::VectorXd image = flat(plain), residual = image - flat(p);
      if(residual.norm() <= 1e-14 * (image.norm() + 1e-300)) {
        p = plain;
        break;
      }
      // The last iteration takes the plain G(x): an accelerated x would go out unchecked.
      accelerated = anderson.record(image, residual) && iteration + 1 < m_iterations;
      if(accelerated)
        flat(p) = anderson.accelerated(image, residual);
      else
        p = plain;
    }
  }

  // The local step at positions p: turns each face's rest triangle at time t (its edges in 2D, in a frame of
  // its plane) to the rotation that fits the current triangle best, writes the turned edges into `targets` and
  // returns the energy E for them. The best rotation of a triangle's edges onto another's takes normal onto
  // normal and then turns about it by the 2D Procrustes angle: in the frames (u, v) of the two planes, a closed
  // form without trigonometry or SVD.
  double local_step(const Tree_walk& walk, const Path_point& x, const std::vector<Vector3>& p,
                    std::vector<Vector3>& targets) const
  {
    const std::vector<std::uint32_t>& corners = walk.face_vertices;
    double energy = 0;
    for(std::size_t slot = 0; slot < targets.size(); slot += 3) {
      Eigen::Vector2d rest[3];
      rest_edges(slot / 3, x, rest);
      Vector3 current[3];
      for(std::size_t j = 0; j < 3; ++j) current[j] = p[corners[slot + (j + 1) % 3]] - p[corners[slot + j]];
      const Vector3 normal = current[0].cross(current[1]);
      const double normal_norm = normal.norm(), u_norm = current[0].norm();
      if(normal_norm > 0 && u_norm > 0) {  // else a degenerate current face keeps its last targets
        // Reciprocals: divisions cost here as much as all the rest of the step.
        const Vector3 u = current[0] * (1 / u_norm), v = normal.cross(u) * (1 / normal_norm);
        double cosine = 0, sine = 0;
        for(std::size_t j = 0; j < 3; ++j) {
          const Eigen::Vector2d& a = rest[j];
          const double bu = current[j].dot(u), bv = current[j].dot(v);
          cosine += a.x() * bu + a.y() * bv;
          sine += a.x() * bv - a.y() * bu;
        }
        const double h = std::sqrt(cosine * cosine + sine * sine);
        if(h > 0) {
          const double inverse = 1 / h;
          cosine *= inverse;
          sine *= inverse;
        } else {
          cosine = 1;
        }
        for(std::size_t j = 0; j < 3; ++j) {
          const Eigen::Vector2d& a = rest[j];
          targets[slot + j] = (cosine * a.x() - sine * a.y()) * u + (sine * a.x() + cosine * a.y()) * v;
        }
      }
      for(std::size_t j = 0; j < 3; ++j) energy += (current[j] - targets[slot + j]).squaredNorm();
    }
    return energy;
  }

  // The rotation of a face from its source triangle s to another pose's g (both about their centroids) in the
  // world: its normal onto the other normal, then the best turn about it (2D Procrustes).
  static Eigen::Quaterniond face_rotation(const Vector3 (&s)[3], const Vector3 (&g)[3])
  {
    const Vector3 target_normal = g[0].cross(g[1]).normalized();
    const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(s[0].cross(s[1]), target_normal);
    double cosine = 0, sine = 0;  // of the best turn about the target normal
    for(std::size_t j = 0; j < 3; ++j) {
      const Vector3 tilted = tilt * s[j];
      cosine += tilted.dot(g[j]);
      sine += target_normal.dot(tilted.cross(g[j]));
    }
    return Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(sine, cosine), target_normal)) * tilt;
  }

  // A face's corners in key k about their centroid, in the world.
  static void centred_corners(const Reconstruction_input& input, std::size_t k, const std::uint32_t* corner,
                              Vector3 (&x)[3])
  {
    for(std::size_t j = 0; j < 3; ++j) x[j] = input.key_positions[k][corner[j]];
    const Vector3 centroid = (x[0] + x[1] + x[2]) / 3;
    for(std::size_t j = 0; j < 3; ++j) x[j] -= centroid;
  }

  // The per-face data, in the order of faces(mesh). A line: the face's rotation from source to target in the
  // world as an axis and an angle, and its edges in the source and in the target turned back. More keys: the
  // C1 curve of its rotations through the keys, and its edges in every key turned back, with their velocities.
  void build_face_rotations(const Reconstruction_input& input)
  {
    const std::vector<std::uint32_t>& corners = input.walk.face_vertices;
    const std::size_t faces = corners.size() / 3, K = input.key_positions.size();
    m_keys = input.path.timeline();
    m_face_turns.resize(faces);
    if(K == 2) m_face_shapes.resize(faces);
    else {
      m_key_turns.reserve(faces);
      m_key_shapes.resize(faces * K);
      m_shape_velocities.resize(faces * K);
    }
    for(std::size_t face = 0; face < faces; ++face) {
      const std::uint32_t* corner = &corners[3 * face];
      Vector3 s[3], g[3];
      centred_corners(input, 0, corner, s);
      Face_turn& turn = m_face_turns[face];
      const Vector3 u = (s[1] - s[0]).normalized(), v = s[0].cross(s[1]).normalized().cross(u);
      turn.u = u;
      turn.v = v;
      auto in_plane = [&](const Vector3& edge) { return Eigen::Vector2d(edge.dot(u), edge.dot(v)); };
      if(K == 2) {
        centred_corners(input, 1, corner, g);
        const Eigen::Quaterniond rotation = face_rotation(s, g);
        const Eigen::AngleAxisd axis_angle(rotation);
        turn.axis = axis_angle.axis();
        turn.angle = axis_angle.angle();
        const Eigen::Quaterniond back = rotation.conjugate();
        Face_shape& shape = m_face_shapes[face];
        for(std::size_t j = 0; j < 3; ++j) {
          shape.source[j] = in_plane(s[(j + 1) % 3] - s[j]);
          shape.target[j] = in_plane(back * (g[(j + 1) % 3] - g[j]));
        }
        continue;
      }
      std::vector<Eigen::Isometry3d> rotations(K, Eigen::Isometry3d::Identity());
      for(std::size_t k = 0; k < K; ++k) {
        centred_corners(input, k, corner, g);
        const Eigen::Quaterniond rotation = k == 0 ? Eigen::Quaterniond::Identity() : face_rotation(s, g);
        rotations[k].linear() = rotation.toRotationMatrix();
        const Eigen::Quaterniond back = rotation.conjugate();
        for(std::size_t j = 0; j < 3; ++j) m_key_shapes[face * K + k].edge[j] = in_plane(back * (g[(j + 1) % 3] - g[j]));
      }
      m_key_turns.emplace_back(m_keys, std::move(rotations));
      // The shapes' velocities at the keys: the segments' own at the ends, Bessel's inside.
      auto chord = [&](std::size_t seg, std::size_t j) {
        return Eigen::Vector2d((m_key_shapes[face * K + seg + 1].edge[j] - m_key_shapes[face * K + seg].edge[j]) /
                               m_keys.duration(seg));
      };
      for(std::size_t j = 0; j < 3; ++j) {
        m_shape_velocities[face * K].edge[j] = chord(0, j);
        m_shape_velocities[face * K + K - 1].edge[j] = chord(K - 2, j);
        for(std::size_t k = 1; k + 1 < K; ++k)
          m_shape_velocities[face * K + k].edge[j] =
            bessel_velocity(chord(k - 1, j), m_keys.duration(k - 1), chord(k, j), m_keys.duration(k));
      }
    }
  }

  // Gives the rotations' memory back (move-assigned empty vectors), where the face copies fit exactly.
  void drop_face_rotations()
  {
    m_face_turns = decltype(m_face_turns)();
    m_face_shapes = decltype(m_face_shapes)();
    m_key_turns = decltype(m_key_turns)();
    m_key_shapes = decltype(m_key_shapes)();
    m_shape_velocities = decltype(m_shape_velocities)();
  }

  // The start where the face copies do not fit together, in the style of a deformation-gradient interpolation:
  // every face on its own, its shape interpolated linearly between its source and (turned back) target shapes,
  // turned by its own rotation interpolated in the world (the angle linearly about a fixed axis, which is
  // slerp), taken to the component's canonical frame at t. Unlike the walk's copies these do not drift along
  // the tree: neighbouring faces turn alike, so their targets agree to first order. Writes the target edge
  // vectors, three per face in the order of faces(mesh).
  void rotated_face_targets(const Tree_walk& walk, const World_placement& placement, const Path_point& x,
                            std::vector<Vector3>& targets) const
  {
    const std::vector<std::uint32_t>& corners = walk.face_vertices;
    targets.resize(corners.size());
    const std::vector<Canonical_frame> to_canonical = placement.frames_at(x.t);  // from the world, by component
    const double t = x.t;
    for(std::size_t face = 0; face < m_face_turns.size(); ++face) {
      const Face_turn& turn = m_face_turns[face];
      const Eigen::Matrix3d& frame = to_canonical[placement.component_of_vertex(corners[3 * face])].rotation;
      Vector3 u, v;
      if(m_key_turns.empty()) {
        // Rodrigues' formula: x turned by the angle t * angle about the axis.
        const double cosine = std::cos(t * turn.angle), sine = std::sin(t * turn.angle);
        auto turned = [&](const Vector3& y) {
          return Vector3(frame *
                         (cosine * y + sine * turn.axis.cross(y) + (1 - cosine) * turn.axis.dot(y) * turn.axis));
        };
        u = turned(turn.u);
        v = turned(turn.v);
      } else {
        const Eigen::Matrix3d rotation = frame * m_key_turns[face].at(x.segment, x.u).linear();
        u = rotation * turn.u;
        v = rotation * turn.v;
      }
      Eigen::Vector2d rest[3];
      rest_edges(face, x, rest);
      for(std::size_t j = 0; j < 3; ++j) targets[3 * face + j] = rest[j].x() * u + rest[j].y() * v;
    }
  }

  std::optional<Face_copy_fit<SolverTraits> > m_fit;  // not movable: built in place
  std::size_t m_iterations;
  double m_tolerance;
  bool m_exact = false;                   // the face copies fit together exactly (tested once, at setup)
  std::vector<Face_turn> m_face_turns;    // where they do not, by face (of more keys: the frame (u, v) only)
  std::vector<Face_shape> m_face_shapes;  // the same, a line
  Key_timeline m_keys = Key_timeline::uniform(2);
  std::vector<Keyframe_motion_curve> m_key_turns;  // more keys: by face, the rotations (no translation)
  std::vector<Face_edges_2> m_key_shapes, m_shape_velocities;  // more keys: by face, then key
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_REFINED_RECONSTRUCTION_H
