// Small glTF 2.0 files written by hand for tests (Khronos glTF 2.0 §3.6 buffers, views and accessors,
// §3.7 meshes and nodes): a JSON document plus one external .bin buffer, built call by call so each test
// states exactly the layout it exercises (index widths, byteStride, normalised integers, modes, nodes).
// Header-only: the io and app suites both use it.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wrinkle::test {

class GltfBuilder {
  public:
    using Json = nlohmann::json;

    GltfBuilder() {
        doc_ = {{"asset", {{"version", "2.0"}, {"generator", "wrinkle tests"}}}};
        for (const char* key : {"bufferViews", "accessors", "meshes", "nodes"}) doc_[key] = Json::array();
    }

    // Appends raw bytes (4-byte aligned, as §3.6.2.4 wants for every component type) as a buffer view.
    int view(const void* data, std::size_t bytes, int byteStride = 0) {
        while (bin_.size() % 4 != 0) bin_.push_back(0);
        Json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
        if (byteStride > 0) v["byteStride"] = byteStride;
        const auto* p = static_cast<const std::uint8_t*>(data);
        bin_.insert(bin_.end(), p, p + bytes);
        return push("bufferViews", v);
    }

    int accessor(int bufferView, int componentType, std::size_t count, const std::string& type,
                 std::size_t byteOffset = 0, bool normalized = false) {
        Json a = {{"bufferView", bufferView}, {"componentType", componentType}, {"count", count}, {"type", type}};
        if (byteOffset != 0) a["byteOffset"] = byteOffset;
        if (normalized) a["normalized"] = true;
        return push("accessors", a);
    }

    // A tightly packed accessor over its own view: `values` holds count * components numbers of type T.
    template <typename T>
    int add(const std::vector<T>& values, int componentType, const std::string& type, bool normalized = false) {
        const std::size_t components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3
                                       : type == "MAT4" ? 16 : type == "MAT3" ? 9 : 4; // VEC4, MAT2
        int v = view(values.data(), values.size() * sizeof(T));
        return accessor(v, componentType, values.size() / components, type, 0, normalized);
    }
    int floats(const std::vector<float>& values, const std::string& type) { return add(values, 5126, type); }

    // One primitive: attributes by name -> accessor, optional indices, mode (4 = TRIANGLES).
    static Json primitive(Json attributes, int indices = -1, int mode = 4) {
        Json p = {{"attributes", std::move(attributes)}, {"mode", mode}};
        if (indices >= 0) p["indices"] = indices;
        return p;
    }
    int mesh(std::vector<Json> primitives) { return push("meshes", Json{{"primitives", primitives}}); }
    int node(Json node) { return push("nodes", std::move(node)); }
    void scene(std::vector<int> roots) {
        doc_["scenes"] = Json::array({Json{{"nodes", roots}}});
        doc_["scene"] = 0;
    }
    Json& doc() { return doc_; }

    // Writes <dir>/<name>.gltf and its buffer <dir>/<name>.bin; returns the .gltf path.
    std::filesystem::path write(const std::filesystem::path& dir, const std::string& name) {
        Json out = doc_;
        out["buffers"] = Json::array({Json{{"uri", name + ".bin"}, {"byteLength", bin_.size()}}});
        for (const char* key : {"bufferViews", "accessors", "meshes", "nodes"})
            if (out[key].empty()) out.erase(key);
        std::ofstream(dir / (name + ".bin"), std::ios::binary)
            .write(reinterpret_cast<const char*>(bin_.data()), std::streamsize(bin_.size()));
        auto path = dir / (name + ".gltf");
        std::ofstream(path) << out.dump(1);
        return path;
    }

  private:
    int push(const char* key, Json value) {
        doc_[key].push_back(std::move(value));
        return int(doc_[key].size() - 1);
    }

    Json doc_;
    std::vector<std::uint8_t> bin_;
};

// A unit quad in the z = 0 plane facing +z, uv (0,0) at its top-left corner as glTF puts it: positions,
// normals and uvs for 4 vertices, two counter-clockwise triangles.
struct QuadData {
    std::vector<float> positions{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    std::vector<float> uvs{0, 1, 1, 1, 1, 0, 0, 0};
    std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
};

} // namespace wrinkle::test
