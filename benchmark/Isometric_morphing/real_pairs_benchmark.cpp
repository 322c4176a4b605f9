// Quality and speed of the morph methods on the real pose pairs of ../shared/METRICS.md, measured side by side
// in one run: relative edge-length RMS (mean over the interior frames of 11), largest max error, mean dihedral
// deviation and time per frame, for linear vertex interpolation (lerp) and each reconstruction method.
//
// usage: real_pairs_benchmark [DATA_DIR]      (default: ../shared/data, relative to the working directory)

#include <CGAL/Isometric_morphing.h>

#include "../../src/pose_pair_io.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace IM = CGAL::Isometric_morphing;
using isometric_morph_io::Kernel;
using isometric_morph_io::Mesh;

namespace {

struct Pair
{
  const char* name;
  const char* source;
  const char* target;
};

const Pair pairs[] = {
  {"finger", "goast/finger/finger0.ply", "goast/finger/finger1.ply"},
  {"cactus", "goast/cactus/cactus0.ply", "goast/cactus/cactus9.ply"},
  {"cow", "hyperspectral-skinning/cow/cow_rest.obj", "hyperspectral-skinning/cow/cow-2.obj"},
  {"ogre", "ogre-blendshapes/bs_rest.obj", "ogre-blendshapes/bs_smile.obj"},
  {"wolf", "hyperspectral-skinning/wolf/wolf_rest.obj", "hyperspectral-skinning/wolf/wolf-3.obj"},
  {"cheburashka", "hyperspectral-skinning/cheburashka/cheburashka_rest.obj",
   "hyperspectral-skinning/cheburashka/cheburashka-02.obj"},
  {"punch", "repulsive-shells/HeadPunch/punch1.obj", "repulsive-shells/HeadPunch/punch3.obj"},
  {"plate4SD", "goast/plate/plate4SD_rolledA.ply", "goast/plate/plate4SD_rolledB.ply"},
  {"leaf", "repulsive-shells/Leaf/bend-0.obj", "repulsive-shells/Leaf/bend-2.obj"},
};

void print(const char* pair, const char* method, double setup_seconds, const IM::Sequence_quality& q)
{
  std::printf("%-12s %-14s %10.3e %9.3f %9.3f %10.2f %10.3f\n", pair, method, q.mean_rms, q.max,
              q.mean_dihedral_deviation, 1e3 * setup_seconds, 1e3 * q.seconds_per_frame);
}

} // namespace

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : "../shared/data";
  if(!std::filesystem::is_directory(data)) {
    std::printf("SKIPPED: the data folder %s is not there\n", data.c_str());
    return 0;
  }
  std::printf("%-12s %-14s %10s %9s %9s %10s %10s\n", "pair", "method", "RMS", "max", "dihedral", "setup ms",
              "ms/frame");
  for(const Pair& p : pairs) {
    isometric_morph_io::Pose_pair_mesh pm;
    try {
      pm = isometric_morph_io::read_pose_pair(data + "/" + p.source, data + "/" + p.target);
    } catch(const std::exception& e) {
      std::printf("%-12s cannot be read: %s\n", p.name, e.what());
      continue;
    }
    const Mesh& mesh = pm.mesh;
    {
      const IM::Linear_interpolation<Mesh> lerp(mesh, mesh.points(), pm.target);
      print(p.name, "lerp", 0, IM::sequence_quality(mesh, lerp, mesh.points(), pm.target, 11, Kernel()));
    }
    {
      const auto start = std::chrono::steady_clock::now();
      const IM::Deformation_gradient_interpolation<Mesh> dg(mesh, mesh.points(), pm.target);
      const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      print(p.name, "DG", setup, IM::sequence_quality(mesh, dg, mesh.points(), pm.target, 11, Kernel()));
    }
    for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::average,
                                            IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined}) {
      IM::Isometric_morph<Mesh>::Options options;
      options.method = method;
      const auto start = std::chrono::steady_clock::now();
      const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), pm.target, options);
      const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      print(p.name, IM::method_name(method), setup,
            IM::sequence_quality(mesh, morph, mesh.points(), pm.target, 11, Kernel()));
    }
  }
  return 0;
}
