// The real pose pairs of ../shared/METRICS.md, shared by the benchmarks: their list and their reading.

#ifndef ISOMETRIC_MORPHING_BENCHMARK_REAL_PAIRS_H
#define ISOMETRIC_MORPHING_BENCHMARK_REAL_PAIRS_H

#include "../../src/pose_pair_io.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

namespace real_pairs {

struct Pair
{
  const char* name;
  const char* source;  // relative to the data folder
  const char* target;
  double gauss_newton_rms;  // the converged Gauss-Newton reference of METRICS.md, 0 where none is given
};

inline const Pair pairs[] = {
  {"finger", "goast/finger/finger0.ply", "goast/finger/finger1.ply", 2.9e-4},
  {"cactus", "goast/cactus/cactus0.ply", "goast/cactus/cactus9.ply", 1.2e-5},
  {"cow", "hyperspectral-skinning/cow/cow_rest.obj", "hyperspectral-skinning/cow/cow-2.obj", 0},
  {"ogre", "ogre-blendshapes/bs_rest.obj", "ogre-blendshapes/bs_smile.obj", 0},
  {"wolf", "hyperspectral-skinning/wolf/wolf_rest.obj", "hyperspectral-skinning/wolf/wolf-3.obj", 0},
  {"cheburashka", "hyperspectral-skinning/cheburashka/cheburashka_rest.obj",
   "hyperspectral-skinning/cheburashka/cheburashka-02.obj", 0},
  {"punch", "repulsive-shells/HeadPunch/punch1.obj", "repulsive-shells/HeadPunch/punch3.obj", 0},
  {"plate4SD", "goast/plate/plate4SD_rolledA.ply", "goast/plate/plate4SD_rolledB.ply", 4.7e-3},
  {"leaf", "repulsive-shells/Leaf/bend-0.obj", "repulsive-shells/Leaf/bend-2.obj", 2.0e-8},
};

// Whether the data folder is there; prints the visible skip if not.
inline bool data_folder_is_there(const std::string& data)
{
  if(std::filesystem::is_directory(data)) return true;
  std::printf("SKIPPED: the data folder %s is not there\n", data.c_str());
  return false;
}

// Reads the pair from the data folder into `pm`; prints why and returns false if it cannot.
inline bool read(const std::string& data, const Pair& p, isometric_morph_io::Pose_pair_mesh& pm)
{
  try {
    pm = isometric_morph_io::read_pose_pair(data + "/" + p.source, data + "/" + p.target);
    return true;
  } catch(const std::exception& e) {
    std::printf("%-12s cannot be read: %s\n", p.name, e.what());
    return false;
  }
}

} // namespace real_pairs

#endif // ISOMETRIC_MORPHING_BENCHMARK_REAL_PAIRS_H
