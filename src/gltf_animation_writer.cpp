// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The glTF writer of the tool. Debian ships tinygltf as a shared library (libtinygltf), so no
// TINYGLTF_IMPLEMENTATION here: its JSON and image code lives in the library.

#include "gltf_animation_writer.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace isometric_morph_io {
namespace {

namespace fs = std::filesystem;

// Appends `values` to the model's only buffer as a new buffer view; returns the view's index.
// All values are 4 bytes wide, so every view starts aligned as accessors require.
template <class T>
int add_view(tinygltf::Model& model, const std::vector<T>& values, int target)
{
  static_assert(sizeof(T) == 4, "glTF accessors here are 4-byte components");
  std::vector<unsigned char>& data = model.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = values.size() * sizeof(T);
  view.target = target;
  data.resize(data.size() + view.byteLength);
  std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
  model.bufferViews.push_back(view);
  return int(model.bufferViews.size() - 1);
}

// Adds an accessor of `values` (float scalars or VEC3) with their exact min and max per component.
int add_float_accessor(tinygltf::Model& model, const std::vector<float>& values, int type, int target)
{
  const std::size_t width = type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
  tinygltf::Accessor accessor;
  accessor.bufferView = add_view(model, values, target);
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.type = type;
  accessor.count = values.size() / width;
  accessor.minValues.assign(width, std::numeric_limits<double>::infinity());
  accessor.maxValues.assign(width, -std::numeric_limits<double>::infinity());
  for(std::size_t i = 0; i < values.size(); ++i) {
    accessor.minValues[i % width] = std::min(accessor.minValues[i % width], double(values[i]));
    accessor.maxValues[i % width] = std::max(accessor.maxValues[i % width], double(values[i]));
  }
  model.accessors.push_back(accessor);
  return int(model.accessors.size() - 1);
}

tinygltf::Model make_model(const Gltf_animation& animation)
{
  const std::vector<std::vector<float> >& frames = animation.frames;
  if(frames.empty() || animation.triangles.empty())
    throw std::runtime_error("a glTF animation needs at least one frame and one face");
  const std::size_t count = frames.size();

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "isometric-morph";
  model.buffers.resize(1);

  std::vector<std::uint32_t> indices;
  for(const auto& triangle : animation.triangles) indices.insert(indices.end(), triangle.begin(), triangle.end());
  tinygltf::Accessor index_accessor;
  index_accessor.bufferView = add_view(model, indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  index_accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  index_accessor.type = TINYGLTF_TYPE_SCALAR;
  index_accessor.count = indices.size();
  model.accessors.push_back(index_accessor);

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.indices = 0;
  primitive.material = 0;
  primitive.attributes["POSITION"] =
    add_float_accessor(model, frames[0], TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
  std::vector<float> displacement(frames[0].size());
  for(const std::vector<float>& frame : frames) {
    // In double, then rounded once: base + displacement is the frame to float precision.
    for(std::size_t i = 0; i < displacement.size(); ++i) displacement[i] = float(double(frame[i]) - double(frames[0][i]));
    for(std::size_t i = 0; i < displacement.size(); ++i)
      if(!std::isfinite(frame[i]) || !std::isfinite(displacement[i]))
        throw std::runtime_error("a coordinate of frame " + std::to_string(&frame - frames.data()) +
                                 " or its displacement from frame 0 is not finite as a 32-bit float");
    primitive.targets.push_back(
      {{"POSITION", add_float_accessor(model, displacement, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER)}});
  }
  tinygltf::Mesh mesh;
  mesh.name = "morph";
  mesh.primitives.push_back(primitive);
  mesh.weights.assign(count, 0.0);  // at rest the mesh shows frame 0
  model.meshes.push_back(mesh);

  tinygltf::Material material;
  material.name = "surface";
  material.doubleSided = true;
  material.pbrMetallicRoughness.baseColorFactor = {0.8, 0.8, 0.8, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0;  // glTF's default of 1 looks black without an environment map
  material.pbrMetallicRoughness.roughnessFactor = 0.6;
  model.materials.push_back(material);

  tinygltf::Node node;
  node.mesh = 0;
  node.name = "morph";
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  // Key frame k at k * duration / (N - 1) with the one-hot weights of frame k.
  std::vector<float> times(count), weights(count * count, 0.0f);
  for(std::size_t k = 0; k < count; ++k) {
    times[k] = count > 1 ? float(animation.duration * double(k) / double(count - 1)) : 0.0f;
    weights[k * count + k] = 1.0f;
    if(!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1])))
      throw std::runtime_error("the key times of the animation are not finite and increasing as 32-bit floats: "
                               "give another --duration");
  }
  tinygltf::AnimationSampler sampler;
  sampler.input = add_float_accessor(model, times, TINYGLTF_TYPE_SCALAR, 0);
  sampler.output = add_float_accessor(model, weights, TINYGLTF_TYPE_SCALAR, 0);
  sampler.interpolation = "LINEAR";
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  tinygltf::Animation morph;
  morph.name = "morph";
  morph.samplers.push_back(sampler);
  morph.channels.push_back(channel);
  model.animations.push_back(morph);
  return model;
}

} // namespace

void write_gltf_animation(const Gltf_animation& animation, const fs::path& file, bool binary,
                          isometric_morph_tool::Output_transaction& output)
{
  tinygltf::Model model = make_model(animation);
  tinygltf::TinyGLTF writer;
  if(binary) {
    output.write(file, true, [&](std::ostream& out) { return writer.WriteGltfSceneToStream(&model, out, false, true); });
    return;
  }
  // tinygltf writes the .bin itself, beside the .gltf (both in the staging folder), and does not check its
  // buffer stream: the size of the .bin tells whether it was written whole.
  const fs::path bin_file = file.parent_path() / (file.stem().string() + ".bin");
  model.buffers[0].uri = bin_file.filename().string();
  const bool written = writer.WriteGltfSceneToFile(&model, output.staged(file).string(), false, false, true, false);
  std::error_code error;
  output.check_written(bin_file, written && fs::file_size(output.staged(bin_file), error) == model.buffers[0].data.size() && !error);
  output.check_written(file, written);
}

} // namespace isometric_morph_io
