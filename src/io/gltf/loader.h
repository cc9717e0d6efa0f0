// glTF 2.0 scenes (Khronos glTF 2.0 specification, §3.5 meshes, §3.7 nodes, §3.9 materials, §3.10 cameras)
// read through tinygltf into core types: one Mesh per primitive, one model matrix per draw (the lecture's
// per-model matrix), materials and decoded textures, cameras. Everything that cannot be drawn is refused
// with one wrinkle::Error line naming the file and the reason; everything that can be drawn but not as the
// file asks is drawn and said in `warnings`.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/image.h"
#include "core/mesh.h"
#include "core/punctual_light.h"
#include "core/tangent_frames.h"
#include "core/texture_transform.h"
#include "io/gltf/rig.h"
#include "io/image_io.h"

namespace wrinkle::io {

// Sizes a hostile file cannot push us past: checked before anything of that size is allocated.
struct GltfLimits {
    std::uintmax_t maxFileBytes = 1ull << 30;          // the .gltf/.glb and every external buffer/image
    std::size_t maxAccessorElements = 1u << 24;        // one accessor's count (vertices, indices, ...)
    std::size_t maxTotalVertices = 1u << 26;           // over all drawn primitives, after conversion
    std::size_t maxTotalIndices = 3u << 26;            // over all drawn primitives, after conversion
    std::size_t maxDraws = 1u << 16;                   // primitive instances placed by the node tree
    int maxNodeDepth = 256;                            // deeper hierarchies are refused (and loops)
    ImageLimits image{16384, 64LL * 1024 * 1024, 4};   // per decoded texture
    long long maxTotalTexturePixels = 256LL * 1024 * 1024;
};

enum class MissingNormals {
    Flat,   // the glTF spec's rule (§3.7.2.1): flat normals; vertices are unwelded per triangle
    Smooth, // angle-weighted average of the faces around each vertex
};

struct GltfLoadOptions {
    // true: every primitive's TANGENT is rebuilt (the file's are ignored).
    bool regenerateTangents = false;
    // How missing or regenerated tangents are built: MikkTSpace's frames, as the glTF spec asks of a client.
    TangentRule tangentRule = TangentRule::MikkTSpace;
    MissingNormals missingNormals = MissingNormals::Flat;
    // false: textures are not decoded (GltfTexture::image stays empty); for tools that need geometry only.
    bool decodeTextures = true;
    // Textures the draws will not read can be left undecoded: normal maps when no mode samples them, and
    // metallicRoughnessTexture (averaged into GltfMaterial's factors) when nothing shades with Cook-Torrance.
    bool decodeNormalTextures = true;
    bool decodeMetallicRoughness = true;
    // The pose drawn (§3.11): an animation by index or name ("": none, unless `time` is set: then the first)
    // sampled at `time` seconds; without one, the rest pose (skins posed by their joints' rest transforms).
    std::string animation;
    std::optional<float> time;
    // false: skinned tangents stay in the bind pose (the classic bug, kept as a wrong-way variant for tests
    // and demonstrations: a bent normal-mapped surface is then lit from the wrong side).
    bool deformTangents = true;
    // true: metallicRoughnessTexture is sampled per texel. false: the old rule (its means fold into the
    // factors, one metallic and roughness per material), kept to measure what per-texel changes.
    bool perTexelMetallicRoughness = true;
    // true: a node whose transform is not rigid with uniform scale (non-uniform scale, shear) has its
    // primitives moved into world space at load (core/world_space_mesh.h) and drawn with an identity model
    // matrix, which lights them exactly. false: the lecture's model-space path, approximate there (warned).
    bool exactNonRigidNodes = true;
    // true: KHR_texture_transform is read on every textureInfo (offset, rotation, scale, texCoord). false: the
    // old rule, every texture read through its uvs as they are (kept to measure what the extension changes).
    bool textureTransforms = true;
    // true: COLOR_0 multiplies the base colour (§3.9.2). false: the old rule, vertex colours not read.
    bool vertexColors = true;
    GltfLimits limits;
};

// How a primitive got its tangent frames.
enum class TangentSource { Supplied, Generated, None /* no uvs: arbitrary frames */ };

struct GltfPrimitive {
    std::shared_ptr<const Mesh> mesh;        // TRIANGLES, counter-clockwise front faces
    std::shared_ptr<const Mesh> mirrorMesh;  // the same with reversed winding, made for mirroring nodes
    int material = -1;                       // index into GltfScene::materials, -1: the default material
    int meshIndex = 0;                       // glTF mesh and primitive it came from
    int primitiveIndex = 0;
    TangentSource tangents = TangentSource::None;
    std::size_t splitVertices = 0;           // vertices the tangent builder appended (several frames); 0 if supplied
    int uvSet = 0;                           // which TEXCOORD_n became Vertex::uv
    int secondUvSet = -1;                    // which became VertexExtras::uv1 (-1: none)
    std::shared_ptr<const GltfDeformation> deformation; // skin and morph targets; null: a rigid primitive
};

struct GltfTexture {
    std::shared_ptr<const Image8> image; // RGBA8 as stored (sRGB or data: the material slot decides)
    int texCoord = 0;                    // TEXCOORD_n the file asks for (KHR_texture_transform's override applied)
    TextureTransform transform;          // KHR_texture_transform (identity without it)
    bool clampToEdge = false;            // sampler wrapS and wrapT both CLAMP_TO_EDGE
};

struct GltfMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f}; // linear RGBA
    float metallic = 1.0f;           // factor (x the mean of the texture's B with perTexelMetallicRoughness off)
    float roughness = 1.0f;          // factor (x the mean of its G, likewise)
    GltfTexture baseColor;           // sRGB
    GltfTexture normal;              // data, green = +Y
    float normalScale = 1.0f;
    GltfTexture metallicRoughness;   // data: G roughness, B metallic, per texel (times the factors)
    GltfTexture occlusion;           // data: R, applied to the ambient (indirect) light only
    int occlusionImage = -1;         // glTF image index of the occlusion texture
    float occlusionStrength = 1.0f;  // 1 + strength * (R - 1)
    GltfTexture emissive;            // sRGB
    glm::vec3 emissiveFactor{0.0f};  // linear, times KHR_materials_emissive_strength's emissiveStrength
    bool unlit = false;              // KHR_materials_unlit: the base colour is the result
    bool doubleSided = false;
    enum class Alpha { Opaque, Mask, Blend } alphaMode = Alpha::Opaque;
    float alphaCutoff = 0.5f;
};

struct GltfCamera {
    std::string name;
    glm::vec3 eye{0.0f}, target{0.0f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f}; // world space
    float yFovDegrees = 45.0f;
    float nearZ = 0.01f;
    float farZ = 0.0f; // 0: infinite in the file
    bool orthographic = false;
    std::string problem; // non-empty: why this camera cannot be used (orthographic, bad parameters, ...)
    int node = -1;       // the node that places it (an animated node moves it)
};

struct GltfDraw {
    int primitive = 0;     // index into GltfScene::primitives
    glm::mat4 model{1.0f}; // model -> world, the product of the node path (identity once moved to world space)
    bool mirrored = false; // det(model) < 0: draw GltfPrimitive::mirrorMesh
    int node = -1;         // the node that places it (-1: a file without nodes)
    // Set when the primitive is skinned or morphed: the posed mesh to draw instead (winding already reversed
    // when mirrored). A skinned mesh is posed in world space and drawn with model = identity (§3.7.3.3: the
    // skinned node's own transform is ignored), so its lighting is exact under any joint transform. Also set
    // for a node that is not rigid with uniform scale (GltfScene::exactNonRigidNodes): its mesh moved to world
    // space by the node's matrix (core/world_space_mesh.h), model = identity, for the same reason.
    std::shared_ptr<const Mesh> posed;
};

struct GltfScene {
    std::filesystem::path path;
    std::vector<GltfPrimitive> primitives;
    std::vector<GltfMaterial> materials;
    std::vector<GltfDraw> draws;
    std::vector<GltfCamera> cameras; // camera nodes of the scene, in node-tree order
    std::vector<PunctualLight> lights; // KHR_lights_punctual lights placed by the scene's nodes, world space
    std::vector<int> lightNodes;       // the node that places each light (an animated node moves it)
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f}; // world space, over all draws (zero when there are none)
    std::vector<std::string> warnings;          // one line each, without the file name
    std::shared_ptr<const GltfRig> rig;         // nodes, skins and animations, for posing again
    bool exactNonRigidNodes = true;             // GltfLoadOptions::exactNonRigidNodes, for posing again
    int animation = -1;                         // the pose drawn: animation index (-1: rest) and time
    float time = 0.0f;
};

// The mesh a draw draws: the posed one, else the primitive's (mirrored when the node mirrors).
const std::shared_ptr<const Mesh>& drawnMesh(const GltfScene& scene, const GltfDraw& draw);

// Throws wrinkle::Error("<path>: <reason>") on any file it cannot draw.
GltfScene loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

} // namespace wrinkle::io
