// Guards the frames of every method and baseline on the generator cases, in two ways:
// - golden frames (golden_frames.inc), on any machine: every frame at t = 0.25, 0.5 and 0.8, projected onto
//   fixed pseudo-random weights of its coordinates (in [-1, 1]), each sum within 3n 1e-10 of the pose's
//   bounding-box diagonal for n vertices (a drift of 1e-10 of the diagonal in every coordinate), and every
//   constructor's error message;
// - bit for bit (frame_checksums.inc), a guard for refactorings, run on purpose with
//   ISOMETRIC_MORPHING_BITWISE_FRAMES=1: checksums of the frames at 7 times and of the morph's accessors (method
//   in use, exact walk, factorizations, candidate counts, tree). Rounding differs from one libm or processor to
//   another, so these checksums hold on the machine they were made on.
// When a change of the frames is intended, print the new tables with
//   ISOMETRIC_MORPHING_PRINT_GOLDEN=1 build/bin/test_group_parts --run_test=test_frame_checksums
//   ISOMETRIC_MORPHING_PRINT_CHECKSUMS=1 build/bin/test_group_parts --run_test=test_frame_checksums
// and say in the commit why the frames changed.

#define BOOST_TEST_MODULE frame_checksums
#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

using namespace test;

namespace {

// Moves every target vertex by a small deterministic offset: the poses are no longer isometric.
IM::Pose_pair perturbed(IM::Pose_pair pair, double amount)
{
  for(std::size_t i = 0; i < pair.target.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k) pair.target[i][k] += amount * std::sin(1.7 * double(i) + 2.3 * double(k));
  return pair;
}

// The pair and a copy of it, moved away and turned differently in the two poses: two components.
IM::Pose_pair with_moved_copy(const IM::Pose_pair& pair)
{
  IM::Pose_pair both = pair;
  const std::size_t n = pair.source.size();
  for(std::size_t i = 0; i < n; ++i) {
    const auto& s = pair.source[i];
    const auto& g = pair.target[i];
    both.source.push_back({s[1] + 10, -s[0], s[2]});
    both.target.push_back({g[0] - 10, g[2], -g[1]});
  }
  for(const auto& f : pair.triangles) both.triangles.push_back({f[0] + n, f[1] + n, f[2] + n});
  return both;
}

// The same plate folded in two different ways: the poses are isometric, the line of the shape space is not
// realised.
IM::Pose_pair refolded_plate()
{
  IM::Pose_pair pair = IM::folded_plate(5, 4, {1, 3}, {0.9, -2.0}, {0, 0});
  pair.target = IM::folded_plate(5, 4, {2}, {0}, {1.3}).target;
  return pair;
}

struct Case
{
  const char* name;
  std::function<IM::Pose_pair()> make;
};

const Case cases[] = {
  {"sine_strip", [] { return IM::sine_strip(24); }},
  {"bent_polygon", [] { return IM::random_bent_polygon(30, 5); }},
  {"perturbed_polygon", [] { return perturbed(IM::random_bent_polygon(25, 7), 0.05); }},
  {"folded_plate", [] { return IM::folded_plate(6, 3, {2, 4}, {0.3, -0.5}, {1.2, 0.7}); }},
  {"perturbed_plate", [] { return perturbed(IM::folded_plate(6, 3, {2, 4}, {0.3, -0.5}, {1.2, 0.7}), 0.1); }},
  {"refolded_plate", refolded_plate},
  {"sheared_tube", [] { return IM::sheared_tube(); }},
  {"two_perturbed_plates", [] { return with_moved_copy(perturbed(IM::folded_plate(4, 2, {2}, {0.4}, {-1.1}), 0.08)); }},
  {"two_polygons", [] { return with_moved_copy(IM::random_bent_polygon(12, 3)); }},
  {"large_plate", [] { return perturbed(IM::folded_plate(24, 20, {6, 12, 18}, {0.3, -0.5, 1.0}, {1.2, 0.7, -0.4}), 0.05); }},
};

// The times of the frames: inside the interval, its ends, and extrapolated on both sides.
const double times[] = {-0.3, 0, 0.25, 0.5, 0.8, 1, 1.2};
// The golden frames' times, and the number of weightings of a frame's coordinates kept of each.
const double golden_times[] = {0.25, 0.5, 0.8};
constexpr std::size_t golden_weightings = 4;
typedef std::array<std::array<double, golden_weightings>, std::size(golden_times)> Golden_values;

struct Run
{
  const char* label;
  IM::Reconstruction_method method;
  std::size_t refinement_iterations;
  double candidate_budget;
};

const Run runs[] = {
  {"polygon", IM::Reconstruction_method::polygon, 1, 1e7},
  {"tree", IM::Reconstruction_method::tree, 1, 1e7},
  {"average", IM::Reconstruction_method::average, 1, 1e7},
  {"exponential", IM::Reconstruction_method::exponential, 1, 1e5},
  {"least-squares", IM::Reconstruction_method::least_squares, 1, 1e7},
  {"refined", IM::Reconstruction_method::refined, 1, 1e7},
  {"refined-8", IM::Reconstruction_method::refined, 8, 1e7},
  {"gauss-newton", IM::Reconstruction_method::gauss_newton, 1, 1e7},
  {"auto", IM::Reconstruction_method::automatic, 1, 1e7},
};

// One line of the table: the checksum of a run's frames and accessors, or the message the constructor threw.
struct Expected
{
  const char* case_name;
  const char* run;
  std::uint64_t checksum;
  const char* error;  // "" when the constructor succeeds
};

// Printed with ISOMETRIC_MORPHING_PRINT_CHECKSUMS=1 (see the top of this file).
const Expected expected[] = {
#include "frame_checksums.inc"
};

// Checksums also accepted for a line of the table: frames that differ in the last bits on some processors,
// since glibc's libm picks its implementation of exp, atan2, ... by processor (GLIBC_TUNABLES=
// glibc.cpu.hwcaps=-FMA changes about 30 lines). Each was seen with the table's own code on a machine where
// every other line matched.
const Expected also_accepted[] = {
  // an AMD EPYC with AVX-512 (2026-12-21); the table's is that of the CI machine
  {"large_plate", "DG", 0x618dee6f5f75f93full, ""},
};

bool accepted(const Expected& line, std::uint64_t checksum)
{
  if(checksum == line.checksum) return true;
  for(const Expected& other : also_accepted)
    if(std::string(other.case_name) == line.case_name && std::string(other.run) == line.run &&
       checksum == other.checksum)
      return true;
  return false;
}

// One line of the golden table: a run's weighted sums at every golden time, or its constructor's message.
struct Golden
{
  const char* case_name;
  const char* run;
  Golden_values sums;
  const char* error;
};

const Golden golden[] = {
#include "golden_frames.inc"
};

// The weight of coordinate c of vertex v in weighting j, in [-1, 1]: splitmix64 of (j, v, c), the same on
// every machine.
double golden_weight(std::size_t j, std::size_t v, std::size_t c)
{
  std::uint64_t z = 0x9e3779b97f4a7c15ull * (1 + (j << 40) + 3 * v + c);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-52 - 1;
}

// The weighted sums of the frames of `morph` at the golden times.
template <class Morph>
Golden_values golden_sums(const Pose_mesh& pm, const Morph& morph)
{
  Golden_values sums{};
  for(std::size_t i = 0; i < std::size(golden_times); ++i) {
    morph.pose_at(golden_times[i], pm.frame);
    for(auto v : vertices(pm.mesh))
      for(std::size_t c = 0; c < 3; ++c)
        for(std::size_t j = 0; j < golden_weightings; ++j)
          sums[i][j] += golden_weight(j, v.idx(), c) * get(pm.frame, v)[int(c)];
  }
  return sums;
}

struct Outcome
{
  std::uint64_t checksum = 0;
  Golden_values sums{};
  std::string error;
};

Outcome morph_outcome(const Pose_mesh& pm, const Run& run)
{
  const auto options = IM::parameters::reconstruction_method(run.method)
                         .refinement_iterations(run.refinement_iterations)
                         .candidate_budget(run.candidate_budget);
  std::optional<IM::Isometric_morph<Surface_mesh> > morph;
  Outcome outcome;
  try {
    morph.emplace(pm.mesh, pm.mesh.points(), pm.target, options);
  } catch(const std::exception& e) {
    outcome.error = e.what();
    return outcome;
  }
  Frame_checksum sum;
  sum.add(IM::method_name(morph->method()));
  sum.add(double(morph->uses_exact_walk()));
  sum.add(double(morph->number_of_factorizations()));
  sum.add(double(morph->number_of_components()));
  for(std::size_t c = 0; c < morph->number_of_components(); ++c) sum.add(double(morph->root_face(c).idx()));
  for(auto e : edges(pm.mesh)) sum.add(double(!is_border(e, pm.mesh) && morph->is_tree_edge(e)));
  for(auto v : vertices(pm.mesh)) sum.add(double(morph->number_of_candidates(v)));
  for(auto f : faces(pm.mesh))
    for(int k = 0; k < 3; ++k) sum.add(morph->interpolated_normal(f, 0.4)[k]);
  for(double t : times) sum.add_frame(pm.mesh, *morph, t);
  outcome.checksum = sum.value;
  outcome.sums = golden_sums(pm, *morph);
  return outcome;
}

template <class Baseline>
Outcome baseline_outcome(const Pose_mesh& pm)
{
  Outcome outcome;
  try {
    const Baseline baseline(pm.mesh, pm.mesh.points(), pm.target);
    Frame_checksum sum;
    for(double t : times) sum.add_frame(pm.mesh, baseline, t);
    outcome.checksum = sum.value;
    outcome.sums = golden_sums(pm, baseline);
  } catch(const std::exception& e) {
    outcome.error = e.what();
  }
  return outcome;
}

struct Result
{
  std::string case_name, run;
  Outcome outcome;
  double diagonal;  // of the case's source pose
  std::size_t vertices;
};

// Every (case, run) with its outcome, in table order.
std::vector<Result> all_outcomes()
{
  std::vector<Result> all;
  for(const Case& c : cases) {
    const Pose_mesh pm(c.make());
    const double d = bounding_box_diagonal(pm.mesh, pm.mesh.points());
    const std::size_t n = pm.mesh.number_of_vertices();
    for(const Run& run : runs) all.push_back({c.name, run.label, morph_outcome(pm, run), d, n});
    all.push_back({c.name, "lerp", baseline_outcome<IM::Linear_interpolation<Surface_mesh> >(pm), d, n});
    all.push_back({c.name, "DG", baseline_outcome<IM::Deformation_gradient_interpolation<Surface_mesh> >(pm), d, n});
  }
  return all;
}

std::string quoted(const std::string& text)
{
  std::string out = "\"";
  for(char ch : text) {
    if(ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

// Checks that `all` and `table` list the same (case, run) pairs in the same order with the same constructor
// errors, then calls check(result, line) for each.
template <class Line, std::size_t N, class Check>
void check_each_line(const std::vector<Result>& all, const Line (&table)[N], const Check& check)
{
  BOOST_REQUIRE_EQUAL(all.size(), N);
  for(std::size_t i = 0; i < N; ++i) {
    const Result& r = all[i];
    BOOST_TEST_CONTEXT(r.case_name << " / " << r.run)
    {
      BOOST_REQUIRE_EQUAL(r.case_name, table[i].case_name);
      BOOST_REQUIRE_EQUAL(r.run, table[i].run);
      BOOST_CHECK_EQUAL(r.outcome.error, table[i].error);
      check(r, table[i]);
    }
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(frames_of_every_method_match_the_golden_frames)
{
  const auto all = all_outcomes();
  if(std::getenv("ISOMETRIC_MORPHING_PRINT_GOLDEN")) {
    std::printf("// The golden table of test_frame_checksums.cpp: {case, run, {sums by golden time}, constructor error}.\n");
    for(const Result& r : all) {
      std::printf("{%s, %s, {{", quoted(r.case_name).c_str(), quoted(r.run).c_str());
      for(std::size_t i = 0; i < std::size(golden_times); ++i) {
        std::printf(i == 0 ? "{" : "}, {");
        for(std::size_t j = 0; j < golden_weightings; ++j)
          std::printf(j == 0 ? "%.17g" : ", %.17g", r.outcome.sums[i][j]);
      }
      std::printf("}}}, %s},\n", quoted(r.outcome.error).c_str());
    }
    return;
  }
  check_each_line(all, golden, [](const Result& r, const Golden& line) {
    // a sum of 3n coordinates with weights of at most 1: 1e-10 of the diagonal per coordinate
    const double tolerance = 1e-10 * r.diagonal * 3 * double(r.vertices);
    for(std::size_t t = 0; t < std::size(golden_times); ++t)
      for(std::size_t j = 0; j < golden_weightings; ++j)
        BOOST_TEST(std::abs(r.outcome.sums[t][j] - line.sums[t][j]) <= tolerance,
                   "t = " << golden_times[t] << ", weighting " << j << ": " << r.outcome.sums[t][j] << ", golden "
                          << line.sums[t][j]);
  });
}

BOOST_AUTO_TEST_CASE(frames_of_every_method_are_unchanged_bit_for_bit)
{
  const bool print = std::getenv("ISOMETRIC_MORPHING_PRINT_CHECKSUMS") != nullptr;
  if(!print && !std::getenv("ISOMETRIC_MORPHING_BITWISE_FRAMES")) {
    say_skipped("the bitwise guard runs with ISOMETRIC_MORPHING_BITWISE_FRAMES=1 (a refactoring's check)");
    return;
  }
  const auto all = all_outcomes();
  if(print) {
    for(const Result& r : all)
      std::printf("{%s, %s, 0x%016" PRIx64 "ull, %s},\n", quoted(r.case_name).c_str(), quoted(r.run).c_str(),
                  r.outcome.checksum, quoted(r.outcome.error).c_str());
    return;
  }
  check_each_line(all, expected, [](const Result& r, const Expected& line) {
    BOOST_TEST(accepted(line, r.outcome.checksum), "checksum " << r.outcome.checksum << ", expected " << line.checksum);
  });
}

// The golden sums see one vertex moved by 1e-6 of the diagonal, a change far below what a changed method makes.
BOOST_AUTO_TEST_CASE(golden_sums_see_one_vertex_moved_by_a_millionth_of_the_diagonal)
{
  const Pose_mesh pm(IM::sine_strip(24));
  const IM::Isometric_morph<Surface_mesh> morph(pm.mesh, pm.mesh.points(), pm.target);
  const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
  const double tolerance = 1e-10 * diagonal * 3 * double(pm.mesh.number_of_vertices());
  struct Moved  // the morph's frames with vertex 7 moved along x
  {
    const IM::Isometric_morph<Surface_mesh>& morph;
    double offset;
    void pose_at(double t, Surface_mesh::Property_map<Vertex, Point> out) const
    {
      morph.pose_at(t, out);
      const Vertex v(7);
      put(out, v, get(out, v) + Kernel::Vector_3(offset, 0, 0));
    }
  };
  const Golden_values still = golden_sums(pm, Moved{morph, 0}), moved = golden_sums(pm, Moved{morph, 1e-6 * diagonal});
  double largest = 0;
  for(std::size_t t = 0; t < std::size(golden_times); ++t)
    for(std::size_t j = 0; j < golden_weightings; ++j) largest = std::max(largest, std::abs(moved[t][j] - still[t][j]));
  BOOST_TEST(largest > tolerance, largest << " against the tolerance " << tolerance);
  BOOST_TEST(golden_sums(pm, morph) == still);
}

// The checksum is sensitive: a change of one bit of one coordinate changes it.
BOOST_AUTO_TEST_CASE(checksum_sees_one_bit)
{
  const Pose_mesh pm(IM::folded_plate(3, 2, {1}, {0.2}, {0.9}));
  const IM::Isometric_morph<Surface_mesh> morph(pm.mesh, pm.mesh.points(), pm.target);
  Frame_checksum a, b;
  a.add_frame(pm.mesh, morph, 0.5);
  morph.pose_at(0.5, pm.frame);
  Vertex v = *vertices(pm.mesh).begin();
  const Point p = get(pm.frame, v);
  put(pm.frame, v, Point(std::nextafter(p.x(), 1e300), p.y(), p.z()));
  for(auto w : vertices(pm.mesh))
    for(int k = 0; k < 3; ++k) b.add(get(pm.frame, w)[k]);
  BOOST_CHECK_NE(a.value, b.value);
  Frame_checksum c;
  morph.pose_at(0.5, pm.frame);
  for(auto w : vertices(pm.mesh))
    for(int k = 0; k < 3; ++k) c.add(get(pm.frame, w)[k]);
  BOOST_CHECK_EQUAL(a.value, c.value);
}
