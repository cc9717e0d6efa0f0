// A candidate's tangents against a reference's, corner by corner (the comparison of
// ../shared/assets/mikktspace_reference/README.md, as compare_tangents.py makes it): both meshes keep the
// triangle and corner order, so corner c of one is corner c of the other. One sample per distinct pair
// (candidate vertex, reference vertex): both tangents' xyz projected into the plane of the reference
// normal, the angle between them in degrees, and the signs of w. A zero-length reference tangent matches a
// zero-length candidate only. The splits agree when the corners' vertices pair one to one.
#pragma once

#include "core/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <utility>

#include <glm/glm.hpp>

namespace wrinkle::test {

struct TangentComparison {
    std::size_t samples = 0;          // distinct (candidate vertex, reference vertex) pairs, zero ones included
    double meanDegrees = 0.0, maxDegrees = 0.0;
    std::size_t overTolerance = 0;    // samples whose angle exceeds the tolerance
    std::size_t signDiffers = 0;      // samples whose w signs differ
    std::size_t zeroReference = 0;    // samples whose reference tangent has zero length
    std::size_t zeroMatched = 0;      // ... and whose candidate's has too
    std::size_t splitMismatches = 0;  // vertices (either side) whose corners the other side splits differently
    std::size_t positionMismatches = 0; // corners at different positions: the meshes do not correspond
    bool comparable = false;          // same corner count

    bool matches() const {
        return comparable && samples > 0 && overTolerance == 0 && signDiffers == 0 && zeroMatched == zeroReference &&
               splitMismatches == 0 && positionMismatches == 0;
    }
};

// Angle in degrees between a and b once both are projected into the plane of n (in double).
inline double angleInPlaneDegrees(glm::vec3 a, glm::vec3 b, glm::vec3 n) {
    const glm::dvec3 unitN = glm::normalize(glm::dvec3(n));
    glm::dvec3 pa = glm::dvec3(a) - unitN * glm::dot(unitN, glm::dvec3(a));
    glm::dvec3 pb = glm::dvec3(b) - unitN * glm::dot(unitN, glm::dvec3(b));
    if (glm::length(pa) < 1e-12 || glm::length(pb) < 1e-12) return 180.0; // nothing left to compare
    const double c = glm::dot(glm::normalize(pa), glm::normalize(pb));
    return glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
}

inline TangentComparison compareCorners(const Mesh& candidate, const Mesh& reference, double toleranceDegrees) {
    TangentComparison r;
    r.comparable = candidate.indices.size() == reference.indices.size();
    if (!r.comparable) return r;
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    std::map<std::uint32_t, std::uint32_t> referenceOf, candidateOf;
    std::set<std::uint32_t> splitDiffers;
    double sum = 0.0;
    std::size_t angles = 0;
    for (std::size_t c = 0; c < reference.indices.size(); ++c) {
        const std::uint32_t cv = candidate.indices[c], rv = reference.indices[c];
        const Vertex &cand = candidate.vertices.at(cv), &ref = reference.vertices.at(rv);
        if (glm::length(cand.position - ref.position) > 1e-6f * (1.0f + glm::length(ref.position)))
            ++r.positionMismatches;
        if (referenceOf.emplace(cv, rv).first->second != rv) splitDiffers.insert(cv);
        if (candidateOf.emplace(rv, cv).first->second != cv) splitDiffers.insert(0x80000000u | rv);
        if (!seen.emplace(cv, rv).second) continue;
        ++r.samples;
        if (glm::length(glm::vec3(ref.tangent)) == 0.0f) {
            ++r.zeroReference;
            r.zeroMatched += glm::length(glm::vec3(cand.tangent)) < 1e-6f;
            continue;
        }
        const double angle = angleInPlaneDegrees(glm::vec3(cand.tangent), glm::vec3(ref.tangent), ref.normal);
        sum += angle, ++angles;
        r.maxDegrees = std::max(r.maxDegrees, angle);
        r.overTolerance += angle > toleranceDegrees;
        r.signDiffers += (cand.tangent.w < 0.0f) != (ref.tangent.w < 0.0f);
    }
    r.meanDegrees = angles ? sum / double(angles) : 0.0;
    r.splitMismatches = splitDiffers.size();
    return r;
}

} // namespace wrinkle::test
