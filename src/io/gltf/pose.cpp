// glTF 2.0 §3.11 animations, §3.7.3.3 skins ("the joint matrices ... the transform of the skinned mesh node
// MUST be ignored"), §3.7.2.2 morph targets (weights: the animation's, else the node's, else the mesh's).
#include "io/gltf/pose.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <utility>

#include "core/error.h"
#include "core/spaces.h"
#include "core/world_space_mesh.h"
#include "io/gltf/convert.h"

namespace wrinkle::io {

namespace {

// World matrices of every node, parents before children whatever the node order (the rig has no loops:
// the loader refused them).
std::vector<glm::mat4> worldMatrices(const GltfRig& rig, const std::vector<NodePose>& poses) {
    const std::size_t count = rig.nodes.size();
    std::vector<glm::mat4> world(count);
    std::vector<std::uint8_t> done(count, 0);
    std::vector<std::size_t> chain;
    for (std::size_t start = 0; start < count; ++start) {
        for (std::size_t n = start; !done[n];) { // climb to the first posed ancestor
            chain.push_back(n);
            int parent = rig.nodes[n].parent;
            if (parent < 0) break;
            n = std::size_t(parent);
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            int parent = rig.nodes[*it].parent;
            world[*it] = parent < 0 ? poses[*it].local() : world[std::size_t(parent)] * poses[*it].local();
            done[*it] = 1;
        }
        chain.clear();
    }
    return world;
}

std::vector<glm::mat4> jointMatrices(const GltfSkin& skin, const std::vector<glm::mat4>& world) {
    std::vector<glm::mat4> joints(skin.joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) joints[j] = world[std::size_t(skin.joints[j])] * skin.inverseBind[j];
    return joints;
}

// The draw's mesh at this pose: morphed by the node's weights, then skinned into world space. Returns
// whether the mesh is in world space (skinned).
bool poseDraw(const GltfScene& scene, GltfDraw& draw, const std::vector<NodePose>& poses,
              const std::vector<glm::mat4>& world, bool deformTangents) {
    const GltfPrimitive& primitive = scene.primitives[std::size_t(draw.primitive)];
    const GltfDeformation& deformation = *primitive.deformation;
    const GltfRigNode& node = scene.rig->nodes[std::size_t(draw.node)];
    std::vector<float> weights = poses[std::size_t(draw.node)].weights; // extra ones were warned about at load
    weights.resize(std::min(weights.size(), deformation.targets.size()));
    // One copy of the vertices per pose: morphing writes a new mesh, skinning writes into another, and the
    // winding is reversed in place (this runs every frame while the viewer plays an animation).
    std::optional<Mesh> morphed;
    if (!deformation.targets.empty()) morphed = morphMesh(*primitive.mesh, deformation.targets, weights);
    const Mesh& unskinned = morphed ? *morphed : *primitive.mesh;
    bool skinned = deformation.skinned() && node.skin >= 0 && !scene.rig->skins[std::size_t(node.skin)].joints.empty();
    std::size_t mirroredVertices = 0;
    Mesh mesh = skinned ? skinMesh(unskinned, deformation.influences,
                                   jointMatrices(scene.rig->skins[std::size_t(node.skin)], world), &mirroredVertices)
                        : morphed ? std::move(*morphed) : unskinned;
    if (skinned && !deformTangents)
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v) mesh.vertices[v].tangent = unskinned.vertices[v].tangent;
    draw.model = skinned ? glm::mat4(1.0f) : world[std::size_t(draw.node)];
    draw.mirrored = skinned ? 2 * mirroredVertices > mesh.vertices.size()
                            : glm::determinant(glm::mat3(draw.model)) < 0.0f;
    if (draw.mirrored)
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) std::swap(mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]);
    draw.posed = std::make_shared<const Mesh>(std::move(mesh));
    return skinned;
}

// The exact path for a node model space cannot light (non-uniform scale, shear): its mesh moved to world
// space once per pose (core/world_space_mesh.h, the winding reversed there when the node mirrors), drawn
// with model = identity, as skinned meshes are.
void moveToWorldSpace(const GltfScene& scene, GltfDraw& draw) {
    Mesh mesh = draw.posed ? *draw.posed : *scene.primitives[std::size_t(draw.primitive)].mesh;
    if (draw.posed && draw.mirrored) mesh = gltf::reversedWinding(mesh); // back to the file's own winding
    draw.posed = std::make_shared<const Mesh>(meshInWorldSpace(mesh, draw.model));
    draw.model = glm::mat4(1.0f);
    draw.mirrored = false;
}

// KHR_lights_punctual: a light sits at its node's origin and shines down the node's -Z.
void placeLights(GltfScene& scene, const std::vector<glm::mat4>& world) {
    for (std::size_t i = 0; i < scene.lights.size() && i < scene.lightNodes.size(); ++i) {
        const glm::mat4& m = world[std::size_t(scene.lightNodes[i])];
        glm::vec3 direction = transformDirection(m, glm::vec3(0, 0, -1));
        if (!(glm::length(direction) > 1e-12f)) continue; // the loader said why when it placed the light
        scene.lights[i].position = transformPoint(m, glm::vec3(0.0f));
        scene.lights[i].direction = glm::normalize(direction);
    }
}

void placeCameras(GltfScene& scene, const std::vector<glm::mat4>& world) {
    for (GltfCamera& camera : scene.cameras) {
        if (camera.node < 0) continue;
        const glm::mat4& m = world[std::size_t(camera.node)];
        glm::vec3 forward = transformDirection(m, glm::vec3(0, 0, -1)); // §3.10.1: looks down -Z, +Y up
        glm::vec3 up = transformDirection(m, glm::vec3(0, 1, 0));
        if (!(glm::length(forward) > 1e-12f) || !(glm::length(up) > 1e-12f)) continue; // the loader said why
        camera.eye = transformPoint(m, glm::vec3(0.0f));
        camera.target = camera.eye + glm::normalize(forward);
        camera.up = glm::normalize(up);
    }
}

void computeBounds(GltfScene& scene) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const GltfDraw& draw : scene.draws)
        for (const Vertex& v : drawnMesh(scene, draw)->vertices) {
            glm::vec3 p = transformPoint(draw.model, v.position);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    if (scene.draws.empty()) return;
    scene.boundsMin = lo;
    scene.boundsMax = hi;
}

} // namespace

const std::shared_ptr<const Mesh>& drawnMesh(const GltfScene& scene, const GltfDraw& draw) {
    if (draw.posed) return draw.posed;
    const GltfPrimitive& p = scene.primitives[std::size_t(draw.primitive)];
    return draw.mirrored ? p.mirrorMesh : p.mesh;
}

int findAnimation(const GltfScene& scene, const std::string& indexOrName) {
    const auto& animations = scene.rig->animations;
    int index = -1;
    auto [end, error] = std::from_chars(indexOrName.data(), indexOrName.data() + indexOrName.size(), index);
    int found = -1;
    if (error == std::errc() && end == indexOrName.data() + indexOrName.size()) {
        if (index >= 0 && std::size_t(index) < animations.size()) found = index;
    } else {
        for (std::size_t a = 0; a < animations.size() && found < 0; ++a)
            if (animations[a].name == indexOrName) found = int(a);
    }
    if (found >= 0 && scene.rig->animationProblems[std::size_t(found)].empty()) return found;
    if (found >= 0)
        throw Error(scene.path.string() + ": animation " + std::to_string(found) + " cannot be played: " +
                    scene.rig->animationProblems[std::size_t(found)]);
    std::string list;
    for (std::size_t a = 0; a < animations.size(); ++a)
        list += (a ? ", " : "") + std::to_string(a) + (animations[a].name.empty() ? "" : " '" + animations[a].name + "'");
    throw Error(scene.path.string() + ": no animation '" + indexOrName + "'; " +
                (animations.empty() ? std::string("the file has none") : "it has " + list));
}

void poseGltfScene(GltfScene& scene, int animation, float time, bool deformTangents) {
    const GltfRig& rig = *scene.rig;
    std::vector<NodePose> poses(rig.nodes.size());
    for (std::size_t n = 0; n < poses.size(); ++n) poses[n] = rig.nodes[n].rest;
    try {
        if (animation >= 0) poses = poseAt(poses, rig.animations.at(std::size_t(animation)), time);
        std::vector<glm::mat4> world = worldMatrices(rig, poses);
        for (GltfDraw& draw : scene.draws) {
            if (draw.node < 0) continue;
            bool inWorldSpace = false;
            if (scene.primitives[std::size_t(draw.primitive)].deformation)
                inWorldSpace = poseDraw(scene, draw, poses, world, deformTangents);
            else {
                draw.model = world[std::size_t(draw.node)];
                draw.mirrored = glm::determinant(glm::mat3(draw.model)) < 0.0f;
                draw.posed = nullptr; // a world-space copy of an earlier pose
            }
            if (!inWorldSpace && scene.exactNonRigidNodes && !isRigidWithUniformScale(draw.model, 1e-3f))
                moveToWorldSpace(scene, draw);
        }
        placeCameras(scene, world);
        placeLights(scene, world);
    } catch (const Error& e) {
        throw Error(scene.path.string() + ": " + e.what());
    }
    // A mirroring pose of a rigid primitive needs its reversed winding (made once, shared by every draw).
    for (GltfDraw& draw : scene.draws) {
        GltfPrimitive& p = scene.primitives[std::size_t(draw.primitive)];
        if (draw.mirrored && !draw.posed && !p.mirrorMesh)
            p.mirrorMesh = std::make_shared<const Mesh>(gltf::reversedWinding(*p.mesh));
    }
    scene.animation = animation;
    scene.time = time;
    computeBounds(scene);
}

} // namespace wrinkle::io
