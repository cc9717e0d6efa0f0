// Assertions shared by the core tests: vector closeness with readable failures, and the frame invariants
// every tangent builder output must satisfy.
#pragma once

#include "core/mesh.h"

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtx/string_cast.hpp>
#include <gtest/gtest.h>
#include <string>

namespace wrinkle::test {

template <typename Vec>
::testing::AssertionResult near(const Vec& actual, const Vec& expected, float tolerance) {
    float distance = glm::length(actual - expected);
    if (distance <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << glm::to_string(actual) << " is " << distance << " from "
                                         << glm::to_string(expected) << " (tolerance " << tolerance << ")";
}

inline float angleDegrees(glm::vec3 a, glm::vec3 b) {
    float c = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(glm::clamp(c, -1.0f, 1.0f)));
}

// The bitangent a normal map needs (glTF: cross(N, T) * w).
inline glm::vec3 bitangentOf(const Vertex& v) {
    return glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
}

// Finite, unit tangent perpendicular to N within 1e-4, w exactly +-1, indices in range.
inline ::testing::AssertionResult validFrames(const Mesh& mesh) {
    for (std::uint32_t index : mesh.indices)
        if (index >= mesh.vertices.size())
            return ::testing::AssertionFailure() << "index " << index << " out of range";
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        glm::vec3 t(v.tangent);
        glm::vec3 n = glm::normalize(v.normal);
        bool finite =
            std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z) && std::isfinite(v.tangent.w);
        if (!finite || std::abs(glm::length(t) - 1.0f) > 1e-5f || std::abs(glm::dot(t, n)) > 1e-4f ||
            (v.tangent.w != 1.0f && v.tangent.w != -1.0f))
            return ::testing::AssertionFailure()
                   << "vertex " << i << ": tangent " << glm::to_string(v.tangent) << " normal "
                   << glm::to_string(v.normal);
    }
    return ::testing::AssertionSuccess();
}

} // namespace wrinkle::test
