// The green convention from integrability (see convention.h).
#include "normalmap/convention.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "normalmap/integrate.h"

namespace wrinkle::normalmap {
namespace {

double meanAngleDegrees(const NormalField& field, const ImageF& rebuilt) {
    double sum = 0.0;
    for (std::size_t i = 0; i < field.n.size(); ++i) {
        const glm::dvec3 a(field.n[i]);
        const glm::dvec3 b(rebuilt.pixels[3 * i], rebuilt.pixels[3 * i + 1], rebuilt.pixels[3 * i + 2]);
        sum += std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
    }
    return sum / double(std::max<std::size_t>(field.n.size(), 1)) * 180.0 / std::numbers::pi;
}

} // namespace

CurlEvidence curlEvidence(const NormalField& field) {
    const int w = field.width, h = field.height;
    CurlEvidence e;
    if (w < 3 || h < 3) return e;
    // Slopes read as y-up (p = −nx/nz, q = ny/nz); NaN marks a texel too steep to use.
    std::vector<float> p(field.n.size()), q(field.n.size());
    for (std::size_t i = 0; i < field.n.size(); ++i) {
        const glm::vec3 n = field.n[i];
        const bool usable = n.z >= kMinCurlZ;
        p[i] = usable ? -n.x / n.z : NAN;
        q[i] = usable ? n.y / n.z : NAN;
    }
    const int side = std::max(kCurlBlock, std::min(w, h) / 16);
    const int blocksX = std::max(1, (w - 2) / side), blocksY = std::max(1, (h - 2) / side);
    std::vector<double> blockUp(std::size_t(blocksX) * std::size_t(blocksY)), blockDown(blockUp.size());
    double sumUp = 0.0, sumDown = 0.0;
    for (int r = 1; r + 1 < h; ++r)
        for (int x = 1; x + 1 < w; ++x) {
            const std::size_t i = std::size_t(r) * std::size_t(w) + std::size_t(x);
            const double a = 0.5 * (double(p[i + std::size_t(w)]) - double(p[i - std::size_t(w)])); // ∂p/∂r
            const double b = 0.5 * (double(q[i + 1]) - double(q[i - 1]));                          // ∂q/∂x
            if (!std::isfinite(a) || !std::isfinite(b)) continue;
            const std::size_t block = std::size_t(std::min((r - 1) / side, blocksY - 1)) * std::size_t(blocksX) +
                                      std::size_t(std::min((x - 1) / side, blocksX - 1));
            blockUp[block] += (a - b) * (a - b);
            blockDown[block] += (a + b) * (a + b);
            ++e.samples;
        }
    for (std::size_t b = 0; b < blockUp.size(); ++b) {
        sumUp += blockUp[b];
        sumDown += blockDown[b];
        if (blockUp[b] == blockDown[b]) continue; // no evidence either way (a flat block)
        ++e.blocks;
        e.blocksYUp += blockUp[b] < blockDown[b] ? 1 : 0;
    }
    if (e.samples == 0) return e;
    e.rmsYUp = std::sqrt(sumUp / double(e.samples));
    e.rmsYDown = std::sqrt(sumDown / double(e.samples));
    const double larger = std::max(e.rmsYUp, e.rmsYDown), smaller = std::min(e.rmsYUp, e.rmsYDown);
    e.ratio = larger == 0.0 ? 1.0 : smaller == 0.0 ? INFINITY : larger / smaller;
    const GreenAxis winner = e.rmsYUp < e.rmsYDown ? GreenAxis::YUp : GreenAxis::YDown;
    const int wins = winner == GreenAxis::YUp ? e.blocksYUp : e.blocks - e.blocksYUp;
    if (e.blocks > 0) e.voteSigmas = (wins - 0.5 * e.blocks) / (0.5 * std::sqrt(double(e.blocks)));
    if (e.ratio >= kDecisiveCurlRatio && e.voteSigmas >= kCurlVoteSigmas) e.verdict = winner;
    return e;
}

ReintegrationEvidence reintegrationEvidence(const NormalField& field, BorderWrap wrap, int threads) {
    NormalField unit = field;
    for (glm::vec3& n : unit.n) {
        const float length = glm::length(n);
        n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    auto meanDegrees = [&](GreenAxis green) {
        IntegrateOptions integrate;
        integrate.wrap = wrap;
        integrate.threads = threads;
        const ImageF heights = integrateSlopes(slopesOf(unit, green), integrate);
        HeightToNormalOptions rebuild;
        rebuild.strength = 1.0f; // float heights in texels: a difference of 1.0 is one texel
        rebuild.wrap = wrap;
        rebuild.green = green;
        rebuild.threads = threads;
        return meanAngleDegrees(unit, heightToNormal<float>(heights, rebuild));
    };
    ReintegrationEvidence e;
    e.meanDegreesYUp = meanDegrees(GreenAxis::YUp);
    e.meanDegreesYDown = meanDegrees(GreenAxis::YDown);
    const double larger = std::max(e.meanDegreesYUp, e.meanDegreesYDown);
    const double smaller = std::min(e.meanDegreesYUp, e.meanDegreesYDown);
    if (larger > 1.05 * smaller) e.better = e.meanDegreesYUp < e.meanDegreesYDown ? GreenAxis::YUp : GreenAxis::YDown;
    return e;
}

} // namespace wrinkle::normalmap
