// Deforming a mesh the way glTF 2.0 asks (§3.7.3.3 skins, §3.7.2.2 morph targets), on the CPU: the posed
// vertices are written into an ordinary Mesh, so every mode, the CPU oracle and the tangent-space
// machinery see one vertex format. The tangent frame moves with the surface:
//   position  p' = M p,  M = sum_i w_i J_i (J_i = joint world matrix x inverse bind matrix)
//   normal    n' = normalize(M^-T n)                 (normals are covectors)
//   tangent   t' = normalize(M t), w' = w * sign(det M)  (a tangent is a surface direction; a mirrored
//             skin flips the handedness the bitangent cross(n', t') * w' needs)
// and re-orthonormalised against n' (Gram-Schmidt), as after morphing.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh.h"

namespace wrinkle {

// Up to 8 influences per vertex (JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1); unused slots have weight 0.
struct SkinInfluences {
    std::vector<std::array<std::uint16_t, 8>> joints;
    std::vector<std::array<float, 8>> weights;
};

// `bind` posed by `jointMatrices` (world matrix of each joint x its inverse bind matrix, in the mesh's own
// model space: the caller multiplies by the inverse of the skinned node's world matrix, §3.7.3.3). Throws Error
// when the sizes disagree or a joint index is out of range. Weights are normalised per vertex (the spec asks
// files to sum to 1; a small drift is not the file's shape). `mirroredVertices`, when given, counts the
// vertices whose blended matrix mirrors (det < 0): a mostly mirrored skin must reverse its winding.
Mesh skinMesh(const Mesh& bind, const SkinInfluences& influences, const std::vector<glm::mat4>& jointMatrices,
              std::size_t* mirroredVertices = nullptr);

// One morph target: displacements per vertex (empty: the attribute is not morphed).
struct MorphTarget {
    std::vector<glm::vec3> positions, normals, tangents;
};

// `base` + sum_k weight_k * target_k (positions, normals, tangent xyz; w kept), normals renormalised and
// tangents re-orthonormalised against them. Extra weights beyond the targets are an error, missing ones 0.
Mesh morphMesh(const Mesh& base, const std::vector<MorphTarget>& targets, const std::vector<float>& weights);

} // namespace wrinkle
