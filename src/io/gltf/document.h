// Internal to src/io: a .gltf/.glb file read into a tinygltf::Model, safely (glTF 2.0 §4.4 GLB layout),
// and the checked reads of its accessors (§3.6.2). Everything here throws wrinkle::Error naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/gltf/tinygltf_config.h"

#include "io/gltf/loader.h"

namespace wrinkle::io::gltf {

// The file a model came from and the limits it is held to: every failure names the file.
struct Source {
    std::filesystem::path path;
    GltfLimits limits;
    // Buffers readDocument could not load (no uri in a .gltf, a remote uri, a missing file, ...) and why:
    // a file is refused for them only when something drawn reads them.
    std::map<int, std::string> unavailableBuffers;

    [[noreturn]] void fail(const std::string& reason) const;
    // A fail() message without its "<path>: ", for a warning (warnings are printed after the file's name).
    std::string reasonOf(const std::exception& failure) const;
};

// Reads the file (either container, told apart by its first bytes), with our file-system callbacks (size
// limits, regular files only, no look-ups outside the file's folder), a pre-flight check of the indices
// tinygltf would follow blindly, and an image hook that keeps each image's encoded bytes in
// tinygltf::Image::image (bits = 0): pixels are decoded later, and only for the textures that are drawn.
// A GLB's chunk layout is checked first (§4.4.3); buffers tinygltf would fail on eagerly but that may be
// unused are swapped for empty placeholders and listed in source.unavailableBuffers.
tinygltf::Model readDocument(Source& source, std::vector<std::string>& warnings);

// gltf/container.cpp: what readDocument checks and repairs before tinygltf parses.
using Json = nlohmann::json;
struct GlbLayout {
    std::size_t binOffset = 0, binLength = 0; // the BIN chunk's data, binOffset 0 when there is none
    bool unknownChunks = false;               // chunks of other types (ignored, as §4.4.3.2 says)
    bool trailingBytes = false;               // bytes after the header's length (ignored)
};
// The JSON chunk of a GLB whose chunk layout is sound (§4.4.3); throws naming what is wrong.
std::string checkedGlbJson(const Source& source, const std::vector<unsigned char>& bytes, GlbLayout& layout);
// The same GLB with `json` as its JSON chunk and only the BIN chunk after it.
std::vector<unsigned char> rebuiltGlb(const std::vector<unsigned char>& bytes, std::string json,
                                      const GlbLayout& layout);
// Swaps buffers tinygltf cannot load (no uri outside a GLB, remote or missing files, data URIs it does not
// decode) for empty ones, recording why in source.unavailableBuffers. Returns whether `root` changed.
bool replaceUnavailableBuffers(Source& source, Json& root, bool binary, bool hasBin,
                               const std::filesystem::path& folder);

// Rewrites every float that holds an integer (1.0) as that integer. Returns whether anything changed.
bool integralNumbersAsIntegers(Json& value);

// Decodes an image kept encoded by readDocument into RGBA8 (gltf/images.cpp: PNG by png_codec.h, JPEG by
// jpeg_codec.h, from memory, limits checked from the header before the pixels are allocated).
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
