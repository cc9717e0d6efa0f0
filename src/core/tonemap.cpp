// Khronos PBR Neutral (the published reference code of the Khronos 3D Commerce group) and ACES filmic in
// Stephen Hill's fit; the same operations, in the same order, as shaders/lib/tonemap.glsl.
#include "core/tonemap.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace wrinkle {

std::vector<std::string> tonemapNames() { return {"none", "khr-pbr-neutral", "aces"}; }

std::string tonemapName(Tonemap tonemap) { return tonemapNames()[std::size_t(tonemap)]; }

Tonemap parseTonemap(const std::string& name) {
    const auto names = tonemapNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return Tonemap(i);
    throw Error("unknown tone mapping '" + name + "'; valid: none, khr-pbr-neutral, aces");
}

glm::vec3 toneMapKhrPbrNeutral(glm::vec3 color) {
    const float startCompression = 0.8f - 0.04f;
    const float desaturation = 0.15f;
    const float x = std::min(color.r, std::min(color.g, color.b));
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    color -= offset;
    const float peak = std::max(color.r, std::max(color.g, color.b));
    if (peak < startCompression) return color;
    const float d = 1.0f - startCompression;
    const float newPeak = 1.0f - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    const float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
    return glm::mix(color, glm::vec3(newPeak), g);
}

glm::vec3 toneMapAces(glm::vec3 color) {
    // Column-major, as GLSL's mat3(...) of the same twelve numbers.
    const glm::mat3 input(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f, 0.01566f, 0.83777f);
    const glm::mat3 output(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f, -0.07367f, -0.00605f,
                           1.07602f);
    const glm::vec3 v = input * color;
    const glm::vec3 a = v * (v + 0.0245786f) - 0.000090537f;
    const glm::vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
    return glm::clamp(output * (a / b), 0.0f, 1.0f);
}

glm::vec3 toneMap(Tonemap tonemap, float exposureEv, glm::vec3 linear) {
    const glm::vec3 exposed = linear * std::exp2(exposureEv);
    switch (tonemap) {
    case Tonemap::KhrPbrNeutral: return toneMapKhrPbrNeutral(exposed);
    case Tonemap::Aces: return toneMapAces(exposed);
    case Tonemap::None: break;
    }
    return exposed;
}

} // namespace wrinkle
