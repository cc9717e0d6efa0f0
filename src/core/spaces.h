// Slide "Space Transforms": lights and cameras live in world space, vertices and normals in model space,
// and per object the light and eye positions are moved world -> model with M^-1 (slide "Simple model").
// Column vectors (GLM): p_world = M * vec4(p_model, 1). The lecture's row-vector form: tangent_space.h.
//
// When lighting in model space is exact: the shading uses only unit vectors (N, L = light - P, V = eye - P)
// and their dot products, which a rigid motion keeps, a uniform scale keeps, and a reflection keeps too.
// So for isRigidWithUniformScale(M) the renderer lights in model space. Otherwise (non-uniform scale,
// shear, projective M) angles are not kept: the renderer must warn once per object and light that object
// in world space: positions by M, normals by normalMatrix(M), tangents by the upper 3x3 of M, everything
// renormalised per fragment, and bitangent = cross(N, T) * w * sign(det M) (reflectionSign()).
// A distance-based term (attenuation, none today) would also need distances scaled by uniformScale(M).
#pragma once

#include <glm/glm.hpp>

namespace wrinkle {

// translate * rotate(angle about axis) * scale, the usual model-to-world order.
glm::mat4 modelMatrix(glm::vec3 translation, glm::vec3 rotationAxis = {0.0f, 1.0f, 0.0f},
                      float rotationRadians = 0.0f, glm::vec3 scale = glm::vec3(1.0f));

// Affine point and direction transforms (w = 1 and w = 0).
glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p);
glm::vec3 transformDirection(const glm::mat4& m, glm::vec3 d);

// The world -> model moves of the lighting inputs, through M^-1.
glm::vec3 worldToModelPoint(const glm::mat4& model, glm::vec3 p);
glm::vec3 worldToModelDirection(const glm::mat4& model, glm::vec3 d); // not normalised

// Inverse transpose of M's upper 3x3: takes model-space normals to world space (then normalise).
glm::mat3 normalMatrix(const glm::mat4& model);

// M = translation * (s * Q) with Q orthogonal (rotation or reflection) and s > 0, and an affine last row,
// each within `tolerance` (relative to s^2 for the 3x3 part). Reflections are allowed on purpose: lighting
// stays exact; only the triangle winding flips (see reflectionSign()).
bool isRigidWithUniformScale(const glm::mat4& model, float tolerance = 1e-4f);

// Cube root of |det| of the upper 3x3: the scale s of a similarity.
float uniformScale(const glm::mat4& model);

// -1 when M mirrors (det < 0: front faces turn clockwise, world-space bitangents flip), else +1.
float reflectionSign(const glm::mat4& model);

} // namespace wrinkle
