// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "viewer_page.h"

#include "viewer_assets.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace isometric_morph_tool {
namespace {

// `size` bytes at `data` in base64 (RFC 4648, padded).
std::string base64(const char* data, std::size_t size)
{
  typedef boost::archive::iterators::base64_from_binary<
    boost::archive::iterators::transform_width<const char*, 6, 8> > Base64;
  std::string text(Base64(data), Base64(data + size));
  text.append((3 - size % 3) % 3, '=');
  return text;
}

// The text of morph-data.js, with `glbs`, the .glb bytes of each morph.
std::string data_script(const Viewer_page& page, const std::vector<std::string>& glbs)
{
  nlohmann::ordered_json data = {{"title", page.title}, {"up", page.up}, {"error_scale", error_scale(page)},
                                 {"morphs", nlohmann::ordered_json::array()}};
  for(std::size_t m = 0; m < page.morphs.size(); ++m) {
    const Viewer_morph& morph = page.morphs[m];
    const std::string& glb = glbs[m];
    static_assert(sizeof(float) == 4, "the page reads 32-bit floats");
    data["morphs"].push_back(
      {{"method", morph.method},
       {"vertices", morph.animation.frames.at(0).size() / 3},
       {"faces", morph.animation.triangles.size()},
       {"glb", base64(glb.data(), glb.size())},
       {"error", base64(reinterpret_cast<const char*>(morph.errors.data()), 4 * morph.errors.size())},
       {"frames", nlohmann::ordered_json::parse(frame_records_json(morph.reports, page.with_intersections))}});
  }
  return "// The morphs shown by index.html, written by isometric-morph --viewer.\n"
         "window.ISOMETRIC_MORPH_DATA = " + data.dump() + ";\n";
}

} // namespace

std::vector<std::string> viewer_file_names()
{
  std::vector<std::string> names;
  for(const auto& asset : viewer_assets()) names.push_back(asset.first);
  names.push_back("morph.glb");
  names.push_back("morph-data.js");
  return names;
}

void vertex_errors(const isometric_morph_io::Mesh& mesh, const std::vector<double>& edge_errors, float* row)
{
  std::vector<double> sum(num_vertices(mesh), 0.0);
  std::vector<int> count(num_vertices(mesh), 0);
  std::size_t k = 0;
  for(auto e : edges(mesh)) {
    for(auto v : {source(e, mesh), target(e, mesh)}) {
      sum[v.idx()] += std::abs(edge_errors[k]);
      ++count[v.idx()];
    }
    ++k;
  }
  for(std::size_t v = 0; v < sum.size(); ++v) row[v] = count[v] ? float(sum[v] / count[v]) : 0.0f;
}

double error_scale(const Viewer_page& page)
{
  std::vector<float> all;
  for(const Viewer_morph& morph : page.morphs) all.insert(all.end(), morph.errors.begin(), morph.errors.end());
  if(all.empty()) return 0;
  const std::size_t at = std::min(all.size() - 1, std::size_t(0.99 * double(all.size())));
  std::nth_element(all.begin(), all.begin() + std::ptrdiff_t(at), all.end());
  const double scale = all[at];
  return scale < 1e-9 ? 0.0 : scale;
}

void write_viewer(const Viewer_page& page, const std::filesystem::path& folder, Output_transaction& output)
{
  if(!viewer_is_built())
    throw std::runtime_error("this isometric-morph was built without the viewer's three.js: run "
                             "scripts/install-deps.sh, then build again");
  for(const auto& asset : viewer_assets())
    output.write(folder / asset.first, true, [&](std::ostream& out) {
      return bool(out.write(asset.second.data(), std::streamsize(asset.second.size())));
    });
  std::vector<std::string> glbs;
  for(const Viewer_morph& morph : page.morphs) glbs.push_back(isometric_morph_io::glb_bytes(morph.animation));
  const std::string& glb = glbs.at(0);
  output.write(folder / "morph.glb", true,
               [&](std::ostream& out) { return bool(out.write(glb.data(), std::streamsize(glb.size()))); });
  const std::string script = data_script(page, glbs);
  output.write(folder / "morph-data.js", true,
               [&](std::ostream& out) { return bool(out.write(script.data(), std::streamsize(script.size()))); });
}

} // namespace isometric_morph_tool
