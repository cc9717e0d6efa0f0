// Per-vertex tangent frames from positions, normals and uvs (DESIGN.md "Per-vertex frame"; MikkTSpace,
// mmikk/MikkTSpace mikktspace.h, is the contract: angle-weighted, split where handedness changes,
// bitangent = w * cross(N, T)).
#pragma once

#include "core/mesh.h"

#include <cstddef>

namespace wrinkle {

// Where uv (0,0) sits in the image, which decides the sign of the bitangent a normal map needs.
enum class UvOrigin {
    TopLeft,    // glTF, Vulkan (and every mesh in wrinkle): v grows downward, bitangent = -dP/dv
    BottomLeft, // OpenGL, the lecture's slides: v grows upward, bitangent = +dP/dv
};

// Which builder makes a mesh's tangents: MikkTSpace's frames (mikktspace.h, what glTF's normal maps are
// baked against), or this file's per-vertex average (split only where handedness changes).
enum class TangentRule { MikkTSpace, PerVertexAverage };

struct TangentFrameOptions {
    // Mesh::hasTangents && keepSuppliedTangents: leave the mesh untouched (a glTF file's TANGENT wins).
    bool keepSuppliedTangents = false;
    UvOrigin uvOrigin = UvOrigin::TopLeft;
    // false: 4 SIMD lanes, the path every CPU has, instead of 8 where the CPU has AVX2 (tests check
    // both give the same bits).
    bool widestSimd = true;
};

struct TangentFrameStats {
    std::size_t splitVertices = 0;       // vertices duplicated because their triangles disagree in handedness
    std::size_t degenerateTriangles = 0; // collinear uvs or zero area: contributed nothing
    std::size_t fallbackVertices =
        0;                     // no valid contribution: got an arbitrary unit tangent perpendicular to N
    bool keptSupplied = false; // the mesh was left as it came
};

// Writes vertex.tangent = vec4(T, w) for every vertex and sets mesh.hasTangents:
//  - per triangle, T = dP/du and B = dP/dv by the closed-form UVW^-1 x TriM solve (tangent_space.h);
//  - per corner, handedness w = sign(dot(cross(N, T), bitangent)) with that corner's normal and the
//    bitangent of options.uvOrigin (-dP/dv for glTF uv);
//  - per vertex and handedness, the sum of the triangles' unit T weighted by the corner angle (as
//    MikkTSpace does), then Gram-Schmidt against N. B is not summed: all corners of one sum agree on w
//    by construction, so a summed B would only give back that sign;
//  - a vertex whose corners disagree in handedness (mirrored uvs) is split: the w = -1 corners move to an
//    appended copy of the vertex and their indices are rewritten, so opposite frames are never averaged.
// Throws Error when the index count is not a multiple of 3 or an index is out of range (mesh unchanged).
// A mesh without uvs (hasUvs false) gets fallback tangents everywhere. Normals need not be unit length;
// they are not rewritten.
TangentFrameStats buildTangentFrames(Mesh& mesh, const TangentFrameOptions& options = {});

// Some unit vector perpendicular to unit n (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
glm::vec3 anyPerpendicular(glm::vec3 n);

} // namespace wrinkle
