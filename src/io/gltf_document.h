// Internal to src/io: a .gltf/.glb file read into a tinygltf::Model, safely (glTF 2.0 §4.4 GLB layout),
// and the checked reads of its accessors (§3.6.2). Everything here throws wrinkle::Error naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/tinygltf_config.h"

#include "io/gltf_loader.h"

namespace wrinkle::io::gltf {

// The file a model came from and the limits it is held to: every failure names the file.
struct Source {
    std::filesystem::path path;
    GltfLimits limits;

    [[noreturn]] void fail(const std::string& reason) const;
};

// Reads the file (either container, told apart by its first bytes), with our file-system callbacks (size
// limits, regular files only, no look-ups outside the file's folder), a pre-flight check of the indices
// tinygltf would follow blindly, and an image hook that keeps each image's encoded bytes in
// tinygltf::Image::image (bits = 0): pixels are decoded later, and only for the textures that are drawn.
tinygltf::Model readDocument(const Source& source, std::vector<std::string>& warnings);

// Decodes an image kept encoded by readDocument into RGBA8 (OpenImageIO, from memory, limits checked
// from the header before the pixels are allocated).
Image8 decodeImage(const Source& source, const tinygltf::Model& model, int imageIndex);

// An accessor's elements, checked against its buffer view and buffer, stride removed, sparse values applied.
struct AccessorData {
    int componentType = 0;  // TINYGLTF_COMPONENT_TYPE_*
    int components = 0;     // 1 (SCALAR) .. 16 (MAT4)
    bool normalized = false;
    std::size_t count = 0;
    std::vector<std::uint8_t> bytes; // count * components * componentSize, tightly packed

    std::size_t elementSize() const;
};

std::size_t componentSize(int componentType); // 0 for an unknown type

// `what` names the accessor's use in messages, e.g. "POSITION of mesh 0 primitive 1".
AccessorData readAccessor(const Source& source, const tinygltf::Model& model, int accessor,
                          const std::string& what);

// As floats (normalised integers mapped as §3.11 says; plain integers as their value). Throws when a
// float is NaN or infinite.
std::vector<float> accessorFloats(const Source& source, const AccessorData& data, const std::string& what);

// As vertex indices: u8/u16/u32 scalars only; each below `vertexCount` and not the primitive-restart value.
std::vector<std::uint32_t> accessorIndices(const Source& source, const AccessorData& data,
                                           std::size_t vertexCount, const std::string& what);

} // namespace wrinkle::io::gltf
