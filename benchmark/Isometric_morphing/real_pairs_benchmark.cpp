// Quality and speed of the morph methods on the real pose pairs of ../shared/METRICS.md, measured side by side
// in one run: relative edge-length RMS (mean over the interior frames of 11), largest max error, mean dihedral
// deviation, setup time and time per frame, for linear vertex interpolation (lerp), the deformation-gradient
// baseline (DG) and each reconstruction method; then, per pair, the targets for the default method.
//
// Times per frame: the 9 interior frames are computed in rounds, each method right after DG, and each method's
// fastest round counts (the machines are noisy: the fastest round is the least disturbed). "xDG" is that time
// over DG's, both measured in the same rounds.
//
// usage: real_pairs_benchmark [DATA_DIR]      (default: ../shared/data, relative to the working directory)

#include <CGAL/Isometric_morphing.h>

#include "real_pairs.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace IM = CGAL::Isometric_morphing;
using isometric_morph_io::Kernel;
using isometric_morph_io::Mesh;

namespace {

// The fastest of `rounds` rounds of the 9 interior frames of `morph` and of `dg`, interleaved: {morph, dg}.
template <class Morph, class Baseline>
std::pair<double, double> fastest_rounds(const Mesh& mesh, const Morph& morph, const Baseline& dg, int rounds = 7)
{
  auto frame = get(CGAL::dynamic_vertex_property_t<Kernel::Point_3>(), mesh);
  auto seconds = [&](const auto& m) {
    const auto start = std::chrono::steady_clock::now();
    for(int k = 1; k < 10; ++k) m.pose_at(k / 10.0, frame);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 9;
  };
  double best = 1e300, best_dg = 1e300;
  for(int r = 0; r < rounds; ++r) {
    best_dg = std::min(best_dg, seconds(dg));
    best = std::min(best, seconds(morph));
  }
  return {best, best_dg};
}

void print(const char* pair, const char* method, double setup_seconds, const IM::Sequence_quality& q,
           double seconds_per_frame, double dg_seconds_per_frame)
{
  std::printf("%-12s %-16s %10.3e %9.3f %9.3f %10.2f %10.3f %6.2f\n", pair, method, q.mean_rms, q.max,
              q.mean_dihedral_deviation, 1e3 * setup_seconds, 1e3 * seconds_per_frame,
              seconds_per_frame / dg_seconds_per_frame);
}

} // namespace

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : "../shared/data";
  if(!real_pairs::data_folder_is_there(data)) return 0;
  std::printf("%-12s %-16s %10s %9s %9s %10s %10s %6s\n", "pair", "method", "RMS", "max", "dihedral", "setup ms",
              "ms/frame", "xDG");
  std::vector<std::string> summary;
  for(const real_pairs::Pair& p : real_pairs::pairs) {
    isometric_morph_io::Pose_pair_mesh pm;
    if(!real_pairs::read(data, p, pm)) continue;
    const Mesh& mesh = pm.mesh;
    auto since = [](std::chrono::steady_clock::time_point start) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    auto start = std::chrono::steady_clock::now();
    const IM::Deformation_gradient_interpolation<Mesh> dg(mesh, mesh.points(), pm.target);
    const double dg_setup = since(start);
    const IM::Linear_interpolation<Mesh> lerp(mesh, mesh.points(), pm.target);
    const auto lerp_quality = IM::sequence_quality(mesh, lerp, mesh.points(), pm.target, 11, Kernel());
    const auto dg_quality = IM::sequence_quality(mesh, dg, mesh.points(), pm.target, 11, Kernel());
    {
      const auto [t, t_dg] = fastest_rounds(mesh, lerp, dg);
      print(p.name, "lerp", 0, lerp_quality, t, t_dg);
      print(p.name, "DG", dg_setup, dg_quality, t_dg, t_dg);
    }
    // The last run: the refined method with 4 iterations instead of the default's, to show what more buy.
    const IM::Reconstruction_method runs[] = {IM::Reconstruction_method::tree, IM::Reconstruction_method::average,
                                              IM::Reconstruction_method::least_squares,
                                              IM::Reconstruction_method::automatic, IM::Reconstruction_method::refined};
    for(IM::Reconstruction_method method : runs) {
      const std::size_t iterations = method == IM::Reconstruction_method::refined ? 4 : 1;
      start = std::chrono::steady_clock::now();
      const IM::Isometric_morph<Mesh> morph(
        mesh, mesh.points(), pm.target,
        IM::parameters::reconstruction_method(method).refinement_iterations(iterations));
      const double setup = since(start);
      const auto quality = IM::sequence_quality(mesh, morph, mesh.points(), pm.target, 11, Kernel());
      const auto [t, t_dg] = fastest_rounds(mesh, morph, dg);
      const std::string name = method == IM::Reconstruction_method::automatic
                               ? std::string("default:") + IM::method_name(morph.method())
                               : method == IM::Reconstruction_method::refined ? "refined-4" : IM::method_name(method);
      print(p.name, name.c_str(), setup, quality, t, t_dg);
      if(method != IM::Reconstruction_method::automatic)
        continue;
      const double dihedral_limit = std::max(2 * lerp_quality.mean_dihedral_deviation, 0.5);
      char line[400];
      std::snprintf(line, sizeof line,
                    "%-12s RMS %.3g vs lerp %.3g, DG %.3g: %s | dihedral %.3g <= %.3g: %s | %.2fx DG: %s | "
                    "Gauss-Newton reference %s",
                    p.name, quality.mean_rms, lerp_quality.mean_rms, dg_quality.mean_rms,
                    quality.mean_rms < std::min(lerp_quality.mean_rms, dg_quality.mean_rms) ? "yes" : "NO",
                    quality.mean_dihedral_deviation, dihedral_limit,
                    quality.mean_dihedral_deviation <= dihedral_limit ? "yes" : "NO", t / t_dg,
                    t <= 3 * t_dg ? "yes" : "NO",
                    p.gauss_newton_rms > 0 ? (std::to_string(p.gauss_newton_rms) + " (ours " +
                                              std::to_string(quality.mean_rms / p.gauss_newton_rms) + "x)").c_str()
                                           : "none");
      summary.push_back(line);
    }
  }
  std::printf("\ntargets of the default method (beats both baselines | dihedral at most max(2 lerp, 0.5) | at most 3x DG):\n");
  for(const std::string& line : summary) std::printf("%s\n", line.c_str());
  return 0;
}
