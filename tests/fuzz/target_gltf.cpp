// Fuzz target for glTF files (see fuzz_targets.h): io::loadGltf on the bytes as a .gltf or a .glb (the loader
// tells them apart by the first bytes; the name follows them only so messages read naturally), beside a few
// files a model may name by uri (buffer.bin, image.png); then the promises of GltfScene: finite unit normals
// and tangents, indices that name vertices, draws and materials that exist, textures whose pixels fill their
// size. A model that loads is loaded again with every tangent rebuilt (MikkTSpace) and smooth missing normals,
// so the tangent builder meets the hostile geometry too.
#include "fuzz/fuzz_targets.h"

#include <cmath>
#include <cstring>

#include "core/error.h"
#include "io/gltf/loader.h"
#include "io/gltf/writer.h"
#include "io/image_io.h"

namespace wrinkle::fuzz {

namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool unit(glm::vec3 v) { return std::abs(glm::length(v) - 1.0f) < 1e-3f; }

void checkMesh(const Mesh& mesh, const std::string& what) {
    if (mesh.indices.size() % 3 != 0) broken(what + "a mesh whose index count is not a multiple of 3");
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.vertices.size()) broken(what + "an index past the mesh's vertices");
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        if (!finite(v.position) || !finite(v.normal) || !finite(glm::vec3(v.tangent)) || !std::isfinite(v.uv.x) ||
            !std::isfinite(v.uv.y))
            broken(what + "a vertex with a non-finite position, normal, tangent or uv");
        if (!unit(v.normal) || !unit(glm::vec3(v.tangent)) || std::abs(v.tangent.w) != 1.0f)
            broken(what + "vertex " + std::to_string(i) + " of " + std::to_string(mesh.vertices.size()) + ": |normal| " +
                   std::to_string(glm::length(v.normal)) + ", |tangent| " +
                   std::to_string(glm::length(glm::vec3(v.tangent))) + ", w " + std::to_string(v.tangent.w) +
                   " (unit lengths and w = +-1 promised)");
    }
}

void checkTexture(const io::GltfTexture& texture) {
    if (!texture.image) return;
    const Image8& image = *texture.image;
    if (image.width < 1 || image.height < 1 || image.channels != 4 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4u)
        broken("a texture whose pixels do not fill its size as RGBA8");
}

void checkScene(const io::GltfScene& scene, const std::string& loaded) {
    for (const io::GltfPrimitive& p : scene.primitives) {
        const std::string what = "loaded " + loaded + ": mesh " + std::to_string(p.meshIndex) + " primitive " +
                                 std::to_string(p.primitiveIndex) + ": ";
        if (!p.mesh) broken(what + "no mesh");
        checkMesh(*p.mesh, what);
        if (p.mirrorMesh) checkMesh(*p.mirrorMesh, what + "(mirrored) ");
        if (p.material < -1 || p.material >= int(scene.materials.size())) broken("a primitive's material is missing");
    }
    for (const io::GltfDraw& d : scene.draws) {
        if (d.primitive < 0 || std::size_t(d.primitive) >= scene.primitives.size()) broken("a draw of no primitive");
        if (d.mirrored && !scene.primitives[std::size_t(d.primitive)].mirrorMesh) broken("a mirrored draw, no mirror");
        for (int c = 0; c < 4; ++c)
            if (!finite(glm::vec3(d.model[c])) || !std::isfinite(d.model[c].w)) broken("a non-finite model matrix");
    }
    for (const io::GltfMaterial& m : scene.materials) {
        checkTexture(m.baseColor);
        checkTexture(m.normal);
    }
}

// Files beside the model that a fuzzed uri can name.
void writeNeighbours() {
    static bool written = false;
    if (written) return;
    written = true;
    std::uint8_t buffer[256];
    for (int i = 0; i < 256; ++i) buffer[i] = std::uint8_t(i * 37 + 11);
    writeScratch("buffer.bin", buffer, sizeof buffer);
    Image8 image(4, 4, 4, 200);
    io::writeImage(scratchFolder() / "image.png", image);
}

} // namespace

std::string gltfTarget(const std::uint8_t* data, std::size_t size) {
    writeNeighbours();
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::filesystem::path path = writeScratch(binary ? "model.glb" : "model.gltf", data, size);
    io::GltfLoadOptions options;
    options.limits.image = fuzzImageLimits();
    options.limits.maxTotalTexturePixels = 1 << 20;
    try {
        checkScene(io::loadGltf(path, options), "as the file asks");
        options.regenerateTangents = true;
        options.missingNormals = io::MissingNormals::Smooth;
        checkScene(io::loadGltf(path, options), "with every tangent rebuilt and smooth normals");
    } catch (const Error& e) {
        return withoutScratch(e.what());
    }
    return "";
}

} // namespace wrinkle::fuzz

namespace wrinkle::fuzz {

std::string tangentsTarget(const std::uint8_t* data, std::size_t size) {
    writeNeighbours();
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::filesystem::path path = writeScratch(binary ? "model.glb" : "model.gltf", data, size);
    const std::filesystem::path output = scratchFolder() / "rewritten.glb";
    try {
        io::writeGltfWithTangents(path, output);
    } catch (const Error& e) {
        return withoutScratch(e.what());
    }
    // What `wrinkle tangents` wrote must load, with the frames it wrote (supplied, not rebuilt), wherever the
    // input loads with its textures decoded (the rewrite decodes none: a corrupt texture goes through).
    try {
        (void)io::loadGltf(path);
    } catch (const Error& e) {
        return "rewritten, but the input itself is refused: " + withoutScratch(e.what());
    }
    try {
        checkScene(io::loadGltf(output), "after wrinkle tangents rewrote it");
    } catch (const Error& e) {
        broken("the file wrinkle tangents wrote does not load: " + withoutScratch(e.what()));
    }
    return "";
}

} // namespace wrinkle::fuzz
