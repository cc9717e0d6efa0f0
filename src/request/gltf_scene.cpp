// A glTF file as a render::Scene (glTF 2.0 §3.7.3: each node's matrix is the lecture's per-model matrix;
// §3.9: metallic-roughness materials map onto Cook-Torrance, base colour and normal textures onto the
// material's maps).
#include "request/gltf_scene.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>

#include "request/scene_builder.h"
#include "core/error.h"
#include "core/orbit_camera.h"
#include "io/gltf/loader.h"
#include "io/gltf/pose.h"
#include "render/renderer.h"

namespace wrinkle::request {

bool isGltfPath(const std::string& name) {
    std::string ext = std::filesystem::path(name).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".gltf" || ext == ".glb";
}

namespace {

render::SceneObject objectFor(const io::GltfScene& gltf, const io::GltfDraw& draw, const Material& blinnPhong) {
    const io::GltfPrimitive& primitive = gltf.primitives[std::size_t(draw.primitive)];
    render::SceneObject object;
    object.mesh = io::drawnMesh(gltf, draw);
    object.model = draw.model;
    object.material = blinnPhong; // keeps the Blinn-Phong weights, which glTF has no field for
    if (primitive.material < 0) return object; // §3.9.6 default material: white, metallic 1, roughness 1
    const io::GltfMaterial& m = gltf.materials[std::size_t(primitive.material)];
    object.material.baseColor = glm::vec3(m.baseColorFactor);
    object.material.metallic = m.metallic;
    object.material.roughness = std::max(m.roughness, 0.02f);
    object.alphaFactor = m.baseColorFactor.a;
    object.maps.baseColor = m.baseColor.image;
    object.maps.normal = m.normal.image;
    object.maps.normalScale = m.normalScale;
    object.maps.clampToEdge = m.normal.image ? m.normal.clampToEdge : m.baseColor.clampToEdge;
    object.maps.metallicRoughness = m.metallicRoughness.image;
    object.maps.occlusion = m.occlusion.image;
    object.maps.emissive = m.emissive.image;
    object.emissive = m.emissiveFactor;
    object.maps.uvTransforms = {m.baseColor.transform, m.normal.transform, m.metallicRoughness.transform,
                                m.occlusion.transform, m.emissive.transform};
    // A slot reading the primitive's second uv set reads VertexExtras::uv1; any other reads Vertex::uv.
    auto setOf = [&](const io::GltfTexture& t) {
        return t.texCoord != primitive.uvSet && t.texCoord == primitive.secondUvSet ? 1 : 0;
    };
    object.maps.uvSets = {setOf(m.baseColor), setOf(m.normal), setOf(m.metallicRoughness), setOf(m.occlusion),
                          setOf(m.emissive)};
    object.occlusionStrength = m.occlusionStrength;
    object.unlit = m.unlit;
    object.doubleSided = m.doubleSided;
    object.alphaMask = m.alphaMode == io::GltfMaterial::Alpha::Mask;
    object.alphaBlend = m.alphaMode == io::GltfMaterial::Alpha::Blend;
    object.alphaCutoff = m.alphaCutoff;
    return object;
}

// The file's camera N (--camera), else one framing the bounds, moved by --eye / --target when given.
Camera sceneCamera(const Args& args, const io::GltfScene& gltf, float aspect, glm::vec3 centre, float radius) {
    if (auto index = args.get("camera")) {
        int i = args.getInt("camera", 0, 0, 1 << 20);
        if (std::size_t(i) >= gltf.cameras.size())
            throw UsageError("--camera " + *index + ": " + gltf.path.string() + " has " +
                             std::to_string(gltf.cameras.size()) + " cameras");
        const io::GltfCamera& c = gltf.cameras[std::size_t(i)];
        if (!c.problem.empty()) throw Error(gltf.path.string() + ": " + c.problem);
        Camera camera;
        camera.eye = c.eye, camera.target = c.target, camera.up = c.up;
        camera.fovYDegrees = c.yFovDegrees;
        fitClipPlanes(camera, centre, radius);
        camera.nearZ = c.nearZ;
        if (c.farZ > 0.0f) camera.farZ = c.farZ;
        return camera;
    }
    Camera like;
    like.fovYDegrees = fieldOfViewFlag(args); // framing depends on it
    Camera camera = frameBounds(like, gltf.boundsMin, gltf.boundsMax, aspect);
    applyCameraFlags(args, camera); // the user's eye and target, if any, over the framed ones
    fitClipPlanes(camera, centre, radius);
    return camera;
}

// The file's clips, posing the scene's objects from a copy of the loaded file (no reading again: gltf/pose.h;
// the copy, since posing changes it and the loaded one may serve later requests).
// `fileLights`: the scene is lit by the file's lights, which ride their nodes too.
std::shared_ptr<const render::SceneAnimations> animationsOf(io::GltfScene gltf, bool deformTangents, bool fileLights) {
    auto animations = std::make_shared<render::SceneAnimations>();
    for (const Animation& a : gltf.rig->animations) {
        animations->names.push_back(a.name);
        animations->durations.push_back(a.duration());
    }
    animations->current = gltf.animation;
    animations->time = gltf.time;
    auto file = std::make_shared<io::GltfScene>(std::move(gltf));
    animations->pose = [file, deformTangents, fileLights](render::Scene& scene, int index, float time) {
        io::poseGltfScene(*file, index, time, deformTangents);
        if (fileLights)
            for (std::size_t i = 0; i < scene.lights.size() && i < file->lights.size(); ++i) scene.lights[i] = file->lights[i];
        for (render::SceneObject& object : scene.objects) {
            if (object.sourceDraw < 0) continue;
            const io::GltfDraw& draw = file->draws[std::size_t(object.sourceDraw)];
            object.mesh = io::drawnMesh(*file, draw);
            object.model = draw.model;
        }
    };
    return animations;
}

} // namespace

render::Scene buildGltfScene(const Args& args, const std::filesystem::path& path, const SceneReads& reads,
                             float aspect, AssetCache& assets) {
    io::GltfLoadOptions options;
    options.decodeNormalTextures = reads.normalMaps;
    options.decodeMetallicRoughness = reads.metallicRoughness;
    options.regenerateTangents = args.flag("regenerate-tangents");
    options.tangentRule = args.getChoice("tangents", "mikktspace", {"mikktspace", "per-vertex"}) == "mikktspace"
                              ? TangentRule::MikkTSpace
                              : TangentRule::PerVertexAverage;
    options.missingNormals = args.getChoice("missing-normals", "flat", {"flat", "smooth"}) == "smooth"
                                 ? io::MissingNormals::Smooth
                                 : io::MissingNormals::Flat;
    options.animation = args.get("animation", "");
    if (args.has("time")) options.time = args.getFloat("time", 0.0f);
    options.deformTangents = !args.flag("unskinned-tangents");
    options.perTexelMetallicRoughness =
        args.getChoice("metallic-roughness", "per-texel", {"per-texel", "averaged"}) == "per-texel";
    options.exactNonRigidNodes = args.getChoice("node-lighting", "exact", {"exact", "model-space"}) == "exact";
    options.textureTransforms = args.getChoice("texture-transform", "spec", {"spec", "ignored"}) == "spec";
    options.vertexColors = args.getChoice("vertex-colors", "multiply", {"multiply", "ignored"}) == "multiply";
    std::string key = "gltf:" + std::to_string(options.decodeNormalTextures) + std::to_string(options.decodeMetallicRoughness) +
                      std::to_string(options.regenerateTangents) + std::to_string(int(options.tangentRule)) +
                      std::to_string(int(options.missingNormals)) + std::to_string(options.deformTangents) +
                      std::to_string(options.exactNonRigidNodes) + std::to_string(options.perTexelMetallicRoughness) +
                      std::to_string(options.textureTransforms) + std::to_string(options.vertexColors) + ":" +
                      options.animation + ":" + (options.time ? std::to_string(*options.time) : "-") + ":" + path.string();
    std::shared_ptr<const io::GltfScene> loaded = assets.get<io::GltfScene>(key, [&] {
        auto scene = std::make_shared<io::GltfScene>(io::loadGltf(path, options));
        for (const std::string& warning : scene->warnings) // once per file, not per request
            std::fprintf(stderr, "wrinkle: %s: warning: %s\n", path.string().c_str(), warning.c_str());
        return scene;
    });
    const io::GltfScene& gltf = *loaded;
    if (gltf.draws.empty()) throw Error(path.string() + ": the scene draws nothing (no mesh is placed by its nodes)");

    render::Scene scene;
    glm::vec3 centre = (gltf.boundsMin + gltf.boundsMax) * 0.5f;
    float radius = std::max(glm::length(gltf.boundsMax - gltf.boundsMin) * 0.5f, 1e-4f);
    scene.camera = sceneCamera(args, gltf, aspect, centre, radius);
    applyLightFlags(args, scene, centre + radius * glm::vec3(3.0f, 4.0f, 5.0f));
    // The file's own lights, unless the command line gives its light(s) instead.
    if (!args.has("light") && !args.has("lights")) scene.lights = gltf.lights;
    if (scene.lights.size() > std::size_t(kMaxLights))
        std::fprintf(stderr, "wrinkle: %s: warning: %zu lights; the first %d are drawn\n", path.string().c_str(),
                     scene.lights.size(), kMaxLights);
    applyDisplayFlags(args, scene, Tonemap::KhrPbrNeutral);

    Material blinnPhong = materialFlags(args);
    render::MaterialMaps overrides = textureFileFlags(args, assets);
    std::set<std::pair<int, int>> withoutUvs; // mesh, primitive
    for (std::size_t d = 0; d < gltf.draws.size(); ++d) {
        const io::GltfDraw& draw = gltf.draws[d];
        render::SceneObject object = objectFor(gltf, draw, blinnPhong);
        object.sourceDraw = int(d);
        const io::GltfPrimitive& p = gltf.primitives[std::size_t(draw.primitive)];
        if (reads.textures && !object.mesh->hasUvs) withoutUvs.insert({p.meshIndex, p.primitiveIndex});
        if (overrides.baseColor) object.maps.baseColor = overrides.baseColor;
        if (overrides.normal) object.maps.normal = overrides.normal;
        if (overrides.height) object.maps.height = overrides.height;
        if (args.has("normal-scale")) object.maps.normalScale = overrides.normalScale;
        object.maps.heightStrength = overrides.heightStrength;
        object.maps.heightScale = overrides.heightScale;
        scene.objects.push_back(std::move(object));
    }
    if (!withoutUvs.empty()) { // one line per model: the renderer draws these in its fallback mode
        std::string list;
        for (auto [mesh, primitive] : withoutUvs)
            list += (list.empty() ? "" : ", ") + std::to_string(mesh) + "/" + std::to_string(primitive);
        std::fprintf(stderr,
                     "wrinkle: %s: warning: %zu primitive(s) without texture coordinates (mesh/primitive %s) are "
                     "drawn in mode %s with their geometric normals, since this mode samples textures through uvs\n",
                     path.string().c_str(), withoutUvs.size(), list.c_str(), render::kFallbackMode);
    }
    if (!gltf.rig->animations.empty())
        scene.animations = animationsOf(gltf, !args.flag("unskinned-tangents"), !args.has("light") && !args.has("lights"));
    return scene;
}

} // namespace wrinkle::request
