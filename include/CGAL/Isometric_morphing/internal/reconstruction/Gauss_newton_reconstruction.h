// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_RECONSTRUCTION_H

#include <CGAL/Isometric_morphing/Invalid_input.h>
#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/Parallel_for.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Correction_curve.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_fit.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Isometric_energy_terms.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Refined_reconstruction.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Reconstruction_method::gauss_newton (documented there). Each frame's fit starts from a cheap start plus a
// correction:
// - The cheap start: the refined method's frame or the least-squares fit of the walk's copies, whichever has the
//   lower isometric energy E at t = 0.5 (through more keys: summed over the middles of the segments between
//   them; one kind for all frames of a morph, so that neighbouring frames start alike).
// - The correction (a continuation in t, done once at setup): at the anchor times k / 8 (through more keys: of
//   every segment), a long fit from the cheap start plus the correction of the anchors fitted before gives a
//   near-minimum, and its difference to the cheap start is a node of the correction curve (Correction_curve.h,
//   zero at t = 0 and 1 and at every key, where the cheap start is exact, and C1 through them). The anchors
//   are fitted by bisection (4/8, then 2/8 and 6/8, then the odd eighths), so that each starts between fitted
//   neighbours, those of a level at once (fit_anchors()); the first, at t = 0.5, starts from the cheap start
//   alone and gets a longer fit (with the short one the rolled plate ends there at 2.5x the minimum's E).
//   Fitting from both ends inwards puts the cheburashka at 14.7x the minimum near t = 0.1 instead.
// - Where an end of the path lies on another branch of minima than the anchors next to it and the frames pop
//   from one to the other (the source and the target of a dome that pops through), they would pop just before
//   that end, far from both minima. That end's branch is then followed inwards, anchor by anchor, while it is
//   lower than the bisection's, and the frames switch where the two are equal: one pop, where it costs least
//   (follow_end_branches()). Where the frames pass from one branch to the other smoothly, they are kept:
//   coherence first.
// The corrections vary smoothly with t, so every frame starts close to its minimum, in the same basin as its
// neighbours: most frames need no step at all, the others a few Levenberg-Marquardt steps (see
// frame_iterations and Branch::estimated_minimum()). Frames stay independent of each other, and deterministic.
// Where the refined method is exact (E = 0 along the whole line) its frame is returned as it is.
template <class SolverTraits>
class Gauss_newton_reconstruction : public Reconstruction_defaults
{
  typedef Eigen::Vector3d Vector3;
  typedef Eigen::Matrix<double, 1, 1> Root_energy;  // a node value of Branch::root_energies

public:
  static constexpr Reconstruction_method method = Reconstruction_method::gauss_newton;

  explicit Gauss_newton_reconstruction(const Reconstruction_input& input) : m_refined(input)
  {
    if(!(std::isfinite(input.bending_weight) && input.bending_weight >= 0))
      throw Invalid_input("the bending weight must be a finite number of at least 0, got " +
                          number_text(input.bending_weight));
    if(m_refined.uses_exact_walk()) return;
    m_terms.emplace(input.walk.face_vertices, input.key_positions, input.path.timeline());
    Gauss_newton_options options;
    options.bending_weight = input.bending_weight;
    options.max_iterations = frame_iterations;
    options.relative_decrease = frame_relative_decrease;
    try {
      m_fit.emplace(input.walk.number_of_vertices, m_terms->edge_ends, m_terms->hinges, m_terms->mean_lengths(),
                    options);
    } catch(const Gauss_newton_failure& failure) {
      throw Invalid_input(std::string("the Gauss-Newton method cannot be set up: ") + failure.what());
    }
    // The kind of start, picked once (see above) by E at the middle of every segment between two keys.
    std::vector<Vector3> refined(input.walk.number_of_vertices), copies_fit(input.walk.number_of_vertices);
    double refined_energy = 0, copies_fit_energy = 0;
    for(std::size_t s = 0; s < input.path.number_of_segments(); ++s) {
      Path_point middle;
      input.path.evaluate(segment_time(input.path, s, 0.5), middle);
      m_refined.positions(input.walk, input.placement, middle, refined);
      start_from_copies(input.walk, middle, copies_fit);
      refined_energy += energy_at(middle.t, refined);
      copies_fit_energy += energy_at(middle.t, copies_fit);
    }
    m_starts_from_copies = copies_fit_energy < refined_energy;
    fit_anchors(input);
    follow_end_branches(input);
  }

  bool uses_exact_walk() const { return m_refined.uses_exact_walk(); }
  // The edge-vector fit's and, where the walk is not exact, the preconditioner's.
  std::size_t number_of_factorizations() const { return m_refined.number_of_factorizations() + (m_fit ? 1 : 0); }

  void positions(const Tree_walk& walk, const World_placement& placement, const Path_point& x,
                 std::vector<Vector3>& p) const
  {
    cheap_start(walk, placement, x, p);
    if(!m_fit) return;  // exact
    fit_frame(branch_at(x.t), x, p);
  }

private:
  // The budgets: a frame's fit (its other options are the defaults) and an anchor's. A frame whose start is
  // within 1.1x of the minimum's E estimated from the anchors takes no step (most frames away from the ends: the
  // start costs 2-3 DG frames, each step about as much again). The others stop at the first step that lowers E
  // by less than 3%, after at most 4 (all but t = 0.5 on the rolled plate, whose start is 2x-40x the estimate
  // between the anchors; t = 0.6-0.9 on the cheburashka, 2x-5x), or at their third rejected step in a row, as
  // every fit does (Gauss_newton_options).
  // Stopping them as soon as E is within 1.1x of the estimate too left the cheburashka at 1.32x the minimum at
  // t = 0.9 (its anchor at 7/8 is above the minimum there). A single step left the plate's frame at t = 0.975 at
  // 15x the minimum's E and the cheburashka's at t = 0.8 at 1.9x; two steps the plate's at 1.8x.
  static constexpr int frame_iterations = 4;
  static constexpr double frame_relative_decrease = 0.03;
  static constexpr double frame_energy_margin = 1.1;
  // The first anchor starts from the cheap start alone, often far from the minimum (the rolled plate: E 700x
  // the minimum's): it gets a long fit; the others start from the correction of their neighbours. Most steps
  // use all their conjugate-gradient iterations. The first anchor's need 100: with 50 or 30 the cheburashka's
  // ends in another basin (E 1.8x-2.2x higher). The others' need 30: with 30, a tolerance of 1e-2 for all and
  // shortened steps (Gauss_newton_fit) the setup takes 1.4x-1.9x fewer iterations than with 60, 1e-3 for the
  // first and no shortening, and every anchor ends within 0.2% of that E or lower (7 pairs, tried).
  static Gauss_newton_options anchor_options(Gauss_newton_options options, bool first)
  {
    options.max_iterations = first ? 60 : 30;
    options.max_cg_iterations = first ? 100 : 30;
    options.cg_tolerance = 1e-2;
    options.relative_decrease = first ? 1e-4 : 1e-3;
    return options;
  }
  static constexpr int anchor_intervals = 8;  // anchors at k / 8, 0 < k < 8
  static constexpr double other_branch_ratio = 2;  // a frame's E this far below the estimate: another branch

  void cheap_start(const Tree_walk& walk, const World_placement& placement, const Path_point& x,
                   std::vector<Vector3>& p) const
  {
    if(m_starts_from_copies) start_from_copies(walk, x, p);
    else m_refined.positions(walk, placement, x, p);
  }

  // Fits p at t; returns its E.
  double fit_at(double t, std::vector<Vector3>& p, const Gauss_newton_options& options) const
  {
    thread_local std::vector<double> lengths, angles;
    lengths = m_terms->lengths_at(t);
    angles = m_terms->angles_at(t);
    try {
      return m_fit->fit(lengths, angles, p, options).energy;
    } catch(const Gauss_newton_failure& failure) {
      throw Invalid_input("the Gauss-Newton method fails at t = " + number_text(t) + ": " + failure.what());
    }
  }

  // The correction curve (see the top of this class), a bisection level at a time: the anchors of a level
  // start from the curve of the levels before it, so they can be fitted at once, on up to
  // input.number_of_threads threads, with the same result for any number. Through more than two keys every
  // segment between two keys has its anchors, and the curve is zero at every key, where the cheap start passes
  // through the key.
  void fit_anchors(const Reconstruction_input& input)
  {
    const Shape_path& path = input.path;
    m_middle = empty_branch(input);
    bool first = true;
    const std::vector<std::vector<int> > levels = anchor_levels();
    for(std::size_t l = 0; l < levels.size(); ++l) {
      const std::vector<int>& level_steps = levels[l];
      struct Place
      {
        std::size_t segment;
        double u;
      };
      std::vector<Place> level;
      for(std::size_t s = 0; s < path.number_of_segments(); ++s)
        for(int k : level_steps) level.push_back({s, k / double(anchor_intervals)});
      const Gauss_newton_options options = anchor_options(input, first, level.size());
      std::vector<Anchor> anchors(level.size());
      parallel_for(level.size(), input.number_of_threads, [&](std::size_t i) {
        anchors[i] = fit_anchor(input, m_middle, segment_time(path, level[i].segment, level[i].u), options);
      });
      for(std::size_t i = 0; i < level.size(); ++i)
        m_middle.insert(level[i].segment, level[i].u, std::move(anchors[i]));
      first = false;
      // each level about half of what is left: the first, one long fit, about half the setup
      input.report(1 - std::ldexp(1.0, -int(l + 1)));
    }
  }

  // The anchors' options, `fits` of them at once. The threads left over by them (all but one for the first
  // anchor of two poses) share each anchor's fit, up to 4 a fit (the solves of its preconditioner use at
  // most 2) and not more than the cores (its steps wait for every thread of the team), on meshes of 10000
  // vertices or more: the first anchor's fit on 2 threads took 0.89x the time of one on the cow (11.7k vertices)
  // and 0.82x on the ogre (20k), but 1.03x-1.06x on the wolf (5.1k) and the punch (4.4k), 1.0x-1.6x on the cactus
  // (5.3k), 1.7x on the cheburashka (6.7k) and 0.85x-1.35x on the finger (2k): a step of a small mesh is too short
  // for the threads' hand-offs.
  Gauss_newton_options anchor_options(const Reconstruction_input& input, bool first, std::size_t fits) const
  {
    Gauss_newton_options options = anchor_options(m_fit->options(), first);
    options.progress = &input.progress;
    if(input.walk.number_of_vertices >= 10000) {
      const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
      options.number_of_threads =
        std::clamp<std::size_t>(input.number_of_threads / fits, 1, std::min<std::size_t>(4, cores));
    }
    return options;
  }

  // An end of the path on another branch, where the frames pop (see the top of this class). The frames near
  // the end show it: one whose fit ends below half the minimum's E estimated from the bisection's anchors has
  // fallen into another, lower basin (the popping dome of test_gauss_newton_method at t = 31/32: 0.27x). A frame
  // above the estimate is not a sign: it lies between the branches, and the frames pass from one to the other
  // smoothly (the ogre: 1.5x-3.9x at 3/32 to 1/32 from its end, with a jump ratio of 1.26 over 41 frames,
  // where a switch between its branches, 25 median steps apart, would be a jump). Then
  // the end's branch is followed inwards, an anchor of the end's segment at a time, from the cheap start alone
  // (the first) and then from the branch's correction so far, for as long as it is lower than the bisection's
  // anchor there; the path switches where the two anchors' E are equal (interpolated linearly between the last
  // anchor where the end's branch is lower and the first where it is not).
  void follow_end_branches(const Reconstruction_input& input)
  {
    const Shape_path& path = input.path;
    const std::size_t segments[2] = {0, path.number_of_segments() - 1};
    const double checked[3] = {1.0 / 32, 1.0 / 16, 3.0 / 32};  // from the end, in its segment's u
    // Whether a checked frame's E lies below the estimate by more than other_branch_ratio, both ends' frames at
    // once.
    std::vector<char> off_branch(6);
    parallel_for(off_branch.size(), input.number_of_threads, [&](std::size_t i) {
      const int end = int(i / 3);
      const double d = checked[i % 3];
      Path_point x;
      input.path.evaluate(segment_time(path, segments[end], end == 0 ? d : 1 - d), x);
      std::vector<Vector3> p(input.walk.number_of_vertices);
      cheap_start(input.walk, input.placement, x, p);
      const double energy = fit_frame(m_middle, x, p), estimate = m_middle.estimated_minimum(x);
      off_branch[i] = other_branch_ratio * energy < estimate;
    });
    for(int end = 0; end < 2; ++end) {
      const std::size_t s = segments[end];
      auto from_end = [&](double d) { return end == 0 ? d : 1 - d; };  // the segment's u at d from the end
      if(!(off_branch[3 * end] || off_branch[3 * end + 1] || off_branch[3 * end + 2])) continue;
      End_branch branch{empty_branch(input), from_end(1.0)};
      double last_gain = 0, last_u = 0;  // where the end's branch was last lower, by how much
      for(int k = 1; k < anchor_intervals; ++k) {
        const double u = from_end(k / double(anchor_intervals));
        const bool first = k == 1;
        Anchor anchor = fit_anchor(input, branch.branch, segment_time(path, s, u), anchor_options(input, first, 1));
        const double gain = m_middle.anchor_energy(s, u) - anchor.energy;
        branch.branch.insert(s, u, std::move(anchor));
        if(gain <= 0) {
          if(!first) branch.switch_time = u + (last_u - u) * -gain / (last_gain - gain);
          break;
        }
        last_gain = gain;
        last_u = u;
      }
      if(last_gain > 0) {
        branch.switch_time = segment_time(path, s, branch.switch_time);
        m_ends[end] = std::move(branch);
      }
    }
  }

  // The time at parameter u of the segment from key s to key s + 1.
  static double segment_time(const Shape_path& path, std::size_t s, double u)
  {
    const Key_timeline& keys = path.timeline();
    return keys.time(s) + u * keys.duration(s);
  }

  struct Anchor
  {
    double t = 0, energy = 0;
    std::vector<Vector3> correction;  // the fit minus the cheap start
  };

  // The frames' starts on one branch of minima: the correction curve of its anchors, and their E.
  struct Branch
  {
    Correction_curve corrections;
    std::vector<Node_curve<Root_energy> > root_energies;  // by segment, in its u: the square root of each E

    void insert(std::size_t segment, double u, Anchor anchor)
    {
      root_energies[segment].insert(u, {Root_energy::Constant(std::sqrt(anchor.energy))});
      corrections.insert(anchor.t, std::move(anchor.correction));
    }

    // The minimum's E at the path point x, estimated from the anchors' of its segment: their square roots
    // interpolated like the corrections, on the segment alone (near a key the minimum's E grows as the square
    // of the distance, so its root is close to a parabola on each side, with a kink at the key).
    double estimated_minimum(const Path_point& x) const { return anchor_energy(x.segment, x.u); }

    // The same at parameter u of segment s (an anchor's own E at its u).
    double anchor_energy(std::size_t s, double u) const
    {
      std::vector<Root_energy> root(1, Root_energy::Zero());
      root_energies[s].add_to(u, root);
      const double r = std::max(root[0][0], 0.0);
      return r * r;
    }
  };

  // An end's branch, which the frames between that end and `switch_time` follow.
  struct End_branch
  {
    Branch branch;
    double switch_time;
  };

  // The anchor at t, from the cheap start plus the branch's correction so far.
  Anchor fit_anchor(const Reconstruction_input& input, const Branch& branch, double t,
                    const Gauss_newton_options& options) const
  {
    Anchor anchor;
    anchor.t = t;
    std::vector<Vector3> start(input.walk.number_of_vertices);
    Path_point x;
    input.path.evaluate(t, x);
    cheap_start(input.walk, input.placement, x, start);
    anchor.correction = start;
    branch.corrections.add_to(t, anchor.correction);
    anchor.energy = fit_at(t, anchor.correction, options);
    for(std::size_t v = 0; v < start.size(); ++v) anchor.correction[v] -= start[v];
    return anchor;
  }

  // The frame at x on `branch` from the cheap start p: the branch's correction, then a fit; returns its E.
  double fit_frame(const Branch& branch, const Path_point& x, std::vector<Vector3>& p) const
  {
    branch.corrections.add_to(x.t, p);
    Gauss_newton_options options = m_fit->options();
    options.good_start_energy = frame_energy_margin * branch.estimated_minimum(x);
    return fit_at(x.t, p, options);
  }

  const Branch& branch_at(double t) const
  {
    if(m_ends[0] && t < m_ends[0]->switch_time) return m_ends[0]->branch;
    if(m_ends[1] && t > m_ends[1]->switch_time) return m_ends[1]->branch;
    return m_middle;
  }

  // A branch with no anchor yet: its correction zero at every key.
  static Branch empty_branch(const Reconstruction_input& input)
  {
    Branch branch;
    const Shape_path& path = input.path;
    for(std::size_t key = 1; key + 1 < path.number_of_keys(); ++key)
      branch.corrections.insert(path.timeline().time(key),
                                std::vector<Vector3>(input.walk.number_of_vertices, Vector3::Zero()));
    branch.root_energies.resize(path.number_of_segments());
    return branch;
  }

  // {4}, {2, 6}, {1, 3, 5, 7}: by bisection, each anchor between two of the levels before (or the ends)
  static std::vector<std::vector<int> > anchor_levels()
  {
    std::vector<std::vector<int> > levels;
    for(int step = anchor_intervals / 2; step >= 1; step /= 2) {
      levels.emplace_back();
      for(int k = step; k < anchor_intervals; k += 2 * step) levels.back().push_back(k);
    }
    return levels;
  }

  // The least-squares fit of the walk's copies at the path point x.
  void start_from_copies(const Tree_walk& walk, const Path_point& x, std::vector<Vector3>& p) const
  {
    thread_local std::vector<Vector3> targets;
    p.assign(p.size(), Vector3::Zero());
    m_refined.face_copy_fit().fit_copies(walk, x, targets, p);
  }

  double energy_at(double t, const std::vector<Vector3>& p) const
  {
    return m_fit->energy(m_terms->lengths_at(t), m_terms->angles_at(t), p);
  }

  static std::string number_text(double x) { return (std::ostringstream() << x).str(); }

  Refined_reconstruction<SolverTraits> m_refined;
  std::optional<Isometric_energy_terms> m_terms;  // where the walk is not exact
  std::optional<Gauss_newton_fit<SolverTraits> > m_fit;
  bool m_starts_from_copies = false;  // the least-squares fit of the copies rather than the refined frame
  Branch m_middle;  // the bisection's anchors (empty where the walk is exact)
  std::optional<End_branch> m_ends[2];  // the start's and the end's branch, where they are other ones
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_GAUSS_NEWTON_RECONSTRUCTION_H
