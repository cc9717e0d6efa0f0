// What the renderer draws: objects (mesh + model matrix + material) lit by the CLI light or a file's punctual
// lights (KHR_lights_punctual, up to kMaxLights), seen by a camera, exposed and tone mapped.
// Slide "Space Transforms": lights and camera in world space, vertices and normals in model space.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/brdf.h"
#include "core/camera.h"
#include "core/image.h"
#include "core/height_to_normal.h"
#include "core/mesh.h"
#include "core/punctual_light.h"
#include "core/texture_transform.h"
#include "core/tonemap.h"

namespace wrinkle::render {

struct PointLight {
    glm::vec3 position{3.0f, 4.0f, 5.0f}; // world space
    glm::vec3 color{1.0f};                // linear
    // No distance fall-off: the light's radiance at the surface is color * intensity. That keeps lighting in
    // model space exact under uniform scale (only directions matter).
    float intensity = 3.0f;
};

// The textures of a material. Any may be absent: a neutral 1x1 texel stands in (white, flat, zero height).
struct MaterialMaps {
    std::shared_ptr<const Image8> baseColor; // RGBA8, sRGB-encoded colour
    std::shared_ptr<const Image8> normal;    // RGBA8 data: n = c * 2 - 1, green = +Y (OpenGL / glTF)
    std::shared_ptr<const ImageF> height;    // channel 0 in [0, 1], white = high
    float normalScale = 1.0f;                // glTF: normalize((n * 2 - 1) * vec3(s, s, 1))
    float heightStrength = kDefaultHeightStrength; // height of white above black, in texels (height_to_normal.h)
    // The parallax modes' height of white above black in scene units (--height-scale); 0: heightStrength
    // texel widths of the height map, the height bump mapping and the baked normal map stand for.
    float heightScale = 0.0f;
    bool clampToEdge = false;                // default: textures repeat
    // glTF metallic-roughness maps (absent: white, the factors alone).
    std::shared_ptr<const Image8> metallicRoughness; // RGBA8 data: G roughness, B metallic (times the factors)
    std::shared_ptr<const Image8> occlusion;         // RGBA8 data: R, on the ambient light only
    std::shared_ptr<const Image8> emissive;          // RGBA8, sRGB-encoded colour (times emissive below)
    // KHR_texture_transform per slot (WRINKLE_SLOT_* of shaders/lib/uniforms.h): base colour, normal,
    // metallic-roughness, occlusion, emissive. Identity for everything but a glTF file that asks.
    std::array<TextureTransform, 5> uvTransforms{};
    // Which uv set each slot reads: 0 Vertex::uv, 1 VertexExtras::uv1 (a mesh with extras only).
    std::array<int, 5> uvSets{};
    bool hasGltfMaps() const { return metallicRoughness || occlusion || emissive; }
};

struct SceneObject {
    std::shared_ptr<const Mesh> mesh;
    glm::mat4 model{1.0f}; // model -> world (the lecture's per-model matrix)
    Material material;
    MaterialMaps maps;
    bool doubleSided = false;
    bool alphaMask = false; // glTF alphaMode MASK
    // glTF alphaMode BLEND: drawn after every opaque object, back to front, blended over what lies behind
    // (source-over with the base colour's alpha), testing the depth but not writing it.
    bool alphaBlend = false;
    float alphaCutoff = 0.5f;
    float alphaFactor = 1.0f; // multiplies the base colour texture's alpha (glTF baseColorFactor.a)
    int sourceDraw = -1;      // the file's draw it came from (an animated scene re-poses it), -1: none
    glm::vec3 emissive{0.0f};     // linear emitted radiance (glTF emissiveFactor x emissiveStrength)
    float occlusionStrength = 1.0f; // glTF occlusionTexture.strength
    bool unlit = false;           // KHR_materials_unlit: drawn as its base colour
};

struct Scene;

// An animated scene's clips and how to pose it (the glTF layer fills it in; the renderer never calls it):
// `pose` sets the objects' meshes and model matrices at `time` seconds of animation `index`.
struct SceneAnimations {
    std::vector<std::string> names;
    std::vector<float> durations; // seconds, the last keyframe of each
    std::function<void(Scene& scene, int index, float time)> pose;
    int current = -1;  // the clip the scene was built at (-1: the rest pose)
    float time = 0.0f;
};

struct Scene {
    Camera camera;
    PointLight light; // the CLI light (--light): lights the scene when `lights` is empty
    // A file's punctual lights, world space; when there are any they light the scene and `light` does not.
    // The renderer draws the first kMaxLights.
    std::vector<PunctualLight> lights;
    Tonemap tonemap = Tonemap::None;
    float exposureEv = 0.0f; // the lit colour is multiplied by 2^exposureEv before the tone map
    glm::vec3 ambient{0.03f}; // linear ambient radiance
    glm::vec3 flatColor{0.8f, 0.8f, 0.8f};
    std::vector<SceneObject> objects;
    std::shared_ptr<const SceneAnimations> animations; // null: a still scene
};

// The lights a draw of `scene` is lit by, world space: its file lights (at most kMaxLights), else the CLI light
// as a LightType::Lecture light (radiance = colour x intensity, no fall-off).
std::vector<PunctualLight> drawnLights(const Scene& scene);

} // namespace wrinkle::render
