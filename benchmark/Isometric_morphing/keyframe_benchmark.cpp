// Keyframes (the protocol of METRICS.md in the data's folder): from a sequence of frames keep every k-th as a key,
// rebuild the dropped frames at their times, and compare them with the real frames: vertex RMS distance over the
// real frame's bounding-box diagonal, no alignment, the mean over the dropped frames. The paths through the keys:
//   PL      vertex piecewise-linear between consecutive keys;
//   CR      vertex Catmull-Rom, uniform, through the keys (phantom end keys 2 P_0 - P_1 and 2 P_K-1 - P_K-2);
//   chain   the two-pose Isometric_morph key to key (default method), one morph per segment;
//   keys    the K-key Isometric_morph through all the keys (default method: polygon on the folding strip);
//   refined, gauss-newton  the same with these methods: gauss-newton's distance should stay within 1.10x
//           refined's, and for both the largest E of a dropped frame (its targets the path's) against the
//           minimum of its basin (target 1.5x for gauss-newton).
// Then, for the chained and the K-key morph, the velocity jump at the interior keys: |d_after - d_before| /
// mean(d), d the RMS vertex step over h = 1e-3 just before and just after the key (the largest over the keys; for
// the K-key morph also with h = 1e-4: a C1 path's jump shrinks with h, a kink's does not), and on the isometric
// ground truth the isometry of the rebuilt frames (the largest relative edge-length error against the
// rest lengths). With k = 2, the time per dropped frame of the chained and the K-key morph, measured side by side
// (15 interleaved rounds, the fastest of each kept: the machines are noisy).
//
// Sequences: the folding strip of folding_strip_animation() (25 frames, isometric at every instant), a tube
// bending, twisting and stretching (25 frames, generated here, not isometric), and the captured sequences
// goast/cactus/cactus0..9 and goast/sphere/defSphere0..9 of DATA_DIR (skipped, with a line, when absent).
// Keys are kept every k = 2, 3, 4 frames where that gives at least 3 keys (the frames after the last key that
// fits are left out).
//
// usage: keyframe_benchmark [DATA_DIR]      (default: ../shared/data, relative to the working directory)

#include <CGAL/Isometric_morphing.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Gauss_newton_fit.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Isometric_energy_terms.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace IM = CGAL::Isometric_morphing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Property_map<Mesh::Vertex_index, Point> Point_map;
typedef std::vector<Eigen::Vector3d> Frame;  // by vertex index
typedef std::function<Frame(double)> Path;   // the frame at a time of [0, 1]

namespace {

struct Sequence
{
  std::string name;
  Mesh mesh;                  // the connectivity (and the first frame)
  std::vector<Frame> frames;  // at times j / (frames - 1)
  bool isometric = false;     // every frame has the first frame's edge lengths
};

std::vector<std::array<double, 3> > to_array(const Frame& frame)
{
  std::vector<std::array<double, 3> > points;
  for(const Eigen::Vector3d& p : frame) points.push_back({p.x(), p.y(), p.z()});
  return points;
}

Frame from_array(const std::vector<std::array<double, 3> >& points)
{
  Frame frame;
  for(const auto& p : points) frame.emplace_back(p[0], p[1], p[2]);
  return frame;
}

template <class PointMap>
Frame frame_of(const Mesh& mesh, PointMap points)
{
  Frame frame;
  for(Mesh::Vertex_index v : vertices(mesh)) {
    const Point& p = get(points, v);
    frame.emplace_back(p.x(), p.y(), p.z());
  }
  return frame;
}

double rms_distance(const Frame& a, const Frame& b)
{
  double sum = 0;
  for(std::size_t v = 0; v < a.size(); ++v) sum += (a[v] - b[v]).squaredNorm();
  return std::sqrt(sum / double(a.size()));
}

double bounding_box_diagonal(const Frame& frame)
{
  Eigen::Vector3d lo = frame[0], hi = frame[0];
  for(const Eigen::Vector3d& p : frame) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

Sequence folding_strip()
{
  const IM::Folding_strip_animation animation = IM::folding_strip_animation(20, 1);
  Sequence s;
  s.name = "folding strip";
  s.isometric = true;
  for(int j = 0; j < 25; ++j) s.frames.push_back(from_array(animation.pose(j / 24.0)));
  IM::make_mesh(animation.pose(0), animation.triangles, s.mesh);
  return s;
}

// An open tube (radius 0.5, length 4, 16 around, 20 rings) whose axis bends into an arc of curvature kappa(t)
// while it stretches by s(t) along the axis and twists by tau(t) from one end to the other.
Sequence bending_tube()
{
  const int around = 16, rings = 20;
  const double radius = 0.5, length = 4;
  auto pose = [&](double t) {
    const double kappa = 0.1 + 0.5 * std::sin(CGAL_PI * t) * std::sin(CGAL_PI * t), stretch = 1 + 0.3 * std::sin(CGAL_PI * t),
                 twist = 1.2 * std::sin(2 * CGAL_PI * t);
    Frame frame;
    for(int i = 0; i <= rings; ++i) {
      const double u = length * i / rings, arc = kappa * stretch * u;
      for(int j = 0; j < around; ++j) {
        const double a = 2 * CGAL_PI * j / around + twist * u / length;
        const double x = radius * std::cos(a), y = radius * std::sin(a);
        // The arc's centre line, then the cross-section in its normal plane (normal in xz, binormal y).
        frame.emplace_back((1 - std::cos(arc)) / kappa + x * std::cos(arc), y,
                           std::sin(arc) / kappa - x * std::sin(arc));
      }
    }
    return frame;
  };
  Sequence s;
  s.name = "bending tube";
  for(int j = 0; j < 25; ++j) s.frames.push_back(pose(j / 24.0));
  std::vector<std::array<std::size_t, 3> > triangles;
  for(int i = 0; i < rings; ++i)
    for(int j = 0; j < around; ++j) {
      const std::size_t a = i * around + j, b = i * around + (j + 1) % around, c = b + around, d = a + around;
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
  IM::make_mesh(to_array(s.frames[0]), triangles, s.mesh);
  return s;
}

// `pattern` with %d for the frame number, 0 .. frames - 1, all with the connectivity of the first.
bool read_sequence(const std::string& name, const std::string& pattern, int frames, Sequence& s)
{
  s.name = name;
  for(int j = 0; j < frames; ++j) {
    char path[1024];
    std::snprintf(path, sizeof path, pattern.c_str(), j);
    Mesh mesh;
    if(!std::filesystem::exists(path) || !CGAL::IO::read_polygon_mesh(path, mesh)) {
      std::printf("SKIPPED %s: %s is not there or not readable\n", name.c_str(), path);
      return false;
    }
    try {
      if(j > 0) IM::check_same_connectivity(s.mesh, mesh);
    } catch(const IM::Invalid_input& e) {
      std::printf("SKIPPED %s: %s: %s\n", name.c_str(), path, e.what());
      return false;
    }
    s.frames.push_back(frame_of(mesh, mesh.points()));
    if(j == 0) s.mesh = mesh;
  }
  return true;
}

// Which key segment a time of [0, 1] is in (keys at uniform times), and where in it.
struct Location
{
  std::size_t segment;
  double u;
};

Location locate(double t, std::size_t keys)
{
  const double x = t * double(keys - 1);
  const std::size_t s = std::min<std::size_t>(std::size_t(std::max(0.0, std::floor(x))), keys - 2);
  return {s, x - double(s)};
}

Path piecewise_linear(const std::vector<Frame>& keys)
{
  return [&keys](double t) {
    const Location at = locate(t, keys.size());
    Frame frame(keys[0].size());
    for(std::size_t v = 0; v < frame.size(); ++v)
      frame[v] = (1 - at.u) * keys[at.segment][v] + at.u * keys[at.segment + 1][v];
    return frame;
  };
}

Path catmull_rom(const std::vector<Frame>& keys)
{
  return [&keys](double t) {
    const std::size_t K = keys.size();
    const Location at = locate(t, K);
    const std::size_t s = at.segment;
    const double u = at.u;
    Frame frame(keys[0].size());
    for(std::size_t v = 0; v < frame.size(); ++v) {
      const Eigen::Vector3d& p1 = keys[s][v];
      const Eigen::Vector3d& p2 = keys[s + 1][v];
      const Eigen::Vector3d p0 = s > 0 ? keys[s - 1][v] : Eigen::Vector3d(2 * p1 - p2);
      const Eigen::Vector3d p3 = s + 2 < K ? keys[s + 2][v] : Eigen::Vector3d(2 * p2 - p1);
      frame[v] = 0.5 * (2 * p1 + u * (p2 - p0) + u * u * (2 * p0 - 5 * p1 + 4 * p2 - p3) +
                        u * u * u * (3 * p1 - p0 - 3 * p2 + p3));
    }
    return frame;
  };
}

// The largest velocity jump at the interior keys of a path with `keys` keys (see the top of this file).
double velocity_jump(const Path& path, std::size_t keys, double h = 1e-3)
{
  double jump = 0;
  for(std::size_t k = 1; k + 1 < keys; ++k) {
    const double t = double(k) / double(keys - 1);
    const Frame at = path(t);
    const double before = rms_distance(at, path(t - h)), after = rms_distance(path(t + h), at);
    jump = std::max(jump, std::abs(after - before) / (0.5 * (before + after)));
  }
  return jump;
}

// The largest relative edge-length error of `frame` against the edge lengths of `rest`.
double isometry_error(const Mesh& mesh, const Frame& rest, const Frame& frame)
{
  double error = 0;
  for(Mesh::Edge_index e : edges(mesh)) {
    const std::size_t a = source(halfedge(e, mesh), mesh), b = target(halfedge(e, mesh), mesh);
    const double l = (rest[a] - rest[b]).norm();
    error = std::max(error, std::abs((frame[a] - frame[b]).norm() - l) / l);
  }
  return error;
}

// E of a frame of a path through `keys` (at uniform times), its targets the path's lengths and dihedral angles
// (Isometric_energy_terms), against the minimum of its basin: a long run of the fit from the frame.
class Basin_reference
{
public:
  Basin_reference(const Mesh& mesh, const std::vector<Frame>& keys)
    : m_terms(face_vertices(mesh), keys, IM::internal::Key_timeline::uniform(keys.size())),
      m_fit(num_vertices(mesh), m_terms.edge_ends, m_terms.hinges, m_terms.mean_lengths())
  {
    m_long_run.max_iterations = 60;
    m_long_run.max_cg_iterations = 300;
    m_long_run.cg_tolerance = 1e-3;
    m_long_run.relative_decrease = 1e-7;
    m_long_run.max_rejections_in_a_row = 0;
  }

  // E(frame) / E(basin minimum)
  double ratio(double t, const Frame& frame) const
  {
    const std::vector<double> lengths = m_terms.lengths_at(t), angles = m_terms.angles_at(t);
    Frame x = frame;
    const double e = m_fit.energy(lengths, angles, frame), minimum = m_fit.fit(lengths, angles, x, m_long_run).energy;
    return e / minimum;
  }

private:
  static std::vector<std::uint32_t> face_vertices(const Mesh& mesh)
  {
    std::vector<std::uint32_t> corners;
    for(Mesh::Face_index f : faces(mesh))
      for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, mesh), mesh)) corners.push_back(std::uint32_t(v));
    return corners;
  }

  IM::internal::Isometric_energy_terms m_terms;
  IM::internal::Gauss_newton_fit<> m_fit;
  IM::internal::Gauss_newton_options m_long_run;
};

// The fastest of `rounds` rounds of the given frames, for each path, the paths interleaved in every round.
std::vector<double> seconds_per_frame(const std::vector<Path>& paths, const std::vector<double>& times,
                                      int rounds = 15)
{
  std::vector<double> best(paths.size(), 1e300);
  for(int r = 0; r < rounds; ++r)
    for(std::size_t i = 0; i < paths.size(); ++i) {
      const auto start = std::chrono::steady_clock::now();
      for(double t : times) paths[i](t);
      best[i] = std::min(best[i], std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
                                    double(times.size()));
    }
  return best;
}

void run(Sequence& s)
{
  // How far consecutive frames are apart (a captured "sequence" may be a set of poses in no temporal order).
  double smallest_step = 1e300, largest_step = 0;
  for(std::size_t j = 0; j + 1 < s.frames.size(); ++j) {
    const double step = rms_distance(s.frames[j], s.frames[j + 1]) / bounding_box_diagonal(s.frames[j]);
    smallest_step = std::min(smallest_step, step);
    largest_step = std::max(largest_step, step);
  }
  std::printf("\n%s: %zu vertices, %zu frames, consecutive frames %.3g .. %.3g of the diagonal apart\n",
              s.name.c_str(), std::size_t(num_vertices(s.mesh)), s.frames.size(), smallest_step, largest_step);
  std::printf("%3s %4s %10s %10s %10s %10s %7s %7s %7s %7s %7s %9s %9s\n", "k", "keys", "PL", "CR", "chain",
              "keys", "keys/CR", "k/chain", "jump ch", "jump k", "h/10", "iso ch", "iso k");
  for(std::size_t k : {2, 3, 4}) {
    const std::size_t K = (s.frames.size() - 1) / k + 1, used = (K - 1) * k + 1;
    if(K < 3)
      continue;
    std::vector<Frame> keys;
    std::vector<Point_map> key_maps;
    for(std::size_t i = 0; i < K; ++i) {
      keys.push_back(s.frames[i * k]);
      key_maps.push_back(s.mesh.add_property_map<Mesh::Vertex_index, Point>("v:key" + std::to_string(i)).first);
      IM::set_pose(s.mesh, to_array(keys.back()), key_maps.back());
    }
    std::vector<std::unique_ptr<IM::Isometric_morph<Mesh> > > segments;
    for(std::size_t i = 0; i + 1 < K; ++i)
      segments.emplace_back(new IM::Isometric_morph<Mesh>(s.mesh, key_maps[i], key_maps[i + 1]));
    auto output = s.mesh.add_property_map<Mesh::Vertex_index, Point>("v:output").first;
    const Path chain = [&](double t) {
      const Location at = locate(t, K);
      segments[at.segment]->pose_at(at.u, output);
      return frame_of(s.mesh, output);
    };
    const IM::Isometric_morph<Mesh> keyed(s.mesh, key_maps);
    const Path ours = [&](double t) {
      keyed.pose_at(t, output);
      return frame_of(s.mesh, output);
    };
    const IM::Isometric_morph<Mesh> keyed_refined(
      s.mesh, key_maps, {}, IM::parameters::reconstruction_method(IM::Reconstruction_method::refined));
    const IM::Isometric_morph<Mesh> keyed_gauss_newton(
      s.mesh, key_maps, {}, IM::parameters::reconstruction_method(IM::Reconstruction_method::gauss_newton));
    auto path_of = [&](const IM::Isometric_morph<Mesh>& morph) -> Path {
      return [&](double t) {
        morph.pose_at(t, output);
        return frame_of(s.mesh, output);
      };
    };
    const Path ours_refined = path_of(keyed_refined), ours_gauss_newton = path_of(keyed_gauss_newton);
    const std::vector<Path> paths = {piecewise_linear(keys), catmull_rom(keys), chain, ours, ours_refined,
                                     ours_gauss_newton};
    const Basin_reference basins(s.mesh, keys);
    double worst_basin_ratio[2] = {0, 0};  // refined and gauss-newton through the keys

    std::vector<double> error(paths.size(), 0.0);
    std::vector<double> isometry(paths.size(), 0.0);
    std::vector<double> dropped_times;
    for(std::size_t j = 0; j < used; ++j) {
      if(j % k == 0)
        continue;
      const double t = double(j) / double(used - 1);
      dropped_times.push_back(t);
      const double diagonal = bounding_box_diagonal(s.frames[j]);
      for(std::size_t i = 0; i < paths.size(); ++i) {
        const Frame frame = paths[i](t);
        error[i] += rms_distance(frame, s.frames[j]) / diagonal;
        if(s.isometric) isometry[i] = std::max(isometry[i], isometry_error(s.mesh, s.frames[0], frame));
        if(i >= 4 && !keyed_refined.uses_exact_walk())
          worst_basin_ratio[i - 4] = std::max(worst_basin_ratio[i - 4], basins.ratio(t, frame));
      }
    }
    for(double& e : error) e /= double(dropped_times.size());
    char iso[2][32] = {"-", "-"};
    if(s.isometric)
      for(int i = 0; i < 2; ++i) std::snprintf(iso[i], sizeof iso[i], "%.2g", isometry[2 + i]);
    std::printf("%3zu %4zu %10.3e %10.3e %10.3e %10.3e %7.3f %7.3f %7.3f %7.3f %7.4f %9s %9s\n", k, K,
                error[0], error[1], error[2], error[3], error[3] / error[1], error[3] / error[2],
                velocity_jump(chain, K), velocity_jump(ours, K), velocity_jump(ours, K, 1e-4), iso[0], iso[1]);
    std::printf("    through the keys: refined %.3e, gauss-newton %.3e (%.3fx refined, target <= 1.10), jump %.3f",
                error[4], error[5], error[5] / error[4], velocity_jump(ours_gauss_newton, K));
    if(keyed_refined.uses_exact_walk())
      std::printf("; the refined walk is exact: gauss-newton gives its frames\n");
    else
      std::printf("; E / its basin's minimum, largest over the dropped frames: refined %.3f, gauss-newton %.3f "
                  "(target <= 1.5)\n", worst_basin_ratio[0], worst_basin_ratio[1]);
    if(k == 2) {
      const std::vector<double> seconds = seconds_per_frame({chain, ours}, dropped_times);
      std::printf("    ms per frame (side by side, fastest of 15 rounds): chain %.3f, keys %.3f (%.2fx); method %s\n",
                  1e3 * seconds[0], 1e3 * seconds[1], seconds[1] / seconds[0], IM::method_name(keyed.method()));
    }
    for(Point_map& map : key_maps) s.mesh.remove_property_map(map);
    s.mesh.remove_property_map(output);
  }
}

} // namespace

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : "../shared/data";
  std::vector<Sequence> sequences;
  sequences.push_back(folding_strip());
  sequences.push_back(bending_tube());
  Sequence cactus, sphere;
  if(read_sequence("cactus", data + "/goast/cactus/cactus%d.ply", 10, cactus)) sequences.push_back(std::move(cactus));
  if(read_sequence("sphere", data + "/goast/sphere/defSphere%d.ply", 10, sphere))
    sequences.push_back(std::move(sphere));
  std::printf("vertex RMS over the bounding-box diagonal, mean over the dropped frames; jump: the largest velocity "
              "jump at an interior key (h = 1e-3, h/10: 1e-4); iso: the largest relative edge error of the rebuilt "
              "frames (isometric sequences)\n");
  for(Sequence& s : sequences) run(s);
  return 0;
}
