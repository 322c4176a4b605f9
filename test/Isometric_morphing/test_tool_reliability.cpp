// The tool's promises under adversity, run as a user (or an adversary) runs it: no output ever overwrites an
// input or another output; a failed, killed or out-of-memory run leaves every file as it was; concurrent runs
// give whole files of one run; every file reaches the disk before it is renamed into place; a closed pipe does
// not end a run; every number written is finite; every limit is refused with its value in the message.
#define BOOST_TEST_MODULE tool_reliability
#include <boost/test/unit_test.hpp>

#include "tool_workspace.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace test;

namespace {

// The contents of every file below `folder`, by relative name: a folder "as it was" compares equal.
std::map<std::string, std::string> snapshot(const std::string& folder)
{
  std::map<std::string, std::string> files;
  std::error_code ignored;
  for(const auto& entry : fs::recursive_directory_iterator(folder, ignored))
    files[fs::relative(entry.path(), folder).string()] =
      entry.is_regular_file() ? Tool_workspace::read(entry.path().string()) : std::string("<folder>");
  return files;
}

struct Workspace : Tool_workspace
{
  Workspace() : Tool_workspace("reliability_test")
  {
    write_pair(IM::sine_strip(40), "strip");
    write_pair(IM::random_bent_polygon(82, 3), "polygon");
    write_pair(IM::folded_plate(40, 20, {10, 25}, {0.6, -0.8}, {1.0, 1.0}), "plate");  // slower frames
  }

  // The tool on `arguments` must fail with `code`, one error line (two for usage errors, with the hint) that
  // contains `part`, and leave the workspace as it was.
  void expect_refusal(const std::string& arguments, int code, const std::string& part) const
  {
    const auto before = snapshot(dir.string());
    std::string errors;
    BOOST_TEST(run(arguments, errors) == code, arguments << ": " << errors);
    BOOST_TEST(errors.rfind("error: ", 0) == 0u, arguments << ": " << errors);
    BOOST_TEST(std::count(errors.begin(), errors.end(), '\n') == (code == 2 ? 2 : 1), arguments << ": " << errors);
    BOOST_TEST(errors.find(part) != std::string::npos, arguments << ": '" << errors << "' lacks '" << part << "'");
    auto after = snapshot(dir.string());
    after.erase("stdout.txt");
    after.erase("stderr.txt");
    auto expected = before;
    expected.erase("stdout.txt");
    expected.erase("stderr.txt");
    BOOST_TEST((after == expected), arguments << ": the workspace changed");
  }
};

// Every whitespace-separated token of a text frame after its header that looks like a number must be finite.
void check_text_numbers_finite(const std::string& text, const std::string& what)
{
  std::istringstream in(text);
  std::string token;
  std::size_t numbers = 0;
  while(in >> token) {
    if(token.find_first_of("0123456789") == std::string::npos && token != "nan" && token != "inf" && token != "-inf")
      continue;
    ++numbers;
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    BOOST_TEST(std::isfinite(value), what << ": '" << token << "'");
  }
  BOOST_TEST(numbers > 10u, what);
}

} // namespace

BOOST_AUTO_TEST_CASE(no_output_may_be_an_input_or_another_output)
{
  const Workspace w;
  const std::string pair = w.pair("strip"), source = w.file("strip_source.off"), target = w.file("strip_target.off");
  const std::string out = " -q -n 5 -o " + w.file("out");
  for(const std::string& input : {source, target}) {
    w.expect_refusal(pair + out + " --metrics " + input, 1, "would overwrite an input file");
    w.expect_refusal(pair + out + " --preview " + input, 1, "would overwrite an input file");
    w.expect_refusal(pair + " -q -f none --metrics " + w.file(".") + "/./" + fs::path(input).filename().string(), 1,
                     "would overwrite an input file");
  }
  // Outputs among themselves: the metrics file as a frame, the preview as the metrics file, as the glTF buffer.
  w.expect_refusal(pair + out + " --metrics " + w.file("out/frame_0001.off"), 1, "are the same file");
  w.expect_refusal(pair + out + " --metrics " + w.file("m.json") + " --preview " + w.file("m.json"), 1,
                   "are the same file");
  w.expect_refusal(pair + " -q -f gltf -o " + w.file("out") + " --metrics " + w.file("out/../out/morph.bin"), 1,
                   "are the same file");
  w.expect_refusal(pair + out + " --metrics " + w.file("out"), 1, "is the output folder");
  // Through links: a symbolic link to the input, a hard link under a frame's name.
  fs::create_symlink(source, w.file("link.json"));
  w.expect_refusal(pair + " -q -f none --metrics " + w.file("link.json"), 1, "would overwrite an input file");
  fs::create_directories(w.file("hard"));
  fs::create_hard_link(target, w.file("hard/frame_0003.off"));
  w.expect_refusal(pair + " -q -n 5 --overwrite -o " + w.file("hard"), 1, "would overwrite an input file");
  // -o a symbolic link onto the inputs' folder, with an input named like the last frame: refused up front.
  fs::create_directories(w.file("inputs"));
  fs::copy_file(source, w.file("inputs/frame_0007.off"));
  fs::copy_file(target, w.file("inputs/target.off"));
  fs::create_directory_symlink(w.file("inputs"), w.file("outlink"));
  w.expect_refusal(w.file("inputs/frame_0007.off") + " " + w.file("inputs/target.off") + " -q -n 8 -o " +
                     w.file("outlink"), 1, "would overwrite an input file");
  // --overwrite never removes an input of the earlier set.
  w.expect_refusal(w.file("inputs/frame_0007.off") + " " + w.file("inputs/target.off") + " -q -n 3 --overwrite -o " +
                     w.file("outlink"), 1, "an input file");
  // A metrics file that is a folder, or whose folder is missing: refused before any frame.
  fs::create_directories(w.file("folder.json"));
  w.expect_refusal(pair + out + " --metrics " + w.file("folder.json"), 1, "it is a folder");
  w.expect_refusal(pair + out + " --preview " + w.file("missing/p.png"), 1, "is not an existing folder");
}

BOOST_AUTO_TEST_CASE(a_failure_at_the_last_file_leaves_the_folder_as_it_was)
{
  const Workspace w;
  const std::string out = w.file("out");
  std::string errors;
  BOOST_REQUIRE(w.run(w.pair("polygon") + " -q -n 4 -o " + out + " --metrics " + w.file("m.json"), errors) == 0);
  const auto before = snapshot(w.dir.string());
  // The injected full disk, at each of the 5 files of a run (4 frames and the metrics file, the last).
  for(int failing = 1; failing <= 5; ++failing) {
    BOOST_TEST(w.shell("ISOMETRIC_MORPH_FAIL_WRITE=" + std::to_string(failing) + " " + ISOMETRIC_MORPH_TOOL + " " +
                       w.pair("strip") + " -q -n 4 -o " + out + " --metrics " + w.file("m.json"), &errors) == 1);
    BOOST_TEST(errors.rfind("error: cannot write the ", 0) == 0u, errors);
    BOOST_TEST(errors.find(std::strerror(ENOSPC)) != std::string::npos, errors);
    auto after = snapshot(w.dir.string());
    for(const char* log : {"stdout.txt", "stderr.txt"}) after.erase(log);
    auto expected = before;
    for(const char* log : {"stdout.txt", "stderr.txt"}) expected.erase(log);
    BOOST_TEST((after == expected), "failing write " << failing);
  }
  // A time that is refused at the end of --times, and a glTF run failing on its asset.
  w.write_pair(IM::Pose_pair{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 1.9, 0}}, {{0, 1, 2}}},
               "triangle");
  const auto kept = snapshot(out);
  BOOST_TEST(w.run(w.pair("triangle") + " -q --extrapolate --times 0,0.5,1,0.25,-2 --overwrite -o " + out, errors) == 1);
  BOOST_TEST((snapshot(out) == kept));
  BOOST_TEST(w.shell("ISOMETRIC_MORPH_FAIL_WRITE=1 " + std::string(ISOMETRIC_MORPH_TOOL) + " " + w.pair("strip") +
                     " -q -f glb --overwrite -o " + out, &errors) == 1);
  BOOST_TEST((snapshot(out) == kept));
  // The preview's full disk names the preview where the user asked for it, not the staging folder.
  BOOST_TEST(w.shell("ISOMETRIC_MORPH_FAIL_WRITE=1 " + std::string(ISOMETRIC_MORPH_TOOL) + " " + w.pair("strip") +
                     " -q -f none --preview " + w.file("p.png"), &errors) == 1);
  BOOST_TEST(errors.rfind("error: cannot write the preview '" + w.file("p.png") + "': " + std::strerror(ENOSPC), 0) == 0u,
             errors);
  BOOST_TEST(!fs::exists(w.file("p.png")));
}

BOOST_AUTO_TEST_CASE(an_earlier_run_is_never_left_beside_a_new_one)
{
  const Workspace w;
  const std::string out = w.file("out");
  std::string errors;
  BOOST_REQUIRE(w.run(w.pair("strip") + " -q -n 5 -o " + out, errors) == 0);
  BOOST_TEST(w.run(w.pair("polygon") + " -q -n 5 -o " + out, errors) == 0, errors);  // the same names: replaced
  w.expect_refusal(w.pair("polygon") + " -q -n 3 -o " + out, 1, "--overwrite");
  w.expect_refusal(w.pair("polygon") + " -q -n 5 -f ply -o " + out, 1, "--overwrite");
  BOOST_TEST(w.run(w.pair("polygon") + " -q -n 3 -f glb --overwrite -o " + out, errors) == 0, errors);
  BOOST_TEST((Tool_workspace::listing(out) == std::vector<std::string>{"morph.glb"}));
  // Frame names sort in frame order for any count: as many digits as the last needs, at least 4.
  BOOST_TEST(w.run(w.pair("strip") + " -q -n 10001 -j 2 --overwrite -f obj -o " + out, errors) == 0, errors);
  const std::vector<std::string> names = Tool_workspace::listing(out);
  BOOST_TEST(names.size() == 10001u);
  BOOST_TEST(names.front() == "frame_00000.obj");
  BOOST_TEST(names[1000] == "frame_01000.obj");
  BOOST_TEST(names.back() == "frame_10000.obj");
}

BOOST_AUTO_TEST_CASE(a_killed_run_leaves_no_file)
{
  const Workspace w;
  std::mt19937 random(20261215);
  // Enough frames that a run is still going when the signal comes, also on a loaded machine.
  const std::vector<std::string> arguments = {w.file("plate_source.off"), w.file("plate_target.off"), "-n", "3000",
                                              "-j", "2", "--metrics", w.file("m.json"), "-o", w.file("out")};
  int interrupted = 0;
  const int signals[] = {SIGINT, SIGTERM, SIGHUP};
  for(int trial = 0; trial < 9; ++trial) {
    const int signal = signals[trial % 3];
    const pid_t pid = w.start(arguments, w.file("log.txt"));
    // Most trials wait for the first finished frame (files are being written then), the others not.
    if(trial % 4 != 3)
      for(int wait = 0; wait < 2000 && Tool_workspace::read(w.file("log.txt")).find("frame ") == std::string::npos; ++wait)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(random() % 300));
    ::kill(pid, signal);
    const int status = Tool_workspace::wait(pid);
    const std::string log = Tool_workspace::read(w.file("log.txt"));
    if(status == -signal) {  // ended before main() took the signals over: nothing was written yet
      BOOST_TEST(!fs::exists(w.file("out")));
    } else if(status == 0) {  // finished before the signal: every file is there
      BOOST_TEST(Tool_workspace::listing(w.file("out")).size() == 3000u);
      BOOST_TEST(fs::exists(w.file("m.json")));
    } else {
      ++interrupted;
      BOOST_TEST(status == 128 + signal, "trial " << trial << ": exit " << status << ", " << log);
      BOOST_TEST(log.find("error: interrupted by SIG") != std::string::npos, log);
      BOOST_TEST(!fs::exists(w.file("out")), "trial " << trial << ": " << Tool_workspace::listing(w.file("out")).size());
      BOOST_TEST(!fs::exists(w.file("m.json")));
    }
    for(const std::string& name : Tool_workspace::listing(w.dir.string()))
      BOOST_TEST(name.find("staging") == std::string::npos, name);
    fs::remove_all(w.file("out"));
    fs::remove(w.file("m.json"));
  }
  BOOST_TEST(interrupted >= 5, interrupted << " of 9 trials interrupted");
}

BOOST_AUTO_TEST_CASE(memory_grows_little_with_threads_and_a_gltf_asset_is_written_from_the_frames_alone)
{
#if defined(__SANITIZE_ADDRESS__)
  BOOST_TEST_MESSAGE("SKIPPED: peak memory is not the tool's own under AddressSanitizer (shadow memory, quarantine)");
#else
  // Generous bounds of the figures the manual states (tool_memory_benchmark measures them).
  const Workspace w;
  const std::string log = w.file("log.txt");
  // A small mesh (1,600 faces): 64 threads cost at most 2 MB each over one thread.
  const std::vector<std::string> plate = {w.file("plate_source.off"), w.file("plate_target.off"), "-q", "-f", "none",
                                          "-n", "64"};
  auto with = [](std::vector<std::string> words, std::initializer_list<std::string> more) {
    words.insert(words.end(), more);
    return words;
  };
  const auto one = w.run_measured(with(plate, {"-j", "1"}), log);
  const auto many = w.run_measured(with(plate, {"-j", "64"}), log);
  BOOST_TEST_REQUIRE(one.first == 0, Tool_workspace::read(log));
  BOOST_TEST_REQUIRE(many.first == 0, Tool_workspace::read(log));
  BOOST_TEST_MESSAGE("1,600 faces: " << one.second << " kB with -j 1, " << many.second << " kB with -j 64");
  BOOST_TEST(double(many.second - one.second) / 63 <= 2048.0, one.second << " kB, " << many.second << " kB");
  // 200 frames of a 20,000-face plate as one glb: the frames once, then streamed (at most 1.5x the asset over
  // the same run without output).
  w.write_pair(IM::rolled_plate(100, 100, 0.5, 2.0, 0.05), "big");
  const std::vector<std::string> big = {w.file("big_source.off"), w.file("big_target.off"), "-q", "-n", "200",
                                        "-j", "2", "-o", w.file("glb")};
  const auto none = w.run_measured(with(big, {"-f", "none"}), log);
  const auto glb = w.run_measured(with(big, {"-f", "glb"}), log);
  BOOST_TEST_REQUIRE(none.first == 0, Tool_workspace::read(log));
  BOOST_TEST_REQUIRE(glb.first == 0, Tool_workspace::read(log));
  const double asset_kb = double(fs::file_size(w.file("glb/morph.glb"))) / 1024;
  BOOST_TEST_MESSAGE("200-frame glb of " << asset_kb << " kB: " << none.second << " kB without output, " << glb.second
                                         << " kB with");
  BOOST_TEST(double(glb.second - none.second) <= 1.5 * asset_kb, glb.second << " kB, " << none.second << " kB");
#endif
}

BOOST_AUTO_TEST_CASE(a_signal_after_the_files_are_in_place_leaves_a_successful_run)
{
  const Workspace w;
  for(const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    std::string errors;
    // The tool signals itself once every file is in place, before the run's scope closes.
    const int status = w.shell("ISOMETRIC_MORPH_SIGNAL_SELF=" + std::to_string(signal) + " " +
                                 std::string(ISOMETRIC_MORPH_TOOL) + " " + w.pair("strip") + " -n 4 -o " +
                                 w.file("out") + " --metrics " + w.file("m.json") + " --overwrite",
                               &errors);
    BOOST_TEST(status == 0, "signal " << signal << ": exit " << status << ", " << errors);
    BOOST_TEST(errors.find("arrived after the run's files were complete: they are in place and the run succeeded") !=
                 std::string::npos, errors);
    BOOST_TEST(errors.find("error:") == std::string::npos, errors);
    BOOST_TEST(Tool_workspace::listing(w.file("out")).size() == 4u);
    BOOST_TEST(fs::exists(w.file("m.json")));
  }
}

BOOST_AUTO_TEST_CASE(concurrent_runs_into_one_folder_give_whole_files_of_one_run)
{
  const Workspace w;
  std::string errors;
  BOOST_REQUIRE(w.run(w.pair("strip") + " -q -n 30 -o " + w.file("a"), errors) == 0);
  BOOST_REQUIRE(w.run(w.pair("polygon") + " -q -n 30 -o " + w.file("b"), errors) == 0);
  const auto a = snapshot(w.file("a")), b = snapshot(w.file("b"));
  for(int trial = 0; trial < 3; ++trial) {
    const pid_t first = w.start({w.file("strip_source.off"), w.file("strip_target.off"), "-q", "-n", "30", "-j", "1",
                                 "-o", w.file("shared")}, w.file("log1.txt"));
    const pid_t second = w.start({w.file("polygon_source.off"), w.file("polygon_target.off"), "-q", "-n", "30", "-j",
                                  "1", "-o", w.file("shared")}, w.file("log2.txt"));
    BOOST_TEST(Tool_workspace::wait(first) == 0, Tool_workspace::read(w.file("log1.txt")));
    BOOST_TEST(Tool_workspace::wait(second) == 0, Tool_workspace::read(w.file("log2.txt")));
    const auto shared = snapshot(w.file("shared"));
    BOOST_TEST((shared == a || shared == b), "trial " << trial << ": the folder mixes the two runs");
    fs::remove_all(w.file("shared"));
  }
}

BOOST_AUTO_TEST_CASE(a_closed_pipe_or_stream_does_not_end_the_run)
{
  const Workspace w;
  std::string errors;
  // Progress to a pipe that closes after its first line: the run completes, its files whole.
  BOOST_TEST(w.shell("bash -c '" + std::string(ISOMETRIC_MORPH_TOOL) + " " + w.pair("plate") + " -n 12 -j 1 -o " +
                     w.file("piped") + " 2>&1 | head -1; exit ${PIPESTATUS[0]}'", &errors) == 0, errors);
  BOOST_TEST(Tool_workspace::listing(w.file("piped")).size() == 12u);
  BOOST_TEST(w.shell("bash -c '" + std::string(ISOMETRIC_MORPH_TOOL) + " " + w.pair("plate") + " -n 12 -o " +
                     w.file("closed") + " <&- >&- 2>&-'") == 0);
  BOOST_TEST(Tool_workspace::listing(w.file("closed")).size() == 12u);
  BOOST_TEST(Tool_workspace::read(w.file("piped/frame_0011.off")) == Tool_workspace::read(w.file("closed/frame_0011.off")));
}

BOOST_AUTO_TEST_CASE(every_number_written_is_finite)
{
  const Workspace w;
  std::string errors;
  // Extrapolation as far as allowed, on a pair at a large scale: every frame of every format finite.
  IM::Pose_pair big = IM::random_bent_polygon(30, 5);
  for(auto* pose : {&big.source, &big.target})
    for(auto& p : *pose)
      for(double& c : p) c *= 1e55;
  w.write_pair(big, "big");
  const std::string times = " -q --extrapolate --times -1000,-3,0,0.5,1,7,1000 --metrics " + w.file("m.json");
  for(const std::string format : {"off", "obj", "ply"}) {
    const std::string out = w.file("big_" + format);
    BOOST_TEST_REQUIRE(w.run(w.pair("big") + times + " --overwrite -f " + format + (format == "ply" ? " --ascii" : "") +
                             " -o " + out, errors) == 0, errors);
    for(const std::string& name : Tool_workspace::listing(out)) {
      std::string text = Tool_workspace::read(out + "/" + name);
      if(format == "ply") text = text.substr(text.find("end_header") + 10);
      check_text_numbers_finite(text, name);
    }
  }
  const nlohmann::json metrics = nlohmann::json::parse(Tool_workspace::read(w.file("m.json")));
  BOOST_TEST(metrics["frames"].size() == 7u);
  for(const auto& frame : metrics["frames"])
    for(const char* key : {"t", "rms_rel_length_error", "max_rel_length_error", "mean_dihedral_deviation_degrees"})
      BOOST_TEST((frame[key].is_number() && std::isfinite(frame[key].get<double>())), key);
  // An isometric pair (a rigid motion) stays isometric at the largest time, and the metrics say so.
  IM::Pose_pair rigid = IM::random_bent_polygon(30, 7);
  for(auto& p : rigid.target) p = {-p[1] + 3, p[0], p[2] + 1};
  w.write_pair(rigid, "rigid");
  BOOST_TEST_REQUIRE(w.run(w.pair("rigid") + " -q -f none --extrapolate --times 1000,-1000 --metrics " +
                           w.file("rigid.json"), errors) == 0, errors);
  // Named: a range-for over a member of a temporary would read freed memory.
  const nlohmann::json rigid_metrics = nlohmann::json::parse(Tool_workspace::read(w.file("rigid.json")));
  for(const auto& frame : rigid_metrics["frames"])
    BOOST_TEST(frame["max_rel_length_error"].get<double>() < 1e-9);

  // What would leave the range is refused up front, with the limit.
  w.expect_refusal(w.pair("strip") + " -f none --extrapolate --times 1e80", 2, "[-1000, 1000]");
  w.expect_refusal(w.pair("strip") + " -f none --extrapolate --times 0,-1000.5", 2, "[-1000, 1000]");
  w.expect_refusal(w.pair("big") + " -q -f glb -o " + w.file("never"), 1, "beyond 1e30");
  w.expect_refusal(w.pair("strip") + " -q -f glb --duration 1e39 -o " + w.file("never"), 2, "[0.001, 1e6]");
  w.expect_refusal(w.pair("strip") + " -q -f gltf --duration 1e-50 -o " + w.file("never"), 2, "0.001");
}

BOOST_AUTO_TEST_CASE(counts_are_bounded_and_parsed_without_wraparound)
{
  const Workspace w;
  const std::string pair = w.pair("strip") + " -f none -q ";
  const std::vector<std::pair<std::string, std::string> > cases = {
    {"-n 100001", "at most 100000"}, {"-n 1e12", "at most 100000"}, {"-j 257", "at most 256"},
    {"-j 4294967296", "at most 256"}, {"-j 1e12", "at most 256"}, {"-j -1", "at least 1"},
    {"--budget 1e9", "at most 100000000"}, {"--budget 1e12", "at most 100000000"},
    {"--iterations 1e7", "at most 10000"}, {"-f glb -o x -n 1025", "at most 1024"},
    {"--threads=", "--threads expects a number"}, {"--quiet=1", "takes no value"}, {"-q5", "unknown option '-q5'"}};
  for(const auto& c : cases) w.expect_refusal(pair + c.first, 2, c.second);
  // (More than 100000 --times values do not fit in one argument: Linux limits one to 128 KiB.)
  // Attached values work as separate ones do.
  std::string errors;
  BOOST_TEST(w.run(pair + "-j1 -n3 --frames=4 --metrics=" + w.file("m.json"), errors) == 0, errors);
  BOOST_TEST(nlohmann::json::parse(Tool_workspace::read(w.file("m.json")))["frames"].size() == 4u);
}

#if !defined(__SANITIZE_ADDRESS__)  // AddressSanitizer reserves terabytes of address space: no ulimit -v there
BOOST_AUTO_TEST_CASE(out_of_memory_is_one_error_line_and_no_file)
{
  const Workspace w;
  w.write_pair(IM::folded_plate(200, 100, {60, 120}, {0.6, -0.8}, {1.0, 1.0}), "large");  // 20301 vertices
  // The tool alone needs about 200 MB of address space; the frames of a glTF asset of 1024 frames of the large
  // plate (about 250 MB) need more than the 400 MB given. 256 threads may (8 MB of stack each; TBB starts no more
  // threads than cores): if they do not fit either, the refusal must be as clean.
  int refused = 0;
  for(const std::string options : {"-m linear -f glb -n 1024 -j 1", "-n 300 -j 256"}) {
    std::string errors;
    const int status = w.shell("bash -c 'ulimit -v 400000; " + std::string(ISOMETRIC_MORPH_TOOL) + " " +
                               w.pair("large") + " -q " + options + " -o " + w.file("out") + " --metrics " +
                               w.file("m.json") + "'", &errors);
    if(status == 0) {  // this machine's tool fits in the limit for this case: nothing to check
      fs::remove_all(w.file("out"));
      fs::remove(w.file("m.json"));
      continue;
    }
    ++refused;
    BOOST_TEST(status == 1, options << ": " << errors);
    BOOST_TEST(errors.rfind("error: ", 0) == 0u, options << ": " << errors);
    BOOST_TEST(std::count(errors.begin(), errors.end(), '\n') == 1, options << ": " << errors);
    BOOST_TEST((errors.find("memory") != std::string::npos || errors.find("thread") != std::string::npos), errors);
    BOOST_TEST(!fs::exists(w.file("out")), options);
    BOOST_TEST(!fs::exists(w.file("m.json")), options);
  }
  BOOST_TEST(refused >= 1);
}
#endif

BOOST_AUTO_TEST_CASE(every_file_reaches_the_disk_before_it_is_renamed_into_place)
{
  // strace (Debian's strace) logs the run's flushes and renames with the paths of their descriptors (-y): every
  // file renamed from the staging folder into place was flushed (fsync) before, and the destination folder after
  // the last rename. Frames written by the tool's own writer (OFF) and by tinygltf (glTF and its buffer).
  if(std::system("command -v strace > /dev/null 2>&1") != 0) {
    test::say_skipped("strace is not installed");
    return;
  }
  const Workspace w;
  const std::vector<std::pair<std::string, std::size_t> > runs = {{"off", 4 + 1}, {"gltf", 2 + 1}};  // files
  for(const auto& [format, files] : runs) {
    const std::string log = w.file("strace_" + format + ".txt");
    const std::string out = (fs::weakly_canonical(w.dir) / ("durable_" + format)).string();
    std::string errors;
    // LeakSanitizer cannot run under ptrace: off for the traced run of a sanitizer build (no effect elsewhere).
    BOOST_REQUIRE_EQUAL(w.shell("ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0\" "
                                "strace -f -y -qq -e trace=fsync,fdatasync,rename,renameat,renameat2 -o " + log +
                                  " " + ISOMETRIC_MORPH_TOOL + " " + w.pair("strip") + " -n 4 -f " + format +
                                  " -o " + out + " --metrics " + out + "/metrics.json -q",
                                &errors),
                        0);
    std::istringstream lines(Tool_workspace::read(log));
    std::set<std::string> flushed;
    std::size_t placed = 0;
    bool folder_flushed_after = false;
    for(std::string line; std::getline(lines, line);) {
      const std::size_t open = line.find('<'), close = line.find('>', open);
      if(line.find("fsync(") != std::string::npos && open != std::string::npos && close != std::string::npos) {
        const std::string path = line.substr(open + 1, close - open - 1);
        flushed.insert(path);
        if(path == out && placed > 0) folder_flushed_after = true;
        continue;
      }
      if(line.find("rename") == std::string::npos) continue;
      // rename("staged", "final") or renameat2(AT_FDCWD, "staged", AT_FDCWD, "final", ...): the first quoted
      // path is the moved one; only those from a staging folder are the run's files
      const std::size_t first = line.find('"'), end = line.find('"', first + 1);
      if(first == std::string::npos || end == std::string::npos) continue;
      const fs::path from = line.substr(first + 1, end - first - 1);
      if(from.parent_path().filename().string().rfind(".isometric-morph-staging-", 0) != 0) continue;
      BOOST_TEST(flushed.count(from.string()) == 1u, format << ": renamed without a flush: " << from);
      ++placed;
      folder_flushed_after = false;
    }
    BOOST_TEST(placed == files, format << ":\n" << Tool_workspace::read(log));
    BOOST_TEST(folder_flushed_after, format << ": the output folder is not flushed after the renames");
  }
}

BOOST_AUTO_TEST_CASE(a_run_removes_the_staging_folder_of_a_killed_run_but_never_a_live_one)
{
  // kill -9 leaves the run's staging folder behind (nothing can remove it then); the next run into the folder
  // removes it, saying so in one line, and succeeds. A run beside a live one leaves the live run's folder alone.
  const Workspace w;
  std::mt19937 random(20261222);
  const std::string out = w.file("out");
  auto staging_folders = [](const std::string& folder) {
    std::vector<std::string> found;
    for(const std::string& name : Tool_workspace::listing(folder))
      if(name.find(".isometric-morph-staging-") != std::string::npos && name.find('/') == std::string::npos)
        found.push_back(name);
    return found;
  };
  auto start_long_run = [&](const std::string& into) {
    const pid_t pid = w.start({w.file("plate_source.off"), w.file("plate_target.off"), "-n", "3000", "-j", "2",
                               "-o", into},
                              w.file("log.txt"));
    for(int wait = 0; wait < 3000 && staging_folders(into).empty(); ++wait)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return pid;
  };
  int left_behind = 0;
  for(int trial = 0; trial < 10; ++trial) {
    const pid_t pid = start_long_run(out);
    std::this_thread::sleep_for(std::chrono::milliseconds(random() % 400));
    ::kill(pid, SIGKILL);
    BOOST_TEST(Tool_workspace::wait(pid) == -SIGKILL);
    const std::size_t stale = staging_folders(out).size();
    left_behind += int(stale);
    std::string errors;
    BOOST_TEST(w.run(w.pair("strip") + " -n 3 -q -o " + out, errors) == 0, errors);
    BOOST_TEST(staging_folders(out).empty(), "trial " << trial);
    BOOST_TEST(Tool_workspace::listing(out).size() == 3u, "trial " << trial);
    BOOST_TEST(std::count(errors.begin(), errors.end(), '\n') == long(stale), errors);
    if(stale) BOOST_TEST(errors.find("the staging folder of a run that did not finish") != std::string::npos, errors);
    fs::remove_all(out);
  }
  BOOST_TEST(left_behind >= 5, left_behind << " of 10 killed runs left a staging folder");

  // A live run: its staging folder stays while another run writes into the same folder.
  const pid_t live = start_long_run(out);
  const std::vector<std::string> its_folder = staging_folders(out);
  BOOST_REQUIRE_EQUAL(its_folder.size(), 1u);
  std::string errors;
  BOOST_TEST(w.run(w.pair("strip") + " -n 3 -q -o " + out, errors) == 0, errors);
  BOOST_TEST(errors.empty(), errors);
  BOOST_TEST(fs::exists(fs::path(out) / its_folder.front()));
  ::kill(live, SIGTERM);
  Tool_workspace::wait(live);
}
