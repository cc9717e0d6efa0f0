// glTF 2.0 §3.7.3 (the node hierarchy), §3.7.3.3 (skins), §3.7.2.2 (morph targets) and §3.11 (animations):
// what a loaded scene keeps of its file so that it can be posed at any time (gltf/pose.h) without reading
// the file again — the viewer plays an animation by re-posing, not by reloading.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/animation.h"
#include "core/skinning.h"

namespace wrinkle::io {

struct GltfRigNode {
    int parent = -1; // -1: a root (or a node no scene reaches)
    NodePose rest;   // the file's transform; weights: the node's, else its mesh's (§3.7.2.2)
    int skin = -1;   // the skin its mesh is bound to
};

struct GltfSkin {
    std::string name;
    std::vector<int> joints;              // node indices
    std::vector<glm::mat4> inverseBind;   // one per joint (identity when the file has none)
};

struct GltfRig {
    std::vector<GltfRigNode> nodes;
    std::vector<GltfSkin> skins;             // a skin the file gets wrong has no joints: its meshes stay in the bind pose
    std::vector<Animation> animations;       // one per file animation, in file order
    std::vector<std::string> animationProblems; // per animation: why it cannot be played ("" when it can)
};

// What deforms one primitive, per vertex of its converted Mesh (a vertex the loader unwelded for flat
// normals or split for a second tangent frame takes the values of the file's vertex it came from).
struct GltfDeformation {
    SkinInfluences influences;        // empty: the primitive has no JOINTS_0/WEIGHTS_0
    std::vector<MorphTarget> targets; // empty: no morph targets
    bool skinned() const { return !influences.joints.empty(); }
};

} // namespace wrinkle::io
