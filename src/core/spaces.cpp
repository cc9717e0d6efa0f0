// Slide "Space Transforms": model/world helpers and the test of when lighting in model space is exact.
#include "core/spaces.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace wrinkle {

glm::mat4 modelMatrix(glm::vec3 translation, glm::vec3 rotationAxis, float rotationRadians, glm::vec3 scale) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translation);
    m = glm::rotate(m, rotationRadians, glm::normalize(rotationAxis));
    return glm::scale(m, scale);
}

glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}
glm::vec3 transformDirection(const glm::mat4& m, glm::vec3 d) {
    return glm::vec3(m * glm::vec4(d, 0.0f));
}

glm::vec3 worldToModelPoint(const glm::mat4& model, glm::vec3 p) {
    return transformPoint(glm::inverse(model), p);
}
glm::vec3 worldToModelDirection(const glm::mat4& model, glm::vec3 d) {
    return transformDirection(glm::inverse(model), d);
}

glm::mat3 normalMatrix(const glm::mat4& model) {
    return glm::transpose(glm::inverse(glm::mat3(model)));
}

bool isRigidWithUniformScale(const glm::mat4& model, float tolerance) {
    // Affine: the last row (GLM: element 3 of every column) must be (0, 0, 0, 1).
    if (std::abs(model[0][3]) > tolerance || std::abs(model[1][3]) > tolerance ||
        std::abs(model[2][3]) > tolerance || std::abs(model[3][3] - 1.0f) > tolerance)
        return false;
    glm::mat3 a(model);
    glm::mat3 gram = glm::transpose(a) * a; // s^2 * I exactly for a similarity
    float s2 = (gram[0][0] + gram[1][1] + gram[2][2]) / 3.0f;
    if (!(s2 > 0.0f) || !std::isfinite(s2)) return false;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::abs(gram[c][r] - (r == c ? s2 : 0.0f)) > tolerance * s2) return false;
    return true;
}

float uniformScale(const glm::mat4& model) {
    return std::cbrt(std::abs(glm::determinant(glm::mat3(model))));
}

float reflectionSign(const glm::mat4& model) {
    return glm::determinant(glm::mat3(model)) < 0.0f ? -1.0f : 1.0f;
}

} // namespace wrinkle
