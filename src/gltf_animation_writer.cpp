// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The glTF writer of the tool. The JSON is made with nlohmann-json; the binary buffer is streamed to the file
// from the frames as they are, so that writing adds one frame's displacements to the memory of the frames (a
// model of a glTF library would hold the whole buffer again, and its writer another copy).

#include "gltf_animation_writer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace isometric_morph_io {
namespace {

namespace fs = std::filesystem;
typedef nlohmann::ordered_json Json;

// The glTF codes used here (glTF 2.0 specification, section 5).
constexpr int element_array_buffer = 34963, array_buffer = 34962;
constexpr int unsigned_int_component = 5125, float_component = 5126;
constexpr int triangles_mode = 4;

// glTF's binary data is little-endian: values are written as they are on a little-endian machine and byte
// swapped on a big-endian one.
template <class T>
bool write_values(std::ostream& out, const T* values, std::size_t count)
{
  static_assert(sizeof(T) == 4, "glTF accessors here are 4-byte components");
  const std::uint32_t one = 1;
  bool little_endian = false;
  std::memcpy(&little_endian, &one, 1);
  if(little_endian) return bool(out.write(reinterpret_cast<const char*>(values), std::streamsize(count * 4)));
  for(std::size_t i = 0; i < count; ++i) {
    char bytes[4];
    std::memcpy(bytes, values + i, 4);
    std::reverse(bytes, bytes + 4);
    if(!out.write(bytes, 4)) return false;
  }
  return true;
}

// Displacement k: frame k - frame 0 in double, rounded once, so that base + displacement is frame k to float
// precision. Throws if a coordinate or a displacement is not finite as a float.
void displacement(const Gltf_animation& animation, std::size_t k, std::vector<float>& out)
{
  const std::vector<float>& base = animation.frames[0];
  const std::vector<float>& frame = animation.frames[k];
  out.resize(base.size());
  for(std::size_t i = 0; i < base.size(); ++i) {
    out[i] = float(double(frame[i]) - double(base[i]));
    if(!std::isfinite(frame[i]) || !std::isfinite(out[i]))
      throw std::runtime_error("a coordinate of frame " + std::to_string(k) +
                               " or its displacement from frame 0 is not finite as a 32-bit float");
  }
}

// The asset's JSON and the layout of its one buffer, which write_buffer() streams in the same order: indices,
// frame 0's positions, one displacement per frame, the key times, the one-hot weights.
class Asset
{
public:
  explicit Asset(const Gltf_animation& animation) : m_animation(animation)
  {
    const std::size_t count = animation.frames.size();
    if(count == 0 || animation.triangles.empty())
      throw std::runtime_error("a glTF animation needs at least one frame and one face");
    m_times.resize(count);
    for(std::size_t k = 0; k < count; ++k) {
      m_times[k] = count > 1 ? float(animation.duration * double(k) / double(count - 1)) : 0.0f;
      if(!std::isfinite(m_times[k]) || (k > 0 && !(m_times[k] > m_times[k - 1])))
        throw std::runtime_error("the key times of the animation are not finite and increasing as 32-bit floats: "
                                 "give another --duration");
    }
    // Single-element arrays are spelled out: a braced list of one value could be that value.
    m_json["asset"] = {{"version", "2.0"}, {"generator", "isometric-morph"}};
    m_json["scene"] = 0;
    m_json["scenes"] = Json::array({Json::object({{"nodes", Json::array({0})}})});
    m_json["nodes"] = Json::array({Json::object({{"mesh", 0}, {"name", "morph"}})});
    m_json["bufferViews"] = Json::array();
    m_json["accessors"] = Json::array();
    const std::size_t index_count = 3 * animation.triangles.size();
    add_accessor(index_count, "SCALAR", unsigned_int_component, element_array_buffer, nullptr);
    const std::vector<float>& base = animation.frames[0];
    Json primitive = Json::object();
    primitive["attributes"] = Json::object(
      {{"POSITION", add_accessor(base.size() / 3, "VEC3", float_component, array_buffer, &base)}});
    primitive["indices"] = 0;
    primitive["material"] = 0;
    primitive["mode"] = triangles_mode;
    primitive["targets"] = Json::array();
    std::vector<float> moved;
    for(std::size_t k = 0; k < count; ++k) {
      displacement(animation, k, moved);
      primitive["targets"].push_back(
        Json::object({{"POSITION", add_accessor(moved.size() / 3, "VEC3", float_component, array_buffer, &moved)}}));
    }
    m_json["meshes"] = Json::array({Json::object({{"name", "morph"},
                                                  {"primitives", Json::array({primitive})},
                                                  {"weights", std::vector<double>(count, 0.0)}})});
    // At rest the mesh shows frame 0; a material that looks right without an environment map, double-sided
    // since morphed meshes are often open.
    m_json["materials"] = Json::array({Json::object(
      {{"name", "surface"},
       {"doubleSided", true},
       {"pbrMetallicRoughness", Json::object({{"baseColorFactor", Json::array({0.8, 0.8, 0.8, 1.0})},
                                              {"metallicFactor", 0},
                                              {"roughnessFactor", 0.6}})}})});
    const int input = add_accessor(count, "SCALAR", float_component, 0, &m_times);
    std::vector<float> weights(count * count, 0.0f);  // key frame k has the one-hot weights of frame k
    for(std::size_t k = 0; k < count; ++k) weights[k * count + k] = 1.0f;
    const int output = add_accessor(count * count, "SCALAR", float_component, 0, &weights);
    const Json sampler = Json::object({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
    const Json channel =
      Json::object({{"sampler", 0}, {"target", Json::object({{"node", 0}, {"path", "weights"}})}});
    m_json["animations"] = Json::array({Json::object(
      {{"name", "morph"}, {"samplers", Json::array({sampler})}, {"channels", Json::array({channel})}})});
  }

  std::size_t buffer_length() const { return m_length; }

  // The JSON, with the buffer in the file `bin_uri`, indented for a reader, or compact with the buffer in the
  // GLB's binary chunk when `bin_uri` is empty.
  std::string json(const std::string& bin_uri) const
  {
    Json json = m_json;
    json["buffers"] = Json::array({Json::object({{"byteLength", m_length}})});
    if(!bin_uri.empty()) json["buffers"][0]["uri"] = bin_uri;
    return bin_uri.empty() ? json.dump() : json.dump(2) + "\n";
  }

  bool write_buffer(std::ostream& out) const
  {
    std::vector<std::uint32_t> indices;
    for(const auto& triangle : m_animation.triangles) indices.insert(indices.end(), triangle.begin(), triangle.end());
    if(!write_values(out, indices.data(), indices.size())) return false;
    const std::vector<float>& base = m_animation.frames[0];
    if(!write_values(out, base.data(), base.size())) return false;
    std::vector<float> moved;
    for(std::size_t k = 0; k < m_animation.frames.size(); ++k) {
      displacement(m_animation, k, moved);
      if(!write_values(out, moved.data(), moved.size())) return false;
    }
    if(!write_values(out, m_times.data(), m_times.size())) return false;
    const std::size_t count = m_animation.frames.size();
    std::vector<float> row(count);
    for(std::size_t k = 0; k < count; ++k) {
      std::fill(row.begin(), row.end(), 0.0f);
      row[k] = 1.0f;
      if(!write_values(out, row.data(), count)) return false;
    }
    return true;
  }

private:
  // A buffer view of `count` elements of `type` at the end of the buffer, and its accessor, with the exact min
  // and max per component of `values` when given (floats); returns the accessor's index.
  int add_accessor(std::size_t count, const std::string& type, int component, int target,
                   const std::vector<float>* values)
  {
    const std::size_t width = type == "VEC3" ? 3 : 1;
    Json view = Json::object({{"buffer", 0}, {"byteLength", 4 * width * count}});
    if(m_length > 0) view["byteOffset"] = m_length;  // 0 is the default
    if(target != 0) view["target"] = target;
    m_json["bufferViews"].push_back(view);
    m_length += 4 * width * count;
    Json accessor = Json::object({{"bufferView", m_json["bufferViews"].size() - 1},
                                  {"componentType", component},
                                  {"count", count},
                                  {"type", type}});
    if(values) {
      std::vector<double> low(width, std::numeric_limits<double>::infinity()), high(width, -low[0]);
      for(std::size_t i = 0; i < values->size(); ++i) {
        low[i % width] = std::min(low[i % width], double((*values)[i]));
        high[i % width] = std::max(high[i % width], double((*values)[i]));
      }
      accessor["min"] = low;
      accessor["max"] = high;
    }
    m_json["accessors"].push_back(accessor);
    return int(m_json["accessors"].size() - 1);
  }

  const Gltf_animation& m_animation;
  std::vector<float> m_times;
  Json m_json;
  std::size_t m_length = 0;  // of the buffer, in bytes; every view is a multiple of 4 long, so aligned
};

// A GLB chunk header: its length and type, little-endian.
bool write_chunk_header(std::ostream& out, std::uint32_t length, std::uint32_t type)
{
  const std::uint32_t header[2] = {length, type};
  return write_values(out, header, 2);
}

// GLB (glTF 2.0 specification, section 4.4): a 12-byte header, the JSON chunk padded with spaces to 4 bytes,
// the binary chunk (already a multiple of 4 long).
bool write_glb(const Asset& asset, std::ostream& out)
{
  std::string json = asset.json("");
  json.append((4 - json.size() % 4) % 4, ' ');
  const std::size_t total = 12 + 8 + json.size() + 8 + asset.buffer_length();
  if(total > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("the glTF asset would be " + std::to_string(total) + " bytes, more than GLB's limit of "
                             "4 GiB: write fewer frames or use -f gltf");
  const std::uint32_t header[3] = {0x46546C67u, 2, std::uint32_t(total)};  // "glTF", version 2
  return write_values(out, header, 3) && write_chunk_header(out, std::uint32_t(json.size()), 0x4E4F534Au) &&
         bool(out.write(json.data(), std::streamsize(json.size()))) &&
         write_chunk_header(out, std::uint32_t(asset.buffer_length()), 0x004E4942u) && asset.write_buffer(out);
}

} // namespace

void write_gltf_animation(const Gltf_animation& animation, const fs::path& file, bool binary,
                          isometric_morph_tool::Output_transaction& output)
{
  const Asset asset(animation);
  if(!binary) {
    const fs::path bin_file = file.parent_path() / (file.stem().string() + ".bin");
    output.write(bin_file, true, [&](std::ostream& out) { return asset.write_buffer(out); });
    const std::string json = asset.json(bin_file.filename().string());
    output.write(file, false, [&](std::ostream& out) { return bool(out << json); });
    return;
  }
  output.write(file, true, [&](std::ostream& out) { return write_glb(asset, out); });
}

std::string glb_bytes(const Gltf_animation& animation)
{
  std::ostringstream out;
  if(!write_glb(Asset(animation), out)) throw std::runtime_error("cannot make the glTF asset in memory");
  return std::move(out).str();
}

} // namespace isometric_morph_io
