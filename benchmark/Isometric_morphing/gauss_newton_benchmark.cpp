// The `gauss-newton` reconstruction method (internal/reconstruction/Gauss_newton_reconstruction.h) through the
// public Isometric_morph API, on the real pose pairs of ../shared/METRICS.md.
//
// Per pair, over the 9 interior frames of 11: E at t = 0.5 of the start (the better of the refined and
// least-squares frames) and of ours next to the reference minimum (a long run of the Gauss-Newton fit from the
// refined, least-squares and DG frames, the lowest kept), the worst ratio E ours / E reference over the frames
// where a reference was run, the edge-length RMS and the mean dihedral deviation (means over the frames) of
// refined and ours, the mean dihedral deviation of the reference minimum over the frames where it was run, the
// time per frame against DG's measured in interleaved rounds (fastest round of each), the setup time of the
// method on all the machine's threads and on one (one after the other; the benchmark fails if their frames
// differ), and the 41-frame jump ratio. Then, per pair, the targets checked: E/Emin, the RMS against
// refined's, the dihedral deviation against 1.2x the larger of refined's and the minimum's (both over the frames
// where the reference was run), the time against 20x DG's (and the moonshot 5x), the jump ratio.
//
// The reference minimum of a frame is the minimum of its own basin: a long run of the fit from our frame (a
// morph is watched as an animation: a frame on a coherent branch is not judged against another branch's
// minimum). The lowest E that long runs from the refined, least-squares and DG frames find is reported beside it
// ("lowest"): where it is lower, that minimum lies on another branch.
//
// With --branches, the two ends' branches over 41 frames: long runs from t = 0 forwards, each from the frame
// before, and from t = 1 backwards. Printed: E integrated over t (trapezoids) of our frames, of each branch, and
// of the lower path that follows one branch and switches at most once to the other, where the switch lowers the
// integral most, with the jump ratio of that path.
//
// usage: gauss_newton_benchmark [DATA_DIR] [--all-frames] [--branches] [--pair NAME] [--details]
//        (default ../shared/data; --all-frames: the reference at every interior frame, not only at t = 0.5, and
//        at t = 0.025 and 0.975 (the first and last interior frames of 41; reported apart) (slow); --branches:
//        as above (slow); --pair: that pair only; --details: also E ours / E reference at each frame where the
//        reference is run, and the 40 RMS vertex steps behind the jump ratio)

#include <CGAL/Isometric_morphing.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Isometric_energy_terms.h>

#include "real_pairs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace IM = CGAL::Isometric_morphing;
namespace internal = CGAL::Isometric_morphing::internal;
using isometric_morph_io::Kernel;
using isometric_morph_io::Mesh;
typedef Eigen::Vector3d V3;
typedef internal::Gauss_newton_fit<> Fit;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One frame as positions in vertex order (Surface_mesh without garbage: dense indices).
template <class Morph>
std::vector<V3> frame_of(const Mesh& mesh, const Morph& morph, double t)
{
  auto frame = get(CGAL::dynamic_vertex_property_t<Kernel::Point_3>(), mesh);
  morph.pose_at(t, frame);
  std::vector<V3> x;
  x.reserve(mesh.number_of_vertices());
  for(auto v : vertices(mesh)) {
    const Kernel::Point_3 p = get(frame, v);
    x.emplace_back(p.x(), p.y(), p.z());
  }
  return x;
}

// The relative edge-length RMS and the mean dihedral deviation (degrees) of x at time t, as in METRICS.md.
std::pair<double, double> quality(const internal::Isometric_energy_terms& terms, double t, const std::vector<V3>& x)
{
  const auto lengths = terms.lengths_at(t), angles = terms.angles_at(t);
  double sum = 0, dihedral = 0;
  for(std::size_t k = 0; k < terms.edge_ends.size(); ++k) {
    const double r = ((x[terms.edge_ends[k][1]] - x[terms.edge_ends[k][0]]).norm() - lengths[k]) / lengths[k];
    sum += r * r;
  }
  for(std::size_t h = 0; h < terms.hinges.size(); ++h) {
    const auto& q = terms.hinges[h];
    const V3 e = x[q[1]] - x[q[0]];
    const V3 n_f = e.cross(x[q[2]] - x[q[0]]).normalized(), n_g = (x[q[0]] - x[q[1]]).cross(x[q[3]] - x[q[1]]).normalized();
    const double theta = std::atan2(n_f.cross(n_g).dot(e.normalized()), n_f.dot(n_g));
    dihedral += std::abs(std::remainder(theta - angles[h], 2 * CGAL_PI));
  }
  return {std::sqrt(sum / double(terms.edge_ends.size())),
          terms.hinges.empty() ? 0 : dihedral / double(terms.hinges.size()) * 180 / CGAL_PI};
}

double rms_step(const std::vector<V3>& a, const std::vector<V3>& b)
{
  double sum = 0;
  for(std::size_t v = 0; v < a.size(); ++v) sum += (a[v] - b[v]).squaredNorm();
  return std::sqrt(sum / double(a.size()));
}

// The largest RMS vertex step between consecutive frames over the median step (../shared/METRICS.md).
double jump_ratio(const std::vector<std::vector<V3> >& frames, std::vector<double>* steps_out = nullptr)
{
  std::vector<double> steps;
  for(std::size_t k = 1; k < frames.size(); ++k) steps.push_back(rms_step(frames[k - 1], frames[k]));
  if(steps_out) *steps_out = steps;
  std::vector<double> sorted = steps;
  const std::size_t middle = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + middle, sorted.end());
  return sorted[middle] > 0 ? *std::max_element(steps.begin(), steps.end()) / sorted[middle] : 1;
}

// E integrated over [0, 1] by trapezoids, from its values at k / (n - 1).
double integral(const std::vector<double>& e)
{
  double sum = 0;
  for(std::size_t k = 1; k < e.size(); ++k) sum += 0.5 * (e[k - 1] + e[k]);
  return sum / double(e.size() - 1);
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "../shared/data", only;
  bool all_frames = false, details = false, branches = false;
  for(int i = 1; i < argc; ++i) {
    if(std::strcmp(argv[i], "--all-frames") == 0) all_frames = true;
    else if(std::strcmp(argv[i], "--branches") == 0) branches = true;
    else if(std::strcmp(argv[i], "--pair") == 0 && i + 1 < argc) only = argv[++i];
    else if(std::strcmp(argv[i], "--details") == 0) details = true;
    else if(argv[i][0] == '-') {
      std::fprintf(stderr, "gauss_newton_benchmark: unknown option or missing value: %s\nusage: gauss_newton_benchmark "
                   "[DATA_DIR] [--all-frames] [--branches] [--pair NAME] [--details]\n", argv[i]);
      return 2;
    }
    else data = argv[i];
  }
  if(!real_pairs::data_folder_is_there(data)) return 0;
  Fit::Options reference_options;
  reference_options.max_iterations = 60;
  reference_options.max_cg_iterations = 300;
  reference_options.cg_tolerance = 1e-3;
  reference_options.relative_decrease = 1e-7;
  reference_options.max_rejections_in_a_row = 0;  // a long run: it goes on past rejected steps

  const std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
  std::printf("%-12s %10s %10s %10s %7s %9s %9s %8s %8s %8s %9s %9s %9s %7s %9s %6s\n", "pair", "E start", "E ours",
              "E ref", "worst", "RMS ref.", "RMS ours", "dih ref.", "dih ours", "dih min", "setup ms", "1 thread",
              "ms/frame", "DG ms", "xDG", "jump");
  std::vector<std::string> summary;
  for(const real_pairs::Pair& p : real_pairs::pairs) {
    if(!only.empty() && only != p.name) continue;
    isometric_morph_io::Pose_pair_mesh pm;
    if(!real_pairs::read(data, p, pm)) continue;
    const Mesh& mesh = pm.mesh;
    const IM::Deformation_gradient_interpolation<Mesh> dg(mesh, mesh.points(), pm.target);
    const IM::Isometric_morph<Mesh> refined(mesh, mesh.points(), pm.target,
                                            IM::parameters::reconstruction_method(IM::Reconstruction_method::refined));
    const IM::Isometric_morph<Mesh> least_squares(
      mesh, mesh.points(), pm.target, IM::parameters::reconstruction_method(IM::Reconstruction_method::least_squares));

    const internal::Mesh_indices<Mesh> index(mesh);
    const internal::Isometric_energy_terms terms(mesh, index, mesh.points(), pm.target, Kernel());
    const Fit fit(mesh.number_of_vertices(), terms.edge_ends, terms.hinges, terms.mean_lengths());
    // The setup on one thread and on all (the morph, the same, is the latter's), one after the other.
    auto gauss_newton_on = [&](std::size_t threads) {
      return IM::Isometric_morph<Mesh>(mesh, mesh.points(), pm.target,
                                       IM::parameters::reconstruction_method(IM::Reconstruction_method::gauss_newton)
                                         .number_of_threads(threads));
    };
    auto start = std::chrono::steady_clock::now();
    const IM::Isometric_morph<Mesh> on_one_thread = gauss_newton_on(1);
    const double setup_one = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const IM::Isometric_morph<Mesh> gauss_newton = gauss_newton_on(threads);
    const double setup = seconds_since(start);
    if(frame_of(mesh, gauss_newton, 0.3) != frame_of(mesh, on_one_thread, 0.3)) {
      std::fprintf(stderr, "%s: the frames differ with %zu threads and with 1\n", p.name, threads);
      return 1;
    }
    auto energy = [&](double t, const std::vector<V3>& x) { return fit.energy(terms.lengths_at(t), terms.angles_at(t), x); };
    auto ours = [&](double t) { return frame_of(mesh, gauss_newton, t); };
    // The reference minimum at t: the lowest E of x (ours, on entry) and of long runs from the refined,
    // least-squares and DG frames; x becomes its positions.
    auto reference_minimum = [&](double t, std::vector<V3>& x) {
      double minimum = energy(t, x);
      for(std::vector<V3> y : {frame_of(mesh, refined, t), frame_of(mesh, least_squares, t), frame_of(mesh, dg, t)}) {
        try {
          const double e = fit.fit(terms.lengths_at(t), terms.angles_at(t), y, reference_options).energy;
          if(e < minimum) {
            minimum = e;
            x.swap(y);
          }
        } catch(const internal::Gauss_newton_failure&) {}  // a degenerate start (DG on several components)
      }
      return minimum;
    };

    double worst = 0, worst_lowest = 0, e_start = 0, e_ours = 0, e_reference = 0;
    double rms_refined = 0, rms_ours = 0, dihedral_refined = 0, dihedral_ours = 0;
    // the mean dihedral deviations over the frames where the reference is run: ours, refined's, the minimum's
    double at_reference_ours = 0, at_reference_refined = 0, at_reference_minimum = 0;
    int reference_frames = 0;
    for(int k = 1; k < 10; ++k) {
      const double t = k / 10.0;
      const std::vector<V3> x = ours(t);
      const double e_x = energy(t, x);
      const auto [r_ref, d_ref] = quality(terms, t, frame_of(mesh, refined, t));
      const auto [r_ours, d_ours] = quality(terms, t, x);
      rms_refined += r_ref / 9;
      rms_ours += r_ours / 9;
      dihedral_refined += d_ref / 9;
      dihedral_ours += d_ours / 9;
      if(k != 5 && !all_frames) continue;
      std::vector<V3> minimizer = x;
      const double minimum = fit.fit(terms.lengths_at(t), terms.angles_at(t), minimizer, reference_options).energy;
      const double lowest = reference_minimum(t, minimizer);
      worst = std::max(worst, e_x / minimum);
      worst_lowest = std::max(worst_lowest, e_x / lowest);
      if(details)
        std::printf("%s: t = %.1f: E ours %.4e, its basin's minimum %.4e, ratio %.3f; lowest %.4e, ratio %.3f\n",
                    p.name, t, e_x, minimum, e_x / minimum, lowest, e_x / lowest);
      at_reference_ours += d_ours;
      at_reference_refined += d_ref;
      at_reference_minimum += quality(terms, t, minimizer).second;
      ++reference_frames;
      if(k == 5) {
        e_start = std::min(energy(t, frame_of(mesh, refined, t)), energy(t, frame_of(mesh, least_squares, t)));
        e_ours = e_x;
        e_reference = minimum;
      }
    }

    // With --all-frames also the first and last interior frames of a 41-frame morph, between an end and the
    // first anchor (not in the means above).
    double worst_at_ends = 0;
    if(all_frames)
      for(double t : {0.025, 0.975}) {
        std::vector<V3> x = ours(t);
        const double e_x = energy(t, x);
        const double minimum = fit.fit(terms.lengths_at(t), terms.angles_at(t), x, reference_options).energy;
        worst_at_ends = std::max(worst_at_ends, e_x / minimum);
        if(details) std::printf("%s: t = %.3f: E ours %.4e, reference %.4e, ratio %.3f\n", p.name, t, e_x, minimum, e_x / minimum);
      }

    // Time per frame, ours against DG, interleaved rounds, fastest of each.
    double best = 1e300, best_dg = 1e300;
    auto frame = get(CGAL::dynamic_vertex_property_t<Kernel::Point_3>(), mesh);
    for(int round = 0; round < 3; ++round) {
      start = std::chrono::steady_clock::now();
      for(int k = 1; k < 10; ++k) dg.pose_at(k / 10.0, frame);
      best_dg = std::min(best_dg, seconds_since(start) / 9);
      start = std::chrono::steady_clock::now();
      for(int k = 1; k < 10; ++k) gauss_newton.pose_at(k / 10.0, frame);
      best = std::min(best, seconds_since(start) / 9);
    }

    // 41-frame jump ratio of ours.
    std::vector<std::vector<V3> > frames;
    for(int k = 0; k <= 40; ++k) frames.push_back(ours(k / 40.0));
    std::vector<double> steps;
    const double jump = jump_ratio(frames, &steps);
    if(details) {
      std::printf("%s: RMS vertex steps of 41 frames:", p.name);
      for(double d : steps) std::printf(" %.3g", d);
      std::printf("\n");
    }
    if(branches) {
      // Each branch by continuation of long runs, then the lower path with at most one switch.
      std::vector<std::vector<V3> > forward(41), backward(41);
      std::vector<double> e_forward(41), e_backward(41), e_frames(41);
      forward[0] = frames[0];
      backward[40] = frames[40];
      for(int k = 0; k <= 40; ++k) e_frames[k] = energy(k / 40.0, frames[k]);
      e_forward[0] = e_frames[0];
      e_backward[40] = e_frames[40];
      for(int k = 1; k <= 40; ++k) {
        const double t = k / 40.0, s = (40 - k) / 40.0;
        forward[k] = forward[k - 1];
        e_forward[k] = fit.fit(terms.lengths_at(t), terms.angles_at(t), forward[k], reference_options).energy;
        backward[40 - k] = backward[41 - k];
        e_backward[40 - k] =
          fit.fit(terms.lengths_at(s), terms.angles_at(s), backward[40 - k], reference_options).energy;
      }
      // switch = j: frames 0 .. j - 1 forward, j .. 40 backward (0: all backward, 41: all forward). A switch
      // is taken only where it lowers the integral by more than 1% below the lower branch's: the two branches'
      // fits are not aligned rigidly, so a switch between equal shapes would show as a jump.
      int best_switch = integral(e_forward) <= integral(e_backward) ? 41 : 0;
      double best = std::min(integral(e_forward), integral(e_backward));
      const double single = best;
      for(int j = 1; j <= 40; ++j) {
        std::vector<double> e(41);
        for(int k = 0; k <= 40; ++k) e[k] = k < j ? e_forward[k] : e_backward[k];
        if(integral(e) < std::min(best, 0.99 * single)) {
          best = integral(e);
          best_switch = j;
        }
      }
      std::vector<std::vector<V3> > lower(41);
      for(int k = 0; k <= 40; ++k) lower[k] = k < best_switch ? forward[k] : backward[k];
      const std::string which = best_switch == 41 ? "forward"
                                : best_switch == 0 ? "backward"
                                                   : "switching at t = " + std::to_string(best_switch / 40.0);
      std::printf("%s: E integrated over t: ours %.4e, forward branch %.4e, backward branch %.4e; lower path %.4e "
                  "(%s), %.3fx ours, jump %.3f (ours %.3f)\n",
                  p.name, integral(e_frames), integral(e_forward), integral(e_backward), best, which.c_str(),
                  best / integral(e_frames), jump_ratio(lower), jump);
      if(details) {
        std::printf("%s: E at k / 40, ours / forward / backward:", p.name);
        for(int k = 0; k <= 40; ++k) std::printf(" %.3g/%.3g/%.3g", e_frames[k], e_forward[k], e_backward[k]);
        std::printf("\n");
      }
      std::fflush(stdout);
    }

    at_reference_ours /= reference_frames;
    at_reference_refined /= reference_frames;
    at_reference_minimum /= reference_frames;
    std::printf("%-12s %10.3e %10.3e %10.3e %7.3f %9.2e %9.2e %8.3f %8.3f %8.3f %9.1f %9.1f %9.2f %7.2f %9.2f %6.3f\n",
                p.name, e_start, e_ours, e_reference, worst, rms_refined, rms_ours, dihedral_refined, dihedral_ours,
                at_reference_minimum, 1e3 * setup, 1e3 * setup_one, 1e3 * best, 1e3 * best_dg, best / best_dg, jump);
    std::fflush(stdout);
    const double dihedral_limit = 1.2 * std::max(at_reference_refined, at_reference_minimum);
    char line[400];
    std::snprintf(line, sizeof line,
                  "%-12s E/Emin %.2f: %s | RMS %.1fx lower than refined's | dihedral %.4f <= %.4f: %s | %.2fx DG: %s "
                  "(5x: %s) | jump %.2f: %s",
                  p.name, worst, worst <= 1.5 ? "yes" : "NO", rms_refined / rms_ours, at_reference_ours, dihedral_limit,
                  at_reference_ours <= dihedral_limit ? "yes" : "NO", best / best_dg, best <= 20 * best_dg ? "yes" : "NO",
                  best <= 5 * best_dg ? "yes" : "no", jump, jump <= 1.5 ? "yes" : "NO");
    char ends[160] = "";
    std::snprintf(ends, sizeof ends, " | E/lowest %.2f", worst_lowest);
    std::string tail = ends;
    if(all_frames) {
      std::snprintf(ends, sizeof ends, " | at t = 0.025 and 0.975: E/Emin %.2f", worst_at_ends);
      tail += ends;
    }
    summary.push_back(std::string(line) + tail);
  }
  std::printf("\ntargets (E/Emin <= 1.5, Emin the frame's basin's | RMS 3x lower where the optimum allows | dihedral <= 1.2 max(refined, "
              "minimum) at the reference frames | <= 20x DG | jump <= 1.5):\n");
  for(const std::string& line : summary) std::printf("%s\n", line.c_str());
  return 0;
}
