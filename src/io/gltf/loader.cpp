// glTF 2.0 scenes (§3.5 scenes, §3.7.3 nodes and transforms, §3.10 cameras): the node tree walked from the
// scene's roots, one model matrix per drawn primitive (the lecture's per-model matrix), cameras placed by
// their nodes, and the pieces of gltf/convert.h assembled into a GltfScene.
#include "io/gltf/loader.h"

#include <cmath>
#include <map>
#include <set>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/timings.h"
#include "core/spaces.h"
#include "io/gltf/convert.h"
#include "io/gltf/pose.h"

namespace wrinkle::io {

namespace {

using gltf::Source;

glm::mat4 localTransform(const Source& source, const tinygltf::Node& node, const std::string& what,
                         std::vector<std::string>& warnings) {
    gltf::requireFinite(source, node.matrix, what + " matrix");
    gltf::requireFinite(source, node.translation, what + " translation");
    gltf::requireFinite(source, node.rotation, what + " rotation");
    gltf::requireFinite(source, node.scale, what + " scale");
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[std::size_t(i)]); // column-major
        return m;
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (node.translation.size() == 3)
        t = glm::translate(glm::mat4(1.0f), glm::vec3(float(node.translation[0]), float(node.translation[1]),
                                                      float(node.translation[2])));
    if (node.rotation.size() == 4) {
        glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                    float(node.rotation[2])); // glTF stores x, y, z, w
        float length = glm::length(q);
        if (!(length > 1e-6f)) source.fail(what + ": rotation is a zero quaternion");
        if (std::abs(length - 1.0f) > 1e-3f)
            warnings.push_back(what + ": rotation quaternion of length " + std::to_string(length) + " normalised");
        r = glm::mat4_cast(q / length);
    }
    if (node.scale.size() == 3)
        s = glm::scale(glm::mat4(1.0f), glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
    return t * r * s; // §3.7.3: T * R * S
}

GltfCamera placeCamera(const Source& source, const tinygltf::Camera& camera, const glm::mat4& world,
                       const std::string& what) {
    GltfCamera out;
    out.name = camera.name;
    out.eye = transformPoint(world, glm::vec3(0.0f));
    glm::vec3 forward = transformDirection(world, glm::vec3(0, 0, -1)); // §3.10.1: looks down -Z, +Y up
    glm::vec3 up = transformDirection(world, glm::vec3(0, 1, 0));
    if (!(glm::length(forward) > 1e-12f) || !(glm::length(up) > 1e-12f))
        out.problem = what + ": its node's transform collapses the view direction";
    else {
        out.target = out.eye + glm::normalize(forward);
        out.up = glm::normalize(up);
    }
    if (camera.type == "orthographic") {
        out.orthographic = true;
        out.problem = what + ": orthographic cameras are not supported";
        return out;
    }
    const auto& p = camera.perspective;
    gltf::requireFinite(source, {p.yfov, p.znear, p.zfar, p.aspectRatio}, what);
    out.yFovDegrees = float(glm::degrees(p.yfov));
    out.nearZ = float(p.znear);
    out.farZ = float(p.zfar);
    if (camera.type != "perspective") out.problem = what + ": unknown type '" + camera.type + "'";
    else if (!(p.yfov > 0.0 && p.yfov < 3.1) || !(p.znear > 0.0) || (p.zfar != 0.0 && !(p.zfar > p.znear)))
        out.problem = what + ": needs 0 < yfov < pi, znear > 0 and zfar > znear";
    return out;
}

class SceneWalker {
  public:
    SceneWalker(const Source& source, const tinygltf::Model& model, const GltfLoadOptions& options,
                GltfScene& scene)
        : source_(source), model_(model), options_(options), scene_(scene), onPath_(model.nodes.size(), false) {}

    void walk(int node, const glm::mat4& parent, int depth) {
        const std::string what = "node " + std::to_string(node);
        if (node < 0 || std::size_t(node) >= model_.nodes.size()) source_.fail(what + " does not exist");
        if (onPath_[std::size_t(node)]) source_.fail(what + " is its own ancestor (a loop in the node tree)");
        if (depth > options_.limits.maxNodeDepth)
            source_.fail("the node tree is deeper than " + std::to_string(options_.limits.maxNodeDepth) + " levels");
        if (++visits_ > (1u << 20)) source_.fail("the node tree visits more than 2^20 nodes");
        const tinygltf::Node& n = model_.nodes[std::size_t(node)];
        glm::mat4 world = parent * localTransform(source_, n, what, scene_.warnings);
        if (n.mesh >= 0) drawMesh(n.mesh, world, what, node, n.skin >= 0);
        else if (n.mesh < -1) source_.fail(what + ": mesh " + std::to_string(n.mesh) + " does not exist");
        if (n.camera >= 0) {
            if (std::size_t(n.camera) >= model_.cameras.size())
                source_.fail(what + ": camera " + std::to_string(n.camera) + " does not exist");
            scene_.cameras.push_back(placeCamera(source_, model_.cameras[std::size_t(n.camera)], world,
                                                 "camera " + std::to_string(n.camera)));
            scene_.cameras.back().node = node;
        }
        if (auto light = gltf::placeLight(model_, n, world, what, scene_.warnings)) {
            scene_.lights.push_back(*light);
            scene_.lightNodes.push_back(node);
        }
        onPath_[std::size_t(node)] = true;
        for (int child : n.children) walk(child, world, depth + 1);
        onPath_[std::size_t(node)] = false;
    }

    // `skinned`: the node's transform does not place the mesh (§3.7.3.3); its joints do, in world space.
    void drawMesh(int mesh, const glm::mat4& world, const std::string& what, int node = -1, bool skinned = false) {
        if (std::size_t(mesh) >= model_.meshes.size())
            source_.fail(what + ": mesh " + std::to_string(mesh) + " does not exist");
        const float det = glm::determinant(glm::mat3(world));
        if (!skinned && !(std::abs(det) > 1e-30f)) {
            scene_.warnings.push_back(what + ": its transform is singular (a zero scale); not drawn");
            return;
        }
        if (!skinned && !options_.exactNonRigidNodes && !isRigidWithUniformScale(world, 1e-3f) &&
            warnedNonUniform_.insert(what).second)
            scene_.warnings.push_back(what + ": non-uniform scale or shear; model-space lighting is approximate");
        const auto& primitives = model_.meshes[std::size_t(mesh)].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            // §3.7.2.1: "When positions are not specified, client implementations SHOULD skip primitive's
            // rendering".
            if (!primitives[p].attributes.count("POSITION")) {
                if (skippedNoPosition_.insert({mesh, int(p)}).second)
                    scene_.warnings.push_back("mesh " + std::to_string(mesh) + " primitive " + std::to_string(p) +
                                              " has no POSITION: not drawn");
                continue;
            }
            if (scene_.draws.size() >= options_.limits.maxDraws)
                source_.fail("more than " + std::to_string(options_.limits.maxDraws) + " primitives to draw");
            scene_.draws.push_back({primitiveIndex(mesh, int(p)), world, det < 0.0f, node});
        }
    }

  private:
    int primitiveIndex(int mesh, int primitive) {
        auto key = std::make_pair(mesh, primitive);
        auto it = converted_.find(key);
        if (it != converted_.end()) return it->second;
        const tinygltf::Primitive& p = model_.meshes[std::size_t(mesh)].primitives[std::size_t(primitive)];
        if (p.material < -1 || (p.material >= 0 && std::size_t(p.material) >= model_.materials.size()))
            source_.fail("mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive) +
                         ": material " + std::to_string(p.material) + " does not exist");
        const int uvSet = gltf::materialUvSet(model_, p.material, scene_.warnings);
        const int secondUvSet = gltf::materialSecondUvSet(model_, p.material, uvSet, scene_.warnings);
        GltfPrimitive converted =
            gltf::convertPrimitive(source_, model_, mesh, primitive, uvSet, secondUvSet, options_, scene_.warnings);
        vertices_ += converted.mesh->vertices.size();
        indices_ += converted.mesh->indices.size();
        if (vertices_ > options_.limits.maxTotalVertices || indices_ > options_.limits.maxTotalIndices)
            source_.fail("more than " + std::to_string(options_.limits.maxTotalVertices) + " vertices or " +
                         std::to_string(options_.limits.maxTotalIndices) + " indices to draw");
        scene_.primitives.push_back(std::move(converted));
        int index = int(scene_.primitives.size() - 1);
        converted_.emplace(key, index);
        return index;
    }

    const Source& source_;
    const tinygltf::Model& model_;
    const GltfLoadOptions& options_;
    GltfScene& scene_;
    std::vector<bool> onPath_;
    std::map<std::pair<int, int>, int> converted_;
    std::set<std::string> warnedNonUniform_;
    std::set<std::pair<int, int>> skippedNoPosition_;
    std::size_t visits_ = 0, vertices_ = 0, indices_ = 0;
};

// §3.7.3: "nodes MUST form disjoint strict trees". A loop is refused wherever it is, also among nodes no
// scene reaches (a file whose every node is some node's child has no roots, and would silently draw nothing).
void refuseLoops(const Source& source, const tinygltf::Model& model) {
    enum : std::uint8_t { Unseen, OnPath, Done };
    std::vector<std::uint8_t> state(model.nodes.size(), Unseen);
    std::vector<std::pair<std::size_t, std::size_t>> stack; // node, next child
    for (std::size_t root = 0; root < model.nodes.size(); ++root) {
        if (state[root] != Unseen) continue;
        stack.assign(1, {root, 0});
        state[root] = OnPath;
        while (!stack.empty()) {
            auto& [node, next] = stack.back();
            const auto& children = model.nodes[node].children;
            if (next == children.size()) {
                state[node] = Done;
                stack.pop_back();
                continue;
            }
            const int child = children[next++];
            if (child < 0 || std::size_t(child) >= model.nodes.size()) continue; // the walk reports it if drawn
            if (state[std::size_t(child)] == OnPath)
                source.fail("node " + std::to_string(child) + " is its own ancestor (a loop in the node tree)");
            if (state[std::size_t(child)] == Unseen) {
                state[std::size_t(child)] = OnPath;
                stack.push_back({std::size_t(child), 0});
            }
        }
    }
}

// §3.5: the default scene, else scene 0; a file without scenes draws its root nodes, and a file without
// nodes draws each mesh once where it stands (the validator's test files are often just that).
void walkScene(const Source& source, const tinygltf::Model& model, SceneWalker& walker) {
    if (!model.scenes.empty()) {
        int index = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (std::size_t(index) >= model.scenes.size())
            source.fail("the default scene " + std::to_string(index) + " does not exist");
        for (int root : model.scenes[std::size_t(index)].nodes) walker.walk(root, glm::mat4(1.0f), 0);
    } else if (!model.nodes.empty()) {
        std::vector<bool> isChild(model.nodes.size(), false);
        for (const auto& node : model.nodes)
            for (int child : node.children)
                if (child >= 0 && std::size_t(child) < isChild.size()) isChild[std::size_t(child)] = true;
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!isChild[i]) walker.walk(int(i), glm::mat4(1.0f), 0);
    } else {
        for (std::size_t m = 0; m < model.meshes.size(); ++m) walker.drawMesh(int(m), glm::mat4(1.0f), "mesh " + std::to_string(m));
    }
}

// --animation / --time: the animation to pose (-1: the rest pose).
int chosenAnimation(const GltfScene& scene, const GltfLoadOptions& options) {
    if (!options.animation.empty()) return findAnimation(scene, options.animation);
    if (options.time && !scene.rig->animations.empty()) return findAnimation(scene, "0");
    if (options.time) throw Error(scene.path.string() + ": --time needs an animation, and the file has none");
    return -1;
}

} // namespace

GltfScene loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options) {
    timings::Scope timed("load");
    Source source{path, options.limits};
    std::vector<std::string> warnings;
    tinygltf::Model model = gltf::readDocument(source, warnings);
    return gltf::sceneFromDocument(source, model, options, std::move(warnings));
}

GltfScene gltf::sceneFromDocument(const Source& source, const tinygltf::Model& model, const GltfLoadOptions& options,
                                  std::vector<std::string> warnings) {
    GltfScene scene;
    scene.path = source.path;
    scene.warnings = std::move(warnings);

    SceneWalker walker(source, model, options, scene);
    refuseLoops(source, model);
    walkScene(source, model, walker);
    scene.rig = gltf::readRig(source, model, scene.warnings);

    std::vector<bool> drawn(model.materials.size(), false);
    for (const GltfPrimitive& p : scene.primitives)
        if (p.material >= 0) drawn[std::size_t(p.material)] = true;
    gltf::ImageCache images(source, model);
    scene.materials = gltf::convertMaterials(source, model, drawn, options, images, scene.warnings);

    scene.exactNonRigidNodes = options.exactNonRigidNodes;
    poseGltfScene(scene, chosenAnimation(scene, options), options.time.value_or(0.0f), options.deformTangents);
    return scene;
}

} // namespace wrinkle::io
