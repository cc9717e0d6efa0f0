// Procedural meshes with normals and UVs: the scenes the lecture's claims are measured on.
#pragma once

#include "core/mesh.h"

namespace wrinkle {

// All meshes: CCW front faces seen from outside, unit normals, seam vertices duplicated,
// uv in glTF/Vulkan convention (v grows downward in the image), tangents built by buildTangentFrames.

// Sphere of `radius` at the origin, pole axis +Y; `segments` around (u), `rings` pole to pole (v).
// u = longitude / 2pi, v = colatitude / pi (v = 0 at the north pole +Y).
Mesh makeUvSphere(int segments, int rings, float radius = 1.0f);

// Torus around +Y: `majorRadius` to the tube centre, `minorRadius` of the tube.
Mesh makeTorus(int majorSegments, int minorSegments, float majorRadius = 1.0f, float minorRadius = 0.35f);

// Plane in z = 0 facing +Z, spanning [-size/2, size/2]^2, `divisions` quads per side.
// u grows with +x, v grows with -y (so the image's top row is at +y).
Mesh makePlane(int divisions, float size = 2.0f);

// Axis-aligned cube [-h, h]^3 with its own [0,1]^2 uv square on every face (24 vertices, 12 triangles).
Mesh makeCube(float halfSize = 1.0f);

// A plane whose right half mirrors the left half's uv (u runs 0->1->0): tangent.w flips across the seam.
Mesh makeMirroredStrip(int divisions, float size = 2.0f);

} // namespace wrinkle
