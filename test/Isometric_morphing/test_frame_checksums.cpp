// Guards the frames bit for bit: checksums of the frames of every method and baseline on the generator cases
// (frame_checksums.inc), a guard for refactorings. A change of any frame, of the
// morph's accessors (method in use, exact walk, factorizations, candidate counts, tree) or of an error message
// fails this test. When a change of the frames is intended, print the new table with
//   ISOMETRIC_MORPHING_PRINT_CHECKSUMS=1 build/bin/test_frame_checksums
// and say in the commit why the frames changed.

#define BOOST_TEST_MODULE frame_checksums
#include <boost/test/unit_test.hpp>

#include "test_support.h"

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

struct Outcome
{
  std::uint64_t checksum = 0;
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
  } catch(const std::exception& e) {
    outcome.error = e.what();
  }
  return outcome;
}

// Every (case, run) with its outcome, in table order.
std::vector<std::pair<std::pair<std::string, std::string>, Outcome> > all_outcomes()
{
  std::vector<std::pair<std::pair<std::string, std::string>, Outcome> > all;
  for(const Case& c : cases) {
    const Pose_mesh pm(c.make());
    for(const Run& run : runs) all.push_back({{c.name, run.label}, morph_outcome(pm, run)});
    all.push_back({{c.name, "lerp"}, baseline_outcome<IM::Linear_interpolation<Surface_mesh> >(pm)});
    all.push_back({{c.name, "DG"}, baseline_outcome<IM::Deformation_gradient_interpolation<Surface_mesh> >(pm)});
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

} // namespace

BOOST_AUTO_TEST_CASE(frames_of_every_method_are_unchanged_bit_for_bit)
{
  const auto all = all_outcomes();
  if(std::getenv("ISOMETRIC_MORPHING_PRINT_CHECKSUMS")) {
    for(const auto& [key, outcome] : all)
      std::printf("{%s, %s, 0x%016" PRIx64 "ull, %s},\n", quoted(key.first).c_str(), quoted(key.second).c_str(),
                  outcome.checksum, quoted(outcome.error).c_str());
    return;
  }
  BOOST_REQUIRE_EQUAL(all.size(), std::size(expected));
  for(std::size_t i = 0; i < all.size(); ++i) {
    const auto& [key, outcome] = all[i];
    BOOST_TEST_CONTEXT(key.first << " / " << key.second)
    {
      BOOST_REQUIRE_EQUAL(key.first, expected[i].case_name);
      BOOST_REQUIRE_EQUAL(key.second, expected[i].run);
      BOOST_CHECK_EQUAL(outcome.error, expected[i].error);
      BOOST_TEST(accepted(expected[i], outcome.checksum),
                 "checksum " << outcome.checksum << ", expected " << expected[i].checksum);
    }
  }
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
