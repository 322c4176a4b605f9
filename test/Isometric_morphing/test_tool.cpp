// The command-line tool, run as a user runs it: exit codes, messages, frames and the metrics file.
#define BOOST_TEST_MODULE tool
#include <boost/test/unit_test.hpp>

#include "tool_workspace.h"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace test;
namespace fs = std::filesystem;

namespace {

// A scratch folder with a source/target pair of each kind.
struct Workspace : Tool_workspace
{
  Workspace() : Tool_workspace("tool_test")
  {
    write_pair(IM::sine_strip(40), "strip");
    write_pair(lifted_fan(0.5), "fan");  // an interior vertex: not a triangulated polygon
    write_pair(IM::random_bent_polygon(82, 3), "polygon82");
  }
};

Surface_mesh read_off(const std::string& file)
{
  Surface_mesh mesh;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(file, mesh));
  return mesh;
}

} // namespace

BOOST_AUTO_TEST_CASE(morphs_a_strip_and_writes_frames_and_metrics)
{
  const Workspace w;
  const std::string out = w.file("frames");
  BOOST_TEST(w.run(w.file("strip_source.off") + " " + w.file("strip_target.off") + " -n 5 -o " + out +
                   " --metrics " + w.file("metrics.json") + " -q") == 0);
  for(int k = 0; k < 5; ++k) BOOST_TEST(fs::exists(out + "/frame_000" + std::to_string(k) + ".off"));
  BOOST_TEST(!fs::exists(out + "/frame_0005.off"));
  for(const auto& entry : fs::directory_iterator(out))
    BOOST_TEST(entry.path().extension() == ".off", "unexpected file " << entry.path());

  // Frame 0 is the source, the last frame the target.
  const Surface_mesh source = read_off(w.file("strip_source.off")), target = read_off(w.file("strip_target.off"));
  const Surface_mesh first = read_off(out + "/frame_0000.off"), last = read_off(out + "/frame_0004.off");
  const double diagonal = bounding_box_diagonal(source, source.points());
  BOOST_TEST(max_distance(source, source.points(), first.points()) < 1e-9 * diagonal);
  BOOST_TEST(max_distance(source, target.points(), last.points()) < 1e-9 * diagonal);

  // The metrics file, read with a JSON parser.
  boost::property_tree::ptree metrics;
  boost::property_tree::read_json(w.file("metrics.json"), metrics);
  BOOST_TEST(metrics.get<std::string>("method") == "polygon");
  BOOST_TEST(metrics.get<std::size_t>("vertices") == 82u);
  BOOST_TEST(metrics.get<std::size_t>("faces") == 80u);
  BOOST_TEST(metrics.get<double>("setup_seconds") >= 0);
  BOOST_TEST(metrics.get<double>("seconds_per_frame") > 0);
  int k = 0;
  for(const auto& frame : metrics.get_child("frames")) {
    BOOST_TEST(std::abs(frame.second.get<double>("t") - k / 4.0) < 1e-15);
    BOOST_TEST(frame.second.get<double>("max_rel_length_error") < 1e-10);
    BOOST_TEST(frame.second.get<double>("rms_rel_length_error") <= frame.second.get<double>("max_rel_length_error"));
    ++k;
  }
  BOOST_TEST(k == 5);

  // The errors in the metrics agree with the errors of the written frames, computed here.
  const Surface_mesh middle = read_off(out + "/frame_0002.off");
  const IM::Length_error error = IM::relative_length_error(source, source.points(), target.points(), 0.5,
                                                           middle.points(), Kernel());
  BOOST_TEST(error.max < 1e-10);
}

BOOST_AUTO_TEST_CASE(general_meshes_use_the_refined_method_by_default)
{
  const Workspace w;
  const std::string pair = w.file("fan_source.off") + " " + w.file("fan_target.off") + " -f none -q --metrics ";
  BOOST_TEST(w.run(pair + w.file("auto.json")) == 0);
  boost::property_tree::ptree metrics;
  boost::property_tree::read_json(w.file("auto.json"), metrics);
  BOOST_TEST(metrics.get<std::string>("method") == "refined");
  for(const std::string method : {"tree", "average", "exponential", "least-squares", "refined"}) {
    BOOST_TEST(w.run(pair + w.file(method + ".json") + " -m " + method) == 0, method);
    boost::property_tree::read_json(w.file(method + ".json"), metrics);
    BOOST_TEST(metrics.get<std::string>("method") == method);
    for(const auto& frame : metrics.get_child("frames")) {
      const double share = frame.second.get<double>("off_tree_error_share");
      BOOST_TEST((share >= 0 && share <= 1), method);
      BOOST_TEST(frame.second.get<double>("mean_dihedral_deviation_degrees") >= 0);
    }
  }
  std::string errors;
  BOOST_TEST(w.run(pair + w.file("x.json") + " -m exponential --budget 3", &errors) == 1);
  BOOST_TEST(errors.find("budget of 3") != std::string::npos, errors);
}

BOOST_AUTO_TEST_CASE(given_times_and_no_output)
{
  const Workspace w;
  BOOST_TEST(w.run(w.file("polygon82_source.off") + " " + w.file("polygon82_target.off") +
                   " --times 0,0.3,1 -f none -o " + w.file("nothing") + " --metrics " + w.file("m.json")) == 0);
  BOOST_TEST(!fs::exists(w.file("nothing")));
  boost::property_tree::ptree metrics;
  boost::property_tree::read_json(w.file("m.json"), metrics);
  BOOST_TEST(metrics.get_child("frames").size() == 3u);
  BOOST_TEST(metrics.get_child("frames").begin()->second.get<double>("t") == 0.0);
}

BOOST_AUTO_TEST_CASE(thread_count_does_not_change_the_frames)
{
  const Workspace w;
  const std::string pair = w.file("polygon82_source.off") + " " + w.file("polygon82_target.off") + " -n 7 -q";
  BOOST_TEST(w.run(pair + " -j 1 -o " + w.file("one")) == 0);
  BOOST_TEST(w.run(pair + " -j 2 -o " + w.file("two")) == 0);
  for(int k = 0; k < 7; ++k) {
    const std::string name = "/frame_000" + std::to_string(k) + ".off";
    BOOST_TEST(Workspace::read(w.file("one") + name) == Workspace::read(w.file("two") + name));
  }
}

BOOST_AUTO_TEST_CASE(starts_again_with_the_allocator_tuned_unless_the_user_chose)
{
  // The tool starts itself again with glibc's allocator tuned (tuned_allocator.h). strace logs its starts
  // (execve) with their environments (-v): a second start adds the tunable to the user's others; there is none
  // where the user set it, or where a library is preloaded. The frames are the same bytes in every run.
  if(std::system("command -v strace > /dev/null 2>&1") != 0) {
    say_skipped("strace is not installed");
    return;
  }
  const Workspace w;
  struct Run
  {
    std::string name, environment;
    std::size_t starts;
    std::string last_environment;  // in the last start's environment, whole
  };
  const Run runs[] = {
    {"tuned", "env -u GLIBC_TUNABLES -u LD_PRELOAD", 2, "GLIBC_TUNABLES=glibc.malloc.hugetlb=1"},
    {"others", "env -u LD_PRELOAD GLIBC_TUNABLES=glibc.malloc.trim_threshold=131072", 2,
     "GLIBC_TUNABLES=glibc.malloc.trim_threshold=131072:glibc.malloc.hugetlb=1"},
    {"own", "env -u LD_PRELOAD GLIBC_TUNABLES=glibc.malloc.hugetlb=0", 1, "GLIBC_TUNABLES=glibc.malloc.hugetlb=0"},
    {"preloaded", "env -u GLIBC_TUNABLES LD_PRELOAD=libm.so.6", 1, "LD_PRELOAD=libm.so.6"}};
  for(const Run& run : runs) {
    const std::string log = w.file("starts_" + run.name + ".txt");
    std::string errors;
    // A sanitizer build's (no effect elsewhere): LeakSanitizer cannot run under ptrace, and the preloaded
    // library comes before AddressSanitizer's.
    BOOST_REQUIRE_EQUAL(w.shell(run.environment + " ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0:"
                                "verify_asan_link_order=0\" strace -f -qq -v "
                                "-s 100000 -e trace=execve -e signal=none -o " + log + " " + ISOMETRIC_MORPH_TOOL +
                                  " " + w.pair("polygon82") + " -n 5 -q -o " + w.file(run.name),
                                &errors),
                        0);
    std::istringstream lines(Workspace::read(log));
    std::vector<std::string> starts;
    for(std::string line; std::getline(lines, line);)
      if(line.find("execve(") != std::string::npos && line.find(") = 0") != std::string::npos) starts.push_back(line);
    BOOST_TEST_REQUIRE(starts.size() == run.starts, run.name << ":\n" << Workspace::read(log));
    BOOST_TEST(starts.back().find('"' + run.last_environment + '"') != std::string::npos,
               run.name << ": " << starts.back());
    if(run.name == "preloaded") BOOST_TEST(starts.back().find("GLIBC_TUNABLES") == std::string::npos);
    // by its own path, so that the process keeps its name
    const std::string program = "execve(\"" + fs::canonical(ISOMETRIC_MORPH_TOOL).string() + "\"";
    BOOST_TEST(starts.back().find(program) != std::string::npos, run.name << ": " << starts.back());
    for(int k = 0; k < 5; ++k) {
      const std::string name = "/frame_000" + std::to_string(k) + ".off";
      BOOST_TEST(Workspace::read(w.file(run.name) + name) == Workspace::read(w.file("tuned") + name), run.name);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_input_exits_with_1_and_says_why)
{
  const Workspace w;
  std::string errors;
  BOOST_TEST(w.run(w.file("fan_source.off") + " " + w.file("fan_target.off") + " --method polygon", &errors) == 1);
  BOOST_TEST(errors.find("error: ") == 0u);
  BOOST_TEST(errors.find("interior vertex") != std::string::npos, errors);


  BOOST_TEST(w.run(w.file("missing.off") + " " + w.file("strip_target.off"), &errors) == 1);
  BOOST_TEST(errors.find("missing.off") != std::string::npos, errors);

  BOOST_TEST(w.run(w.file("strip_source.off") + " " + w.file("polygon82_target.off"), &errors) == 1);
  BOOST_TEST(errors.find("differ at face") != std::string::npos, errors);

  std::ofstream(w.file("garbage.off")) << "OFF\n3 1 0\n0 0 0\n1 0\n";
  BOOST_TEST(w.run(w.file("garbage.off") + " " + w.file("strip_target.off"), &errors) == 1);
  BOOST_TEST(errors.find("garbage.off") != std::string::npos, errors);
  BOOST_TEST(std::count(errors.begin(), errors.end(), '\n') == 1);
}

BOOST_AUTO_TEST_CASE(usage_errors_exit_with_2)
{
  const Workspace w;
  const std::string pair = w.file("strip_source.off") + " " + w.file("strip_target.off") + " -f none ";
  std::string errors;
  for(const std::string bad : {"-n 0", "-n -3", "-n 1", "-n 2.5", "-n abc", "--times 0,2", "--times 0,,1",
                               "--times x", "-m nonsense", "-f gif", "-j 0", "--bogus", "-n", "--budget 0"}) {
    BOOST_TEST(w.run(pair + bad, &errors) == 2, bad);
    BOOST_TEST(errors.find("error: ") == 0u, bad << ": " << errors);
  }
  BOOST_TEST(w.run(w.file("strip_source.off"), &errors) == 2);
  BOOST_TEST(w.run("--help") == 0);
  BOOST_TEST(Workspace::read(w.file("stdout.txt")).find("--method") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(never_overwrites_an_input)
{
  const Workspace w;
  // Inputs named like frames inside the output folder.
  fs::create_directories(w.file("out"));
  fs::copy_file(w.file("strip_source.off"), w.file("out/frame_0000.off"));
  const std::string before = Workspace::read(w.file("out/frame_0000.off"));
  std::string errors;
  BOOST_TEST(w.run(w.file("out/frame_0000.off") + " " + w.file("strip_target.off") + " -o " + w.file("out"), &errors) == 1);
  BOOST_TEST(errors.find("overwrite") != std::string::npos, errors);
  BOOST_TEST(Workspace::read(w.file("out/frame_0000.off")) == before);
}

BOOST_AUTO_TEST_CASE(the_baselines_are_selectable_and_agree_with_the_library)
{
  const Workspace w;
  const Surface_mesh source = read_off(w.file("fan_source.off")), target = read_off(w.file("fan_target.off"));
  const IM::Linear_interpolation<Surface_mesh> lerp(source, source.points(), target.points());
  const IM::Deformation_gradient_interpolation<Surface_mesh> dg(source, source.points(), target.points());
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), source);
  for(const std::string method : {"linear", "deformation-gradient"}) {
    BOOST_TEST(w.run(w.file("fan_source.off") + " " + w.file("fan_target.off") + " -f none -q --times 0.5 -m " +
                     method + " --metrics " + w.file(method + ".json")) == 0, method);
    boost::property_tree::ptree metrics;
    boost::property_tree::read_json(w.file(method + ".json"), metrics);
    BOOST_TEST(metrics.get<std::string>("method") == method);
    const auto& only = metrics.get_child("frames").begin()->second;
    BOOST_TEST(only.get<std::string>("off_tree_error_share") == "null");  // no spanning tree
    if(method == "linear") lerp.pose_at(0.5, frame);
    else dg.pose_at(0.5, frame);
    const double expected = IM::relative_length_error(source, source.points(), target.points(), 0.5, frame, Kernel()).rms;
    BOOST_TEST(expected > 1e-3);  // the baselines are not isometric on the fan
    BOOST_TEST(std::abs(only.get<double>("rms_rel_length_error") - expected) <= 1e-12 * expected, method);
  }
}
