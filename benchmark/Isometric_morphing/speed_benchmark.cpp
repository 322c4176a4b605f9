// The cost of a whole morph, method against method, side by side in one run: on the real pose pairs of
// ../shared/METRICS.md and on generated pairs of about 125k and 1M faces (a rolled plate with some stretch,
// `rolled_plate()`, and a bumpy torus, `bumpy_torus()`, a closed surface).
//
// For every case and method (refined, gauss-newton, and the deformation-gradient baseline DG): the setup (the
// morph's constructor) on J threads, 41 frames t = k / 40 on J threads, and the time per frame on one thread
// (the fastest of 3 passes over 9 frames, t = k / 10). Each method runs in a child process of its own, so that
// its peak memory (the child's maximum resident set, the mesh and its two poses included, as a user's process
// would hold them) is its own; "kB/face" is that peak per face. Then per case: gauss-newton's setup + 41 frames
// against refined's (the ratio a user waits), its time per frame against DG's, and, between the generated
// sizes, how much each setup grows from 125k to 1M faces.
//
// usage: speed_benchmark [DATA_DIR] [--threads J] [--case NAME] [--max-faces N] [--timeout SECONDS]
//                        [--tuned-allocator]
//   DATA_DIR: the real pairs' folder (default ../shared/data; skipped visibly where absent); J: threads (default
//   all the machine's); --case: that case only (a pair's name, or plate125k, plate1M, torus125k, torus1M);
//   --max-faces: skip cases above N faces; --timeout: a method still running after it is stopped and reported so
//   (default 1200); --tuned-allocator: with glibc's allocator tuned as the tool tunes it (tuned_allocator.h),
//   otherwise as a program that uses the library gets it (GLIBC_TUNABLES as in the environment).

#include <CGAL/Isometric_morphing.h>
#include <CGAL/Isometric_morphing/internal/Parallel_for.h>

#include "real_pairs.h"
#include "tuned_allocator.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace IM = CGAL::Isometric_morphing;
using isometric_morph_io::Kernel;
using isometric_morph_io::Mesh;
typedef Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_3> Point_map;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Figures
{
  double setup = 0, frames41 = 0, per_frame = 0, peak_kb = 0;
  bool done = false;
  std::string why;  // where not done
};

// Times one morph (made by `make`) as the comment at the top says; runs in the child.
template <class Morph>
Figures time_morph(const Mesh& mesh, std::size_t threads, const std::function<Morph()>& make)
{
  Figures f;
  auto start = std::chrono::steady_clock::now();
  const Morph morph = make();
  f.setup = seconds_since(start);
  start = std::chrono::steady_clock::now();
  IM::internal::parallel_for(41, threads, [&](std::size_t k) {
    auto frame = get(CGAL::dynamic_vertex_property_t<Kernel::Point_3>(), mesh);
    morph.pose_at(double(k) / 40, frame);
  });
  f.frames41 = seconds_since(start);
  auto frame = get(CGAL::dynamic_vertex_property_t<Kernel::Point_3>(), mesh);
  f.per_frame = 1e300;
  for(int pass = 0; pass < 3; ++pass) {
    start = std::chrono::steady_clock::now();
    for(int k = 1; k < 10; ++k) morph.pose_at(k / 10.0, frame);
    f.per_frame = std::min(f.per_frame, seconds_since(start) / 9);
  }
  f.done = true;
  return f;
}

// Runs `measure` in a child process and returns its figures with the child's peak memory; a child that fails,
// or runs past `timeout` seconds (then killed), is reported as not done.
Figures in_child(const std::function<Figures()>& measure, double timeout)
{
  int channel[2];
  if(pipe(channel) != 0) return Figures{0, 0, 0, 0, false, "no pipe"};
  const pid_t child = fork();
  if(child == 0) {
    close(channel[0]);
    Figures f;
    try {
      f = measure();
    } catch(const std::exception& e) {
      std::fprintf(stderr, "  %s\n", e.what());
    }
    const double values[4] = {f.setup, f.frames41, f.per_frame, f.done ? 1.0 : 0.0};
    const ssize_t written = write(channel[1], values, sizeof values);
    _exit(written == ssize_t(sizeof values) ? 0 : 1);
  }
  close(channel[1]);
  Figures f;
  if(child < 0) {
    close(channel[0]);
    f.why = "no child process";
    return f;
  }
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  struct rusage usage;
  pid_t ended = 0;
  while((ended = wait4(child, &status, WNOHANG, &usage)) == 0) {
    if(seconds_since(start) > timeout) {
      kill(child, SIGKILL);
      wait4(child, &status, 0, &usage);
      close(channel[0]);
      f.why = "not done after " + std::to_string(int(timeout)) + " s";
      return f;
    }
    usleep(20000);
  }
  double values[4] = {0, 0, 0, 0};
  const bool read_all = read(channel[0], values, sizeof values) == ssize_t(sizeof values);
  close(channel[0]);
  if(!read_all || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || values[3] != 1.0) {
    f.why = "failed";
    return f;
  }
  f.setup = values[0];
  f.frames41 = values[1];
  f.per_frame = values[2];
  f.peak_kb = double(usage.ru_maxrss);
  f.done = true;
  return f;
}

struct Case
{
  std::string name;
  std::function<void(Mesh&, Point_map&)> make;  // builds the mesh (source pose) and its target
};

} // namespace

int main(int argc, char** argv)
{
  std::string data = "../shared/data", only;
  std::size_t threads = std::max(1u, std::thread::hardware_concurrency()), max_faces = std::size_t(-1);
  double timeout = 1200;
  bool tuned_allocator = false;
  for(int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if(std::strcmp(argv[i], "--threads") == 0 && has_value) threads = std::size_t(std::atoi(argv[++i]));
    else if(std::strcmp(argv[i], "--case") == 0 && has_value) only = argv[++i];
    else if(std::strcmp(argv[i], "--max-faces") == 0 && has_value) max_faces = std::size_t(std::atof(argv[++i]));
    else if(std::strcmp(argv[i], "--timeout") == 0 && has_value) timeout = std::atof(argv[++i]);
    else if(std::strcmp(argv[i], "--tuned-allocator") == 0) tuned_allocator = true;
    else if(argv[i][0] == '-') {
      std::fprintf(stderr, "speed_benchmark: unknown option or missing value: %s\nusage: speed_benchmark [DATA_DIR] "
                   "[--threads J] [--case NAME] [--max-faces N] [--timeout SECONDS] [--tuned-allocator]\n", argv[i]);
      return 2;
    }
    else data = argv[i];
  }
  if(tuned_allocator) isometric_morph_tool::start_again_with_tuned_allocator(argv);  // before any work

  std::vector<Case> cases;
  if(real_pairs::data_folder_is_there(data))
    for(const real_pairs::Pair& p : real_pairs::pairs)
      cases.push_back({p.name, [&data, p](Mesh& mesh, Point_map& target) {
                         isometric_morph_io::Pose_pair_mesh pm;
                         if(!real_pairs::read(data, p, pm)) return;
                         mesh = pm.mesh;
                         target = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:target").first;
                         for(auto v : vertices(mesh)) target[v] = get(pm.target, v);
                       }});
  // A generated pair, made only when its case runs.
  auto generated = [](Mesh& mesh, Point_map& target, const IM::Pose_pair& pair) {
    IM::make_mesh(pair.source, pair.triangles, mesh);
    target = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:target").first;
    IM::set_pose(mesh, pair.target, target);
  };
  // about 125k and 1M faces: 250 x 250 and 707 x 707 squares, 250 x 250 and 708 x 706 quads
  cases.push_back({"plate125k", [=](Mesh& m, Point_map& t) { generated(m, t, IM::rolled_plate(250, 250, 2, 4, 0.2)); }});
  cases.push_back({"torus125k", [=](Mesh& m, Point_map& t) { generated(m, t, IM::bumpy_torus(250, 250)); }});
  cases.push_back({"plate1M", [=](Mesh& m, Point_map& t) { generated(m, t, IM::rolled_plate(707, 707, 2, 4, 0.2)); }});
  cases.push_back({"torus1M", [=](Mesh& m, Point_map& t) { generated(m, t, IM::bumpy_torus(708, 706)); }});

  const char* tunables = std::getenv("GLIBC_TUNABLES");
  std::printf("threads: %zu (setup and the 41 frames); per frame: one thread; GLIBC_TUNABLES: %s\n", threads,
              tunables != nullptr ? tunables : "(none)");
  std::printf("%-12s %9s %-13s %9s %10s %11s %10s %9s\n", "case", "faces", "method", "setup s", "41 frames s",
              "total s", "ms/frame", "kB/face");
  std::map<std::string, std::map<std::string, Figures> > all;
  std::map<std::string, double> faces_of;
  std::vector<std::string> summary;
  for(const Case& c : cases) {
    if(!only.empty() && only != c.name) continue;
    Mesh mesh;
    Point_map target;
    c.make(mesh, target);
    if(mesh.number_of_faces() == 0 || mesh.number_of_faces() > max_faces) continue;
    const double faces = double(mesh.number_of_faces());
    faces_of[c.name] = faces;
    auto run = [&](IM::Reconstruction_method method) {
      return in_child([&] {
        typedef IM::Isometric_morph<Mesh> Morph;
        return time_morph<Morph>(mesh, threads, [&] {
          return Morph(mesh, mesh.points(), target,
                       IM::parameters::reconstruction_method(method).number_of_threads(threads));
        });
      }, timeout);
    };
    std::map<std::string, Figures>& figures = all[c.name];
    figures["DG"] = in_child([&] {
      typedef IM::Deformation_gradient_interpolation<Mesh> Morph;
      return time_morph<Morph>(mesh, threads, [&] { return Morph(mesh, mesh.points(), target); });
    }, timeout);
    figures["refined"] = run(IM::Reconstruction_method::refined);
    figures["gauss-newton"] = run(IM::Reconstruction_method::gauss_newton);
    for(const char* method : {"DG", "refined", "gauss-newton"}) {
      const Figures& f = figures[method];
      if(f.done)
        std::printf("%-12s %9.0f %-13s %9.3f %10.3f %11.3f %10.2f %9.3f\n", c.name.c_str(), faces, method, f.setup,
                    f.frames41, f.setup + f.frames41, 1e3 * f.per_frame, f.peak_kb / faces);
      else
        std::printf("%-12s %9.0f %-13s %s\n", c.name.c_str(), faces, method, f.why.c_str());
      std::fflush(stdout);
    }
    const Figures &r = figures["refined"], &g = figures["gauss-newton"], &d = figures["DG"];
    char line[300];
    if(r.done && g.done && d.done) {
      const double ratio = (g.setup + g.frames41) / (r.setup + r.frames41), per_frame = g.per_frame / d.per_frame;
      std::snprintf(line, sizeof line,
                    "%-12s gauss-newton / refined, setup + 41 frames: %.2fx (<= 4: %s, moonshot 2: %s) | per frame "
                    "%.2fx DG (<= 5: %s, moonshot 2: %s)",
                    c.name.c_str(), ratio, ratio <= 4 ? "yes" : "NO", ratio <= 2 ? "yes" : "no", per_frame,
                    per_frame <= 5 ? "yes" : "NO", per_frame <= 2 ? "yes" : "no");
    } else {
      std::snprintf(line, sizeof line, "%-12s gauss-newton / refined: not measured (%s)", c.name.c_str(),
                    !g.done ? g.why.c_str() : !r.done ? r.why.c_str() : d.why.c_str());
    }
    summary.push_back(line);
  }

  std::printf("\ntargets (total and per frame):\n");
  for(const std::string& line : summary) std::printf("%s\n", line.c_str());
  std::printf("\nscale, 125k -> 1M faces (setup grows <= 10x; at 1M: refined <= 5 s and <= 1 kB/face, gauss-newton "
              "<= 20 s, moonshot 10 s, and <= 2 kB/face):\n");
  for(const char* shape : {"plate", "torus"}) {
    const std::string small = std::string(shape) + "125k", large = std::string(shape) + "1M";
    if(!all.count(small) || !all.count(large)) continue;
    const double size_ratio = faces_of[large] / faces_of[small];
    for(const char* method : {"refined", "gauss-newton"}) {
      const Figures &a = all[small][method], &b = all[large][method];
      if(!a.done || !b.done) {
        std::printf("%-6s %-13s not measured (%s)\n", shape, method, (!b.done ? b.why : a.why).c_str());
        continue;
      }
      const bool refined = std::strcmp(method, "refined") == 0;
      const double growth = b.setup / a.setup, per_face = b.peak_kb / faces_of[large];
      const double setup_limit = refined ? 5 : 20, memory_limit = refined ? 1 : 2;
      std::printf("%-6s %-13s faces x%.1f, setup x%.1f (<= 10: %s) | at 1M: setup %.2f s (<= %.0f: %s), %.3f kB/face "
                  "(<= %.0f: %s)\n",
                  shape, method, size_ratio, growth, growth <= 10 ? "yes" : "NO", b.setup, setup_limit,
                  b.setup <= setup_limit ? "yes" : "NO", per_face, memory_limit,
                  per_face <= memory_limit ? "yes" : "NO");
    }
  }
  return 0;
}
