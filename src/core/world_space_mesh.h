// Slide "Space Transforms", the exact path for any affine model matrix: a mesh moved into world space once
// (positions by M, normals by M^-T, tangents by M with the handedness flipped under a mirroring M, the
// winding reversed then), drawn with an identity model matrix so that "model space" is world space and the
// lecture's per-object light move is the identity. Used for glTF nodes with non-uniform scale, shear or a
// reflection combined with them, where model-space lighting is not exact; CPU skinning reuses it.
#pragma once

#include <glm/glm.hpp>

#include "core/mesh.h"

namespace wrinkle {

// `model` must be invertible (|det| > 0). Unit normals and tangents out; a tangent that M collapses keeps
// the transformed normal's any-perpendicular fallback.
Mesh meshInWorldSpace(const Mesh& mesh, const glm::mat4& model);

// The same for one vertex (the skinning path moves vertices with per-vertex matrices).
Vertex vertexInWorldSpace(const Vertex& vertex, const glm::mat4& model, const glm::mat3& normalMatrix,
                          float reflection);

} // namespace wrinkle
