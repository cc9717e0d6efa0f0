// Internal to src/io: the pieces loadGltf() assembles (glTF 2.0 §3.7.2 primitives, §3.9 materials), each
// turning tinygltf's structures into core types with every index and value checked.
#pragma once

#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/gltf/document.h"

namespace wrinkle::io::gltf {

// The TEXCOORD_n a material's textures read: the normal texture's (it is what the tangents are built
// from), else the base colour's, else 0. A material whose textures disagree gets a warning.
int materialUvSet(const tinygltf::Model& model, int material, std::vector<std::string>& warnings);
// The other of TEXCOORD_0 and TEXCOORD_1 (not `uvSet`) that any of the material's textures reads, else -1; a
// texture reading TEXCOORD_2 or above gets a warning and the first set.
int materialSecondUvSet(const tinygltf::Model& model, int material, int uvSet, std::vector<std::string>& warnings);

// The primitive's second uv set (`secondUvSet`, -1: none; set to -1 when the primitive lacks it) and, with
// `readColors`, COLOR_0 per file vertex; empty when it has neither (gltf/vertex_extras.cpp).
std::vector<VertexExtras> readVertexExtras(const Source& source, const tinygltf::Model& model,
                                           const tinygltf::Primitive& primitive, int& secondUvSet, bool readColors,
                                           std::size_t vertexCount, const std::string& what,
                                           std::vector<std::string>& warnings);

// One primitive as a triangle-list Mesh: strips and fans converted, points and lines refused, normals
// made when absent (options.missingNormals), tangents supplied or built (options.regenerateTangents).
GltfPrimitive convertPrimitive(const Source& source, const tinygltf::Model& model, int mesh, int primitive,
                               int uvSet, int secondUvSet, const GltfLoadOptions& options,
                               std::vector<std::string>& warnings);

// Whether a primitive has skin attributes or morph targets (its converted vertices are then traced to
// the file's, for readDeformation).
bool isDeformable(const tinygltf::Primitive& primitive);

// The skin influences and morph targets of a primitive, per converted vertex: `sourceVertex[v]` is the file's
// vertex that converted vertex v came from; `vertexCount` the file's count (gltf/deform.cpp).
std::shared_ptr<const GltfDeformation> readDeformation(const Source& source, const tinygltf::Model& model,
                                                       const tinygltf::Primitive& primitive,
                                                       const std::vector<std::uint32_t>& sourceVertex,
                                                       std::size_t vertexCount, const std::string& what);

// Nodes (rest poses, parents), skins and animations, checked (gltf/rig.cpp).
std::shared_ptr<const GltfRig> readRig(const Source& source, const tinygltf::Model& model,
                                       std::vector<std::string>& warnings);

// The same triangles with the opposite winding: what a node with det(M) < 0 draws (glTF §3.7.3 says a
// mirroring transform reverses the winding, which back-face culling must see).
Mesh reversedWinding(const Mesh& mesh);

// Decodes each image once, within the total-pixel limit (gltf/images.cpp).
class ImageCache {
  public:
    ImageCache(const Source& source, const tinygltf::Model& model) : source_(source), model_(model) {}
    // Decodes these images on every core at once (a model's textures are independent), as far as their
    // headers' sizes stay within the limit; what each gave (pixels or the error) waits for get().
    void decodeAhead(const std::vector<int>& images);
    // The image, decoded now unless decodeAhead did; throws its error, in the order the caller asks.
    std::shared_ptr<const Image8> get(int image);

  private:
    const Source& source_;
    const tinygltf::Model& model_;
    std::map<int, std::shared_ptr<const Image8>> images_;
    std::map<int, std::shared_ptr<const Image8>> ahead_; // decoded by decodeAhead, not yet counted by get()
    std::map<int, std::exception_ptr> failed_;           // decodeAhead's errors, thrown by get()
    long long pixels_ = 0;
};

// One entry per glTF material; only those in `drawn` are checked and converted (the rest keep defaults),
// their textures decoded through `images` when options.decodeTextures.
std::vector<GltfMaterial> convertMaterials(const Source& source, const tinygltf::Model& model,
                                           const std::vector<bool>& drawn, const GltfLoadOptions& options,
                                           ImageCache& images, std::vector<std::string>& warnings);

// The scene a document read by readDocument draws: loadGltf() is readDocument + this, and `wrinkle
// tangents` calls the two itself so that it can write the same document back without reading it twice.
GltfScene sceneFromDocument(const Source& source, const tinygltf::Model& model, const GltfLoadOptions& options,
                            std::vector<std::string> warnings);

// gltf/lights.cpp: the KHR_lights_punctual light `node` holds, placed by its world transform; nullopt when it
// holds none or the light is unusable (a warning says why).
std::optional<PunctualLight> placeLight(const tinygltf::Model& model, const tinygltf::Node& node,
                                        const glm::mat4& world, const std::string& what,
                                        std::vector<std::string>& warnings);

// Throws unless every value is finite: node transforms, factors and camera parameters.
void requireFinite(const Source& source, const std::vector<double>& values, const std::string& what);

} // namespace wrinkle::io::gltf
