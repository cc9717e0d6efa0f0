// The C++ view of shaders/lib/uniforms.h: the same file, compiled with GLM types.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

namespace wrinkle::render {
namespace abi {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#include "uniforms.h"
} // namespace abi

using ObjectUniforms = abi::ObjectUniforms;
static_assert(offsetof(ObjectUniforms, lightPosition) == 64);
static_assert(offsetof(ObjectUniforms, flatColor) == 64 + 7 * 16);
static_assert(offsetof(ObjectUniforms, parallax) == 64 + 8 * 16);
static_assert(offsetof(ObjectUniforms, lightPositions) == 64 + 11 * 16);
static_assert(offsetof(ObjectUniforms, uvTransforms) == 64 + 11 * 16 + 4 * WRINKLE_MAX_LIGHTS * 16);
static_assert(sizeof(ObjectUniforms) == 64 + 11 * 16 + 4 * WRINKLE_MAX_LIGHTS * 16 + (2 * WRINKLE_TEXTURE_SLOTS + 1) * 16,
              "std140 layout of ObjectUniforms changed");

} // namespace wrinkle::render
