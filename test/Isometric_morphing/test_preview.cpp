// The tool's --preview contact sheet, run as a user runs it: the PNG is read back and its pixels checked.
#define BOOST_TEST_MODULE preview
#include <boost/test/unit_test.hpp>

#include "tool_workspace.h"

#include "contact_sheet.h"  // only for the height of the label band

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace test;
namespace fs = std::filesystem;

namespace {

// The layout the help text promises: panels of 400 x 300 pixels.
const int panel_width = 400, panel_height = 300;
const int mesh_height = panel_height - isometric_morph_preview::label_height;  // the panel above its label

// A scratch folder with source/target pairs, removed at the end.
struct Workspace : Tool_workspace
{
  Workspace() : Tool_workspace("preview_test")
  {
    const IM::Pose_pair strip = IM::sine_strip(40);
    write_pair(strip, "strip");
    IM::Pose_pair still = strip;  // source == target: nothing moves
    still.target = still.source;
    write_pair(still, "still");
    write_pair(IM::folded_plate(6, 3, {2, 4}, {0.3, -0.5}, {1.2, 1.0}), "plate");
    IM::Pose_pair still_plate = IM::folded_plate(6, 3, {2, 4}, {0.3, -0.5}, {1.2, 1.0});
    still_plate.target = still_plate.source;
    write_pair(still_plate, "still_plate");
    IM::Pose_pair moved = strip;  // a rigid translation, which the morph follows rigidly
    for(auto& p : moved.target) p[0] += 20;
    write_pair(moved, "moved");
    // A plate 2 wide (x) and 10 long (y), folded a little along x = 1: tall when y is up.
    write_pair(IM::folded_plate(2, 10, {1}, {0.3}, {0.6}), "tall");
  }
};

// An RGB image read back with stb_image.
struct Image
{
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;

  explicit Image(const std::string& file)
  {
    int channels = 0;
    unsigned char* data = stbi_load(file.c_str(), &width, &height, &channels, 3);
    BOOST_REQUIRE_MESSAGE(data, "cannot read " << file << ": " << stbi_failure_reason());
    rgb.assign(data, data + std::size_t(width) * height * 3);
    stbi_image_free(data);
  }
  unsigned pixel(int x, int y) const
  {
    const unsigned char* p = &rgb[(std::size_t(y) * width + x) * 3];
    return unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2];
  }
};

const unsigned white = 0xffffff;

// The pixels of one panel's mesh area (above its label), row by row; panels numbered left to right, top down.
std::vector<unsigned> mesh_area(const Image& image, int panel)
{
  const int columns = image.width / panel_width;
  const int x0 = (panel % columns) * panel_width, y0 = (panel / columns) * panel_height;
  std::vector<unsigned> pixels;
  for(int y = y0; y < y0 + mesh_height; ++y)
    for(int x = x0; x < x0 + panel_width; ++x) pixels.push_back(image.pixel(x, y));
  return pixels;
}

std::vector<unsigned> label_band(const Image& image, int panel)
{
  const int columns = image.width / panel_width;
  const int x0 = (panel % columns) * panel_width, y0 = (panel / columns) * panel_height;
  std::vector<unsigned> pixels;
  for(int y = y0 + mesh_height; y < y0 + panel_height; ++y)
    for(int x = x0; x < x0 + panel_width; ++x) pixels.push_back(image.pixel(x, y));
  return pixels;
}

double covered_share(const std::vector<unsigned>& pixels)
{
  return double(std::count_if(pixels.begin(), pixels.end(), [](unsigned p) { return p != white; })) /
         double(pixels.size());
}

double differing_share(const std::vector<unsigned>& a, const std::vector<unsigned>& b)
{
  std::size_t different = 0;
  for(std::size_t i = 0; i < a.size(); ++i) different += a[i] != b[i];
  return double(different) / double(a.size());
}

// The mesh stays off the panel's edges: framed with a margin, not clipped.
bool has_blank_border(const std::vector<unsigned>& pixels)
{
  for(int x = 0; x < panel_width; ++x)
    if(pixels[x] != white || pixels[std::size_t(mesh_height - 1) * panel_width + x] != white) return false;
  for(int y = 0; y < mesh_height; ++y)
    if(pixels[std::size_t(y) * panel_width] != white || pixels[std::size_t(y) * panel_width + panel_width - 1] != white)
      return false;
  return true;
}

// The share of the panel's width and height that the mesh's pixels span.
std::pair<double, double> extent(const std::vector<unsigned>& pixels)
{
  int x_min = panel_width, x_max = -1, y_min = mesh_height, y_max = -1;
  for(int y = 0; y < mesh_height; ++y)
    for(int x = 0; x < panel_width; ++x)
      if(pixels[std::size_t(y) * panel_width + x] != white) {
        x_min = std::min(x_min, x), x_max = std::max(x_max, x);
        y_min = std::min(y_min, y), y_max = std::max(y_max, y);
      }
  if(x_max < 0) return {0, 0};
  return {double(x_max - x_min + 1) / panel_width, double(y_max - y_min + 1) / mesh_height};
}

// The mean column of the mesh's pixels, as a share of the panel's width.
double centroid_x(const std::vector<unsigned>& pixels)
{
  double sum = 0, count = 0;
  for(std::size_t i = 0; i < pixels.size(); ++i)
    if(pixels[i] != white) sum += double(i % panel_width), ++count;
  return count > 0 ? sum / count / panel_width : -1;
}

} // namespace

BOOST_AUTO_TEST_CASE(contact_sheet_of_a_strip_morph)
{
  const Workspace w;
  const std::string png = w.file("strip.png");
  // The generators' meshes are z-up (the strip's width along z would be seen edge-on with y up).
  BOOST_REQUIRE(w.run(w.pair("strip") + " -n 11 -f none -q --up z --preview " + png) == 0);
  const Image image(png);
  // 6 panels (the default) in rows of at most 4, as even as possible: 3 x 2.
  BOOST_TEST(image.width == 3 * panel_width);
  BOOST_TEST(image.height == 2 * panel_height);

  std::set<unsigned> colors;
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x) colors.insert(image.pixel(x, y));
  BOOST_TEST(colors.size() > 100u, "only " << colors.size() << " distinct colors: not shaded");

  double widest = 0, tallest = 0;
  for(int k = 0; k < 6; ++k) {
    const std::vector<unsigned> area = mesh_area(image, k);
    const double share = covered_share(area);
    BOOST_TEST((share > 0.05 && share < 0.8), "panel " << k << " covers " << share);
    BOOST_TEST(has_blank_border(area), "panel " << k << " is clipped");
    std::set<unsigned> shades(area.begin(), area.end());
    BOOST_TEST(shades.size() > 20u, "panel " << k << " has " << shades.size() << " colors");
    widest = std::max(widest, extent(area).first);
    tallest = std::max(tallest, extent(area).second);
    // The label is drawn: dark pixels in the band.
    const std::vector<unsigned> band = label_band(image, k);
    BOOST_TEST(std::count_if(band.begin(), band.end(), [](unsigned p) { return (p & 0xff) < 0x80; }) > 20,
               "panel " << k << " has no label");
  }
  // One camera fitted to all frames: the widest frame nearly fills the panel's width or height.
  BOOST_TEST(std::max(widest, tallest) > 0.8, "the mesh spans only " << widest << " x " << tallest);

  // The pose changes from the first to the last panel, the labels too.
  BOOST_TEST(differing_share(mesh_area(image, 0), mesh_area(image, 5)) > 0.05);
  BOOST_TEST(label_band(image, 0) != label_band(image, 5));
}

BOOST_AUTO_TEST_CASE(a_pair_that_does_not_move_gives_identical_panels)
{
  const Workspace w;
  for(const std::string name : {"still", "still_plate"}) {
    const std::string png = w.file(name + ".png");
    BOOST_REQUIRE(w.run(w.pair(name) + " -n 5 --preview-frames 5 -f none -q --preview " + png) == 0);
    const Image image(png);
    BOOST_TEST(image.width == 3 * panel_width, name);  // 5 panels: 3 + 2
    BOOST_TEST(image.height == 2 * panel_height, name);
    const std::vector<unsigned> first = mesh_area(image, 0);
    BOOST_TEST(covered_share(first) > 0.05, name);
    for(int k = 1; k < 5; ++k)
      BOOST_TEST(differing_share(first, mesh_area(image, k)) == 0.0, name << " panel " << k);
    BOOST_TEST(covered_share(mesh_area(image, 5)) == 0.0, name << ": the sixth cell is empty");
  }
}

BOOST_AUTO_TEST_CASE(first_and_last_frames_under_one_camera)
{
  // The morph backward shows the same two end poses in the other order, framed by the same camera.
  const Workspace w;
  BOOST_REQUIRE(w.run(w.pair("plate") + " -n 9 --preview-frames 2 -f none -q --preview " + w.file("forward.png")) == 0);
  BOOST_REQUIRE(w.run(w.file("plate_target.off") + " " + w.file("plate_source.off") +
                      " -n 9 --preview-frames 2 -f none -q --preview " + w.file("backward.png")) == 0);
  const Image forward(w.file("forward.png")), backward(w.file("backward.png"));
  BOOST_TEST(forward.width == 2 * panel_width);
  BOOST_TEST(forward.height == panel_height);
  BOOST_TEST(differing_share(mesh_area(forward, 0), mesh_area(forward, 1)) > 0.05);
  // Up to a few pixels along edges, where the two morphs' end poses differ by rounding.
  BOOST_TEST(differing_share(mesh_area(forward, 0), mesh_area(backward, 1)) < 0.002);
  BOOST_TEST(differing_share(mesh_area(forward, 1), mesh_area(backward, 0)) < 0.002);
}

BOOST_AUTO_TEST_CASE(one_camera_for_every_panel)
{
  // A strip translated far along x: one camera sees it move from the left of the panel to the right, at one size.
  const Workspace w;
  BOOST_REQUIRE(w.run(w.pair("moved") + " -n 11 -f none -q --preview " + w.file("moved.png")) == 0);
  const Image image(w.file("moved.png"));
  const std::vector<unsigned> first = mesh_area(image, 0), last = mesh_area(image, 5);
  BOOST_TEST(centroid_x(first) < 0.3);
  BOOST_TEST(centroid_x(last) > 0.7);
  for(int k = 1; k < 6; ++k)
    BOOST_TEST(centroid_x(mesh_area(image, k)) > centroid_x(mesh_area(image, k - 1)), "panel " << k);
  BOOST_TEST(std::abs(covered_share(first) - covered_share(last)) < 0.02 * covered_share(first));
}

// The mesh's pixels, as width and height in pixels.
std::pair<double, double> extent_in_pixels(const std::vector<unsigned>& pixels)
{
  const auto share = extent(pixels);
  return {share.first * panel_width, share.second * mesh_height};
}

BOOST_AUTO_TEST_CASE(the_up_axis_is_drawn_upward)
{
  const Workspace w;
  const std::string pair = w.pair("tall") + " -n 3 --preview-frames 2 -f none -q --preview ";
  // y up by default (OBJ, glTF): the plate along y stands upright and fills the panel's height.
  BOOST_REQUIRE(w.run(pair + w.file("default.png")) == 0);
  BOOST_REQUIRE(w.run(pair + w.file("y.png") + " --up y") == 0);
  BOOST_REQUIRE(w.run(pair + w.file("z.png") + " --up z") == 0);
  BOOST_REQUIRE(w.run(pair + w.file("minus_y.png") + " --up -y") == 0);
  const Image standing(w.file("default.png")), y(w.file("y.png")), lying(w.file("z.png")), down(w.file("minus_y.png"));
  for(int k = 0; k < 2; ++k) {
    const auto upright = extent_in_pixels(mesh_area(standing, k));
    BOOST_TEST(upright.second > 2 * upright.first, "panel " << k << ": " << upright.first << " x " << upright.second);
    BOOST_TEST(extent(mesh_area(standing, k)).second > 0.8);  // framed: the tall model fills the height
    BOOST_TEST(has_blank_border(mesh_area(standing, k)));
    BOOST_TEST(differing_share(mesh_area(standing, k), mesh_area(y, k)) == 0.0);
    // z up, the view before --up: the plate lies on the ground, seen from above, wider than tall.
    const auto flat = extent_in_pixels(mesh_area(lying, k));
    BOOST_TEST(flat.first > flat.second, "panel " << k << ": " << flat.first << " x " << flat.second);
    // -y: upright again, another picture (upside down).
    const auto hanging = extent_in_pixels(mesh_area(down, k));
    BOOST_TEST(hanging.second > 2 * hanging.first);
    BOOST_TEST(differing_share(mesh_area(standing, k), mesh_area(down, k)) > 0.05);
  }
}

BOOST_AUTO_TEST_CASE(panel_count_and_layout)
{
  const Workspace w;
  const std::string pair = w.pair("plate") + " -q --preview " + w.file("sheet.png");
  BOOST_REQUIRE(w.run(pair + " -n 21 --preview-frames 8 -o " + w.file("frames")) == 0);
  const Image eight(w.file("sheet.png"));
  BOOST_TEST(eight.width == 4 * panel_width);
  BOOST_TEST(eight.height == 2 * panel_height);
  // The frames are still written, and the preview does not land among them.
  BOOST_TEST(fs::exists(w.file("frames/frame_0020.off")));
  BOOST_TEST(w.count_files_containing(".png") == 1u);
  // Fewer frames than panels asked for: one panel per frame.
  BOOST_REQUIRE(w.run(pair + " --times 0,0.5,1 -f none") == 0);
  const Image three(w.file("sheet.png"));
  BOOST_TEST(three.width == 3 * panel_width);
  BOOST_TEST(three.height == panel_height);
  BOOST_TEST(w.count_files_containing("partial") == 0u);
}

BOOST_AUTO_TEST_CASE(unwritable_preview_exits_with_1_and_leaves_no_file)
{
  const Workspace w;
  std::string errors;
  const std::string missing = w.file("no_such_folder/sheet.png");
  BOOST_TEST(w.run(w.pair("strip") + " -f none -q --preview " + missing, &errors) == 1);
  BOOST_TEST(errors.find("error: ") == 0u, errors);
  BOOST_TEST(errors.find("preview") != std::string::npos, errors);
  BOOST_TEST(std::count(errors.begin(), errors.end(), '\n') == 1, errors);
  BOOST_TEST(errors.find("is not an existing folder") != std::string::npos, errors);  // refused before any work
  BOOST_TEST(!fs::exists(missing));

  // A folder in the way of the image: refused, and the temporary image removed.
  fs::create_directories(w.file("folder.png"));
  BOOST_TEST(w.run(w.pair("strip") + " -f none -q --preview " + w.file("folder.png"), &errors) == 1);
  BOOST_TEST(errors.find("error: ") == 0u, errors);
  BOOST_TEST(errors.find("folder.png") != std::string::npos, errors);
  BOOST_TEST(fs::is_directory(w.file("folder.png")));
  BOOST_TEST(w.count_files_containing("partial") == 0u);
}

BOOST_AUTO_TEST_CASE(a_preview_that_would_overwrite_an_input_is_refused)
{
  const Workspace w;
  for(const std::string input : {"strip_source.off", "strip_target.off"}) {
    const std::string before = Workspace::read(w.file(input));
    std::string errors;
    BOOST_TEST(w.run(w.pair("strip") + " -o " + w.file("out") + " --preview " + w.file(input), &errors) == 1);
    BOOST_TEST(errors.find("error: ") == 0u, errors);
    BOOST_TEST(errors.find("overwrite") != std::string::npos, errors);
    BOOST_TEST(Workspace::read(w.file(input)) == before);
    BOOST_TEST(!fs::exists(w.file("out")), "refused before any frame is written");
  }
}

BOOST_AUTO_TEST_CASE(preview_usage_errors_exit_with_2)
{
  const Workspace w;
  const std::string pair = w.pair("strip") + " -f none ";
  std::string errors;
  for(const std::string bad : {"--preview", "--preview-frames 4", "--preview x.png --preview-frames 1",
                               "--preview x.png --preview-frames 65", "--preview x.png --preview-frames 2.5",
                               "--up z", "--preview x.png --up w", "--preview x.png --up --z", "--preview x.png --up xy"}) {
    BOOST_TEST(w.run(pair + bad, &errors) == 2, bad);
    BOOST_TEST(errors.find("error: ") == 0u, bad << ": " << errors);
  }
  BOOST_TEST(w.run("--help") == 0);
  BOOST_TEST(Workspace::read(w.file("stdout.txt")).find("--preview") != std::string::npos);
}
