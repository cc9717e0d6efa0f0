#include "core/procedural_textures.h"

#include <cmath>

#include "core/error.h"
#include "core/height_to_normal.h"
#include "core/srgb.h"

namespace wrinkle {

namespace {
constexpr float kTwoPi = 6.28318530717958647692f;
constexpr float kRivetsPerSide = 4.0f;
constexpr float kRivetRadius = 0.36f; // in cells
constexpr float kBrickRows = 8.0f, kBricksPerRow = 4.0f, kMortar = 0.06f, kBevel = 0.08f; // in brick heights
constexpr float kSineWaves = 3.0f;

float fract(float x) { return x - std::floor(x); }

// Noise: waves with whole cycles per repeat (so it tiles), directions and phases from a fixed LCG. Summed
// waves of random phase are near-Gaussian, so its slopes spread about the mean as Toksvig's model assumes.
struct Wave {
    glm::vec2 cycles; // per unit of uv
    float phase;
};
constexpr int kNoiseWaves = 24;
const std::vector<Wave>& noiseWaves() {
    static const std::vector<Wave> waves = [] {
        std::vector<Wave> w;
        unsigned state = 12345u;
        auto next = [&state] { return float((state = state * 1664525u + 1013904223u) >> 8) / float(1u << 24); };
        while (int(w.size()) < kNoiseWaves) {
            glm::vec2 c{std::round(next() * 20.0f - 10.0f), std::round(next() * 20.0f - 10.0f)};
            float length = glm::length(c);
            if (length < 5.0f || length > 10.0f) continue;
            w.push_back({c, next() * kTwoPi});
        }
        return w;
    }();
    return waves;
}

// Height and gradient of one pattern at uv: (h, dh/du, dh/dv).
glm::vec3 evaluate(Pattern pattern, glm::vec2 uv) {
    switch (pattern) {
    case Pattern::Rivets: {
        glm::vec2 cell{fract(uv.x * kRivetsPerSide) - 0.5f, fract(uv.y * kRivetsPerSide) - 0.5f};
        float d2 = glm::dot(cell, cell) / (kRivetRadius * kRivetRadius);
        if (d2 >= 1.0f) return {0.0f, 0.0f, 0.0f};
        float h = std::sqrt(1.0f - d2);
        // dh/dcell = -cell / (r^2 h); a hemisphere's slope grows without bound at its rim: cap it.
        glm::vec2 g = -cell / (kRivetRadius * kRivetRadius * std::max(h, 0.05f)) * kRivetsPerSide;
        return {h, g.x, g.y};
    }
    case Pattern::Bricks: {
        float row = std::floor(uv.y * kBrickRows);
        float y = fract(uv.y * kBrickRows);                                     // in brick heights
        float shift = std::fmod(row, 2.0f) == 0.0f ? 0.0f : 0.5f;
        float x = fract(uv.x * kBricksPerRow + shift) * (kBrickRows / kBricksPerRow); // in brick heights
        float width = kBrickRows / kBricksPerRow;
        // Distance into the brick from its nearest edge, in brick heights, and that distance's gradient.
        float dx = std::min(x, width - x), dy = std::min(y, 1.0f - y);
        float edge = std::min(dx, dy) - kMortar / 2.0f;
        if (edge <= 0.0f) return {0.0f, 0.0f, 0.0f};
        if (edge >= kBevel) return {1.0f, 0.0f, 0.0f};
        glm::vec2 dEdge = dx < dy ? glm::vec2(x < width - x ? 1.0f : -1.0f, 0.0f)
                                  : glm::vec2(0.0f, y < 1.0f - y ? 1.0f : -1.0f);
        // chain rule back to uv: x grows kBrickRows brick heights per unit u (width = rows/bricks per row)
        return {edge / kBevel, dEdge.x * kBrickRows / kBevel, dEdge.y * kBrickRows / kBevel};
    }
    case Pattern::Sine: {
        float a = kTwoPi * kSineWaves;
        float h = 0.5f + 0.25f * (std::sin(a * uv.x) + std::sin(a * uv.y));
        return {h, 0.25f * a * std::cos(a * uv.x), 0.25f * a * std::cos(a * uv.y)};
    }
    case Pattern::Noise: {
        const float amplitude = 0.5f / float(kNoiseWaves) * 3.0f; // rarely past [0, 1]: clamped there
        float h = 0.5f;
        glm::vec2 g{0.0f};
        for (const Wave& w : noiseWaves()) {
            float t = kTwoPi * glm::dot(w.cycles, uv) + w.phase;
            h += amplitude * std::sin(t);
            g += amplitude * std::cos(t) * kTwoPi * w.cycles;
        }
        if (h <= 0.0f || h >= 1.0f) return {glm::clamp(h, 0.0f, 1.0f), 0.0f, 0.0f};
        return {h, g.x, g.y};
    }
    }
    return {0.0f, 0.0f, 0.0f};
}
} // namespace

std::vector<std::string> patternNames() { return {"rivets", "bricks", "sine", "noise"}; }

std::string toString(Pattern pattern) {
    switch (pattern) {
    case Pattern::Rivets:
        return "rivets";
    case Pattern::Bricks:
        return "bricks";
    case Pattern::Sine:
        return "sine";
    case Pattern::Noise:
        return "noise";
    }
    return "?";
}

Pattern parsePattern(const std::string& name) {
    if (name == "rivets") return Pattern::Rivets;
    if (name == "bricks") return Pattern::Bricks;
    if (name == "sine") return Pattern::Sine;
    if (name == "noise") return Pattern::Noise;
    throw Error("unknown pattern '" + name + "'; valid: rivets, bricks, sine, noise");
}

float patternHeight(Pattern pattern, glm::vec2 uv) { return evaluate(pattern, uv).x; }

glm::vec2 patternGradient(Pattern pattern, glm::vec2 uv) {
    glm::vec3 e = evaluate(pattern, uv);
    return {e.y, e.z};
}

glm::vec3 patternNormal(Pattern pattern, glm::vec2 uv, int size, float strength) {
    glm::vec2 g = patternGradient(pattern, uv);
    // Per texel: x to the right is +u; y up is -v (v grows downward).
    float dx = g.x / float(size), dy = -g.y / float(size);
    return glm::normalize(glm::vec3(-strength * dx, -strength * dy, 1.0f));
}

namespace {
glm::vec2 texelCentre(int x, int y, int size) {
    return {(float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size)};
}
} // namespace

ImageF makePatternHeight(Pattern pattern, int size) {
    ImageF image(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) image.at(x, y) = patternHeight(pattern, texelCentre(x, y, size));
    return image;
}

Image8 makePatternNormalMap(Pattern pattern, int size, float strength) {
    Image8 image(size, size, 4, 255);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec3 n = patternNormal(pattern, texelCentre(x, y, size), size, strength);
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = encodeNormal8(n[c]);
        }
    return image;
}

Image8 makePatternAlbedo(Pattern pattern, int size) {
    Image8 image(size, size, 4, 255);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float h = patternHeight(pattern, texelCentre(x, y, size));
            // Linear colours of the low and high parts: steel rivets, mortar and brick, blue-grey waves.
            glm::vec3 low{0.20f, 0.35f, 0.55f}, high{0.80f, 0.78f, 0.70f};
            if (pattern == Pattern::Rivets) low = {0.35f, 0.36f, 0.38f}, high = {0.62f, 0.60f, 0.56f};
            if (pattern == Pattern::Bricks) low = {0.55f, 0.53f, 0.50f}, high = {0.50f, 0.16f, 0.09f};
            glm::vec3 linear = glm::mix(low, high, h);
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = toUnorm8(srgbEncode(linear[c]));
        }
    return image;
}

} // namespace wrinkle
