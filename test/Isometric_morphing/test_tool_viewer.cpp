// The tool's viewer page (--viewer, --compare): the folder it writes and its refusals, and the page itself in
// Debian's headless Chromium (those cases skip visibly where it is absent): it loads from file:// with no request
// leaving the folder and no console message, draws the model, draws the asset's frame at each frame, colours the
// vertices by their edge-length error, and shows two morphs side by side.
#define BOOST_TEST_MODULE tool_viewer
#include <boost/test/unit_test.hpp>

#include "tool_workspace.h"

#include <nlohmann/json.hpp>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <vector>

using namespace test;

namespace {

// The background of the page without its overlays (ui=0).
const unsigned background = 0xa3a8ae;

struct Workspace : Tool_workspace
{
  Workspace() : Tool_workspace("viewer_test")
  {
    write_pair(IM::sine_strip(8), "strip");  // a triangulated polygon: its morph is exact, every error 0
    // A folded plate stretched and bulged in its target: no isometric morph, errors everywhere
    IM::Pose_pair plate = IM::folded_plate(8, 4, {3, 5}, {0.4, -0.8}, {1.6, 0.5});
    for(auto& p : plate.target) {
      p[1] *= 1.2;
      p[2] += 0.3 * std::sin(1.1 * p[0]);
    }
    write_pair(plate, "plate");
  }

  // The tool on `arguments` must fail with `code`, and one error line (two for usage errors, with the hint)
  // that contains `part`.
  void expect_refusal(const std::string& arguments, int code, const std::string& part) const
  {
    std::string errors;
    BOOST_TEST(run(arguments, errors) == code, arguments << ": " << errors);
    BOOST_TEST(errors.rfind("error: ", 0) == 0u, arguments << ": " << errors);
    BOOST_TEST(std::count(errors.begin(), errors.end(), '\n') == (code == 2 ? 2 : 1), arguments << ": " << errors);
    BOOST_TEST(errors.find(part) != std::string::npos, arguments << ": '" << errors << "' lacks '" << part << "'");
  }
};

// The JSON object of the page's morph-data.js.
nlohmann::json page_data(const std::string& folder)
{
  const std::string script = Tool_workspace::read(folder + "/morph-data.js");
  const std::size_t begin = script.find('{'), end = script.rfind('}');
  BOOST_REQUIRE(begin != std::string::npos && end != std::string::npos);
  return nlohmann::json::parse(script.substr(begin, end - begin + 1));
}

bool have_chromium()
{
  if(std::system("command -v chromium > /dev/null 2>&1") == 0) return true;
  say_skipped("Debian's chromium is missing: the page is not loaded (scripts/install-deps.sh installs it)");
  return false;
}

// An RGB screenshot read back with stb_image.
struct Image
{
  int width = 0, height = 0;
  std::vector<unsigned> pixels;  // 0xRRGGBB, row by row

  explicit Image(const std::string& file)
  {
    int channels = 0;
    unsigned char* data = stbi_load(file.c_str(), &width, &height, &channels, 3);
    BOOST_REQUIRE_MESSAGE(data, "cannot read " << file << ": " << stbi_failure_reason());
    for(std::size_t i = 0; i < std::size_t(width) * std::size_t(height); ++i)
      pixels.push_back(unsigned(data[3 * i]) << 16 | unsigned(data[3 * i + 1]) << 8 | data[3 * i + 2]);
    stbi_image_free(data);
  }

  // The colours of the pixels that are not the background, in columns [x0, x1).
  std::multiset<unsigned> model(int x0, int x1) const
  {
    std::multiset<unsigned> colours;
    for(int y = 0; y < height; ++y)
      for(int x = x0; x < x1; ++x)
        if(pixels[std::size_t(y) * width + x] != background) colours.insert(pixels[std::size_t(y) * width + x]);
    return colours;
  }
};

// One load of the page by headless Chromium, with software WebGL, no network (every host name unresolved),
// its DOM once loaded, a screenshot, its log (console messages and the files it loads) and its net log.
struct Page_load
{
  std::string dom, log;
  nlohmann::json net;
  std::string screenshot;

  Page_load(const Workspace& w, const std::string& folder, const std::string& query, const std::string& name)
  {
    const std::string profile = w.file(name + "-profile"), shot = w.file(name + ".png");
    const std::string url = "file://" + fs::absolute(folder).string() + "/index.html?" + query;
    const std::string command =
      "chromium --headless=new --no-sandbox --user-data-dir=" + profile +
      " --use-angle=swiftshader --enable-unsafe-swiftshader --disable-background-networking"
      " --disable-component-update --disable-sync --disable-extensions --no-first-run --no-default-browser-check"
      " --host-resolver-rules='MAP * ~NOTFOUND' --window-size=900,600 --virtual-time-budget=10000"
      " --enable-logging=stderr --v=1 --log-net-log=" + w.file(name + ".net.json") +
      " --net-log-capture-mode=Everything --screenshot=" + shot + " --dump-dom '" + url + "' > " +
      w.file(name + ".html") + " 2> " + w.file(name + ".log");
    BOOST_REQUIRE_MESSAGE(std::system(command.c_str()) == 0, command);
    dom = Tool_workspace::read(w.file(name + ".html"));
    log = Tool_workspace::read(w.file(name + ".log"));
    net = nlohmann::json::parse(Tool_workspace::read(w.file(name + ".net.json")), nullptr, false);
    screenshot = shot;
    fs::remove_all(profile);
  }

  bool ready() const { return dom.find("[ready]</title>") != std::string::npos; }

  // The console messages in the log (every level is logged as INFO:CONSOLE), empty if none.
  std::string console() const
  {
    const std::size_t at = log.find("INFO:CONSOLE");
    return at == std::string::npos ? std::string() : log.substr(at, 300);
  }

  // The probe of the page (probe=1): the drawn positions and colours of the first view.
  nlohmann::json probe() const
  {
    const std::string open = "<pre id=\"probe\" hidden=\"\">", close = "</pre>";
    const std::size_t begin = dom.find(open);
    BOOST_REQUIRE_MESSAGE(begin != std::string::npos, "the page has no probe");
    const std::size_t end = dom.find(close, begin);
    std::string text = dom.substr(begin + open.size(), end - begin - open.size());
    for(std::size_t at; (at = text.find("&quot;")) != std::string::npos;) text.replace(at, 6, "\"");
    return nlohmann::json::parse(text);
  }
};

// The frame file written by the tool, as doubles in vertex order.
std::vector<double> frame_coordinates(const std::string& file)
{
  Surface_mesh mesh;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(file, mesh));
  std::vector<double> x;
  for(auto v : vertices(mesh))
    for(int c = 0; c < 3; ++c) x.push_back(mesh.point(v)[c]);
  return x;
}

} // namespace

BOOST_AUTO_TEST_CASE(the_viewer_folder_holds_the_page_and_the_asset_of_the_run)
{
  const Workspace w;
  std::string errors;
  BOOST_TEST(w.run(w.pair("plate") + " -q -n 7 -f glb -o " + w.file("asset") + " --viewer " + w.file("page"), errors) == 0,
             errors);
  BOOST_TEST(Tool_workspace::listing(w.file("page")) ==
               (std::vector<std::string>{"OrbitControls.js", "index.html", "morph-data.js", "morph.glb",
                                         "three-LICENSE.txt", "three.min.js", "viewer.js"}),
             boost::test_tools::per_element());
  // The page's asset is the run's glTF asset, byte for byte.
  BOOST_TEST((Tool_workspace::read(w.file("page/morph.glb")) == Tool_workspace::read(w.file("asset/morph.glb"))));
  // Every script of the page is a file of its folder: nothing is loaded from elsewhere.
  const std::string html = Tool_workspace::read(w.file("page/index.html"));
  BOOST_TEST(html.find("http") == std::string::npos);
  for(const char* script : {"three.min.js", "OrbitControls.js", "morph-data.js", "viewer.js"})
    BOOST_TEST(html.find("<script src=\"" + std::string(script) + "\"></script>") != std::string::npos, script);
  const nlohmann::json data = page_data(w.file("page"));
  BOOST_REQUIRE(data["morphs"].size() == 1u);
  BOOST_TEST(data["morphs"][0]["method"] == "refined");
  BOOST_TEST(data["morphs"][0]["frames"].size() == 7u);
  BOOST_TEST(data["morphs"][0]["vertices"] == 45);
  BOOST_TEST(data["error_scale"].get<double>() > 1e-3);  // stretched: errors to colour
  // An exact morph: every error is rounding, the colour map one colour (its scale 0).
  BOOST_TEST(w.run(w.pair("strip") + " -q -n 5 -f none --viewer " + w.file("exact"), errors) == 0, errors);
  BOOST_TEST(page_data(w.file("exact"))["error_scale"].get<double>() == 0.0);
}

BOOST_AUTO_TEST_CASE(viewer_refusals)
{
  const Workspace w;
  const std::string pair = w.pair("strip") + " -q -f none";
  fs::create_directories(w.file("full"));
  w.write("full/notes.txt", "mine");
  w.expect_refusal(pair + " --viewer " + w.file("full"), 1, "is not empty");
  BOOST_TEST(Tool_workspace::read(w.file("full/notes.txt")) == "mine");
  // The folder of an input, with or without --overwrite.
  fs::create_directories(w.file("inputs"));
  fs::copy_file(w.file("strip_source.off"), w.file("inputs/source.off"));
  w.expect_refusal(w.file("inputs/source.off") + " " + w.file("strip_target.off") + " -q -f none --overwrite --viewer " +
                     w.file("inputs"), 1, "holds the input");
  w.expect_refusal(pair + " -f off -o " + w.file("same") + " --viewer " + w.file("same"), 1, "is the output folder");
  w.expect_refusal(pair + " --compare linear", 2, "--compare needs --viewer");
  w.expect_refusal(pair + " -m refined --compare refined --viewer " + w.file("v"), 2, "the morph's own method");
  w.expect_refusal(pair + " --compare nonsense --viewer " + w.file("v"), 2, "unknown method 'nonsense'");
  w.expect_refusal(pair + " -n 1025 --viewer " + w.file("v"), 2, "at most 1024 frames");
  BOOST_TEST(!fs::exists(w.file("v")));
  // An earlier page is replaced with --overwrite.
  std::string errors;
  BOOST_TEST(w.run(pair + " -n 3 --viewer " + w.file("page"), errors) == 0, errors);
  w.expect_refusal(pair + " -n 5 --viewer " + w.file("page"), 1, "give --overwrite");
  BOOST_TEST(w.run(pair + " -n 5 --overwrite --viewer " + w.file("page"), errors) == 0, errors);
  BOOST_TEST(page_data(w.file("page"))["morphs"][0]["frames"].size() == 5u);
}

BOOST_AUTO_TEST_CASE(the_page_loads_offline_and_draws_the_assets_frames)
{
  if(!have_chromium()) return;
  const Workspace w;
  std::string errors;
  BOOST_REQUIRE_MESSAGE(w.run(w.pair("strip") + " -q -n 5 -f off -o " + w.file("frames") + " --viewer " +
                                w.file("page"), errors) == 0, errors);
  const std::string folder_url = "file://" + fs::absolute(w.file("page")).string() + "/";
  std::vector<std::multiset<unsigned> > models;
  for(int k : {0, 4}) {
    const Page_load page(w, w.file("page"), "ui=0&probe=1&frame=" + std::to_string(k), "frame" + std::to_string(k));
    BOOST_TEST(page.ready(), page.dom.substr(0, 400));
    // No console message at all (the viewer's errors and uncaught exceptions would be console messages).
    BOOST_TEST(page.console().empty(), page.console());
    // Every file it loads lies in its folder ...
    std::size_t loads = 0;
    for(std::size_t at = 0; (at = page.log.find("FileURLLoader::Start: ", at)) != std::string::npos; ++loads) {
      at += 22;
      BOOST_TEST(page.log.compare(at, folder_url.size(), folder_url) == 0, page.log.substr(at, 200));
    }
    BOOST_TEST(loads >= 5u);  // the page and its four scripts
    // ... and no request of the page goes to the network (Chromium's own requests have another initiator).
    BOOST_REQUIRE(page.net.is_object());
    for(const nlohmann::json& event : page.net["events"])
      if(event.contains("params") && event["params"].contains("url") && event["params"].contains("initiator"))
        BOOST_TEST(event["params"]["initiator"] != "null", event["params"]["url"]);
    // The drawn positions are the frame's (the asset's floats, against the frame file's doubles).
    const nlohmann::json probe = page.probe();
    BOOST_TEST(probe["frame"]["k"] == k);
    const std::vector<double> expected = frame_coordinates(w.file("frames/frame_000" + std::to_string(k) + ".off"));
    BOOST_REQUIRE(probe["positions"].size() == expected.size());
    for(std::size_t i = 0; i < expected.size(); ++i)
      BOOST_TEST(std::abs(probe["positions"][i].get<double>() - expected[i]) <= 1e-5, "coordinate " << i);
    const Image image(page.screenshot);
    models.push_back(image.model(0, image.width));
    BOOST_TEST(models.back().size() > 1000u);  // the model is drawn
  }
  // The silhouettes differ between the source (y = sin x) and the target (y = -sin x).
  BOOST_TEST(models[0] != models[1]);
}

BOOST_AUTO_TEST_CASE(the_colour_map_is_one_colour_on_an_exact_morph_and_not_on_a_stretched_one)
{
  if(!have_chromium()) return;
  const Workspace w;
  std::string errors;
  for(const char* name : {"strip", "plate"}) {
    BOOST_REQUIRE_MESSAGE(w.run(w.pair(name) + " -q -n 5 -f none --viewer " + w.file(std::string("page_") + name),
                                errors) == 0, errors);
    const Page_load page(w, w.file(std::string("page_") + name), "ui=0&unlit=1&frame=2", name);
    BOOST_TEST(page.ready());
    const Image image(page.screenshot);
    const std::multiset<unsigned> model = image.model(0, image.width);
    const std::set<unsigned> colours(model.begin(), model.end());
    BOOST_TEST(model.size() > 1000u, name);
    if(std::string(name) == "strip") BOOST_TEST(colours.size() == 1u, colours.size() << " colours");
    else BOOST_TEST(colours.size() >= 10u, colours.size() << " colours");
  }
}

BOOST_AUTO_TEST_CASE(two_morphs_side_by_side)
{
  if(!have_chromium()) return;
  const Workspace w;
  std::string errors;
  BOOST_REQUIRE_MESSAGE(w.run(w.pair("plate") + " -q -n 5 -f none --viewer " + w.file("page") + " --compare linear",
                              errors) == 0, errors);
  const nlohmann::json data = page_data(w.file("page"));
  BOOST_REQUIRE(data["morphs"].size() == 2u);
  BOOST_TEST(data["morphs"][1]["method"] == "linear");
  // The linear baseline stretches more than the refined morph: its frames' errors are larger.
  BOOST_TEST(data["morphs"][1]["frames"][2]["rms_rel_length_error"].get<double>() >
             data["morphs"][0]["frames"][2]["rms_rel_length_error"].get<double>());
  const Page_load page(w, w.file("page"), "ui=0&frame=2", "compare");
  BOOST_TEST(page.ready());
  BOOST_TEST(page.console().empty(), page.console());
  const Image image(page.screenshot);
  BOOST_TEST(image.model(0, image.width / 2).size() > 500u);  // a model in each half
  BOOST_TEST(image.model(image.width / 2, image.width).size() > 500u);
}
