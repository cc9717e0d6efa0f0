// Our MikkTSpace builder (core/mikktspace.h) against the reference implementation's own output:
// ../shared/assets/mikktspace_reference (TANGENTs written by mmikk/MikkTSpace @3e895b4, genTangSpaceDefault,
// fed (u, 1 - v); see its README). Each input is loaded as a user loads it (io::loadGltf builds the
// tangents it lacks) and compared corner by corner with the reference (tests/support/tangent_comparison.h):
// angle in the plane of N, sign of w, zero-length tangents, and the splits. Must-fail twins run real code
// the wrong way: the per-vertex average builder (the old default), and MikkTSpace fed the raw v.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/mikktspace.h"
#include "io/gltf/loader.h"
#include "support/tangent_comparison.h"
#include "support/test_env.h"

namespace wrinkle::io {
namespace {

struct ReferenceCase {
    const char* name;
    const char* reference;  // under mikktspace_reference/
    const char* input;      // under ../shared/assets
    bool inputHasTangents;  // then the builder is asked to regenerate them
    std::size_t corners;    // corners compared: every index of the reference's primitives (measured)
};

const ReferenceCase kCases[] = {
    {"NormalTangentTest", "NormalTangentTest_mikktspace.glb", "NormalTangentTest/NormalTangentTest.glb", false, 3983},
    {"NormalTangentMirrorTest", "NormalTangentMirrorTest_mikktspace.glb",
     "NormalTangentMirrorTest/NormalTangentMirrorTest.glb", true, 2770},
    {"test_lights", "test_lights_mikktspace.glb", "mikktspace_reference/test_lights_mikktspace.glb", true, 3460},
    {"fan_apex", "fan_apex_mikktspace.glb", "mikktspace_reference/fan_apex_input.glb", false, 78},
    {"normals_against_winding", "normals_against_winding_mikktspace.glb",
     "mikktspace_reference/normals_against_winding_input.glb", false, 373},
    {"sharp_smoothed", "sharp_smoothed_mikktspace.glb", "mikktspace_reference/sharp_smoothed_input.glb", false, 147},
    {"degenerate_uv", "degenerate_uv_mikktspace.glb", "mikktspace_reference/degenerate_uv_input.glb", false, 210},
    {"mirrored_seams", "mirrored_seams_mikktspace.glb", "mikktspace_reference/mirrored_seams_input.glb", false, 1574},
    {"displaced_sphere", "displaced_sphere_mikktspace.glb", "mikktspace_reference/displaced_sphere_input.glb", false, 2851},
};

GltfScene load(const std::string& relative, bool regenerate, TangentRule rule = TangentRule::MikkTSpace) {
    GltfLoadOptions options;
    options.decodeTextures = false;
    options.regenerateTangents = regenerate;
    options.tangentRule = rule;
    return loadGltf(test::sharedAsset(relative), options);
}

const Mesh& primitive(const GltfScene& scene, int mesh, int index) {
    for (const GltfPrimitive& p : scene.primitives)
        if (p.meshIndex == mesh && p.primitiveIndex == index) return *p.mesh;
    throw std::runtime_error("no mesh " + std::to_string(mesh) + " primitive " + std::to_string(index));
}

// Every primitive of the input against the reference's, summed.
test::TangentComparison compareFile(const ReferenceCase& c, const GltfScene& candidate) {
    const GltfScene reference = load(std::string("mikktspace_reference/") + c.reference, false);
    test::TangentComparison total;
    total.comparable = true;
    double sum = 0.0;
    for (const GltfPrimitive& p : reference.primitives) {
        EXPECT_EQ(p.tangents, TangentSource::Supplied) << c.name;
        test::TangentComparison r = test::compareCorners(primitive(candidate, p.meshIndex, p.primitiveIndex), *p.mesh, 0.01);
        total.comparable = total.comparable && r.comparable;
        sum += r.meanDegrees * double(r.samples - r.zeroReference);
        total.samples += r.samples;
        total.maxDegrees = std::max(total.maxDegrees, r.maxDegrees);
        total.overTolerance += r.overTolerance;
        total.signDiffers += r.signDiffers;
        total.zeroReference += r.zeroReference;
        total.zeroMatched += r.zeroMatched;
        total.splitMismatches += r.splitMismatches;
        total.positionMismatches += r.positionMismatches;
    }
    total.meanDegrees = sum / double(std::max<std::size_t>(1, total.samples - total.zeroReference));
    std::printf("%s: %zu samples, mean %.5f max %.5f deg, %zu over 0.01 deg, %zu signs differ, %zu split "
                "mismatches, %zu zero-length references (%zu matched)\n",
                c.name, total.samples, total.meanDegrees, total.maxDegrees, total.overTolerance, total.signDiffers,
                total.splitMismatches, total.zeroReference, total.zeroMatched);
    return total;
}

class MikkTSpaceReference : public ::testing::TestWithParam<ReferenceCase> {};

TEST_P(MikkTSpaceReference, EveryCornerMatchesTheReference) {
    const ReferenceCase& c = GetParam();
    const test::TangentComparison r = compareFile(c, load(c.input, c.inputHasTangents));
    RecordProperty("samples", std::to_string(r.samples));
    RecordProperty("max_deg", std::to_string(r.maxDegrees));
    EXPECT_TRUE(r.comparable);
    EXPECT_EQ(r.samples, c.corners) << "corners compared (was: any number above 0)";
    EXPECT_EQ(r.positionMismatches, 0u);
    EXPECT_EQ(r.overTolerance, 0u) << "max " << r.maxDegrees << " deg";
    EXPECT_EQ(r.signDiffers, 0u);
    EXPECT_EQ(r.splitMismatches, 0u);
    EXPECT_EQ(r.zeroMatched, r.zeroReference);
}

// Must-fail twin: the per-vertex average builder (the default before MikkTSpace) on the same inputs. Its
// measured worst differences (mikktspace_reference/README.md): 0.98 deg on the Khronos models, 177 deg at
// the fan apexes, 57 % of signs against the winding, 12 deg at sharp features, 159 deg and 12 % of signs on
// degenerate uvs, 180 deg at the mirror centre, 17.6 deg on the displaced sphere. test_lights' flat
// faces it gets right: there the twin below it shares with every file has to do.
class PerVertexAverageDiffers : public ::testing::TestWithParam<ReferenceCase> {};

TEST_P(PerVertexAverageDiffers, MustFailTwinThePerVertexAverageDiffers) {
    const ReferenceCase& c = GetParam();
    const test::TangentComparison r = compareFile(c, load(c.input, c.inputHasTangents, TangentRule::PerVertexAverage));
    EXPECT_TRUE(r.maxDegrees > 0.5 || r.signDiffers > 0) << "max " << r.maxDegrees << " deg";
    EXPECT_FALSE(r.matches());
}

// Must-fail twin: MikkTSpace fed the raw v instead of 1 - v (three.js' convention before it negates w),
// rebuilt on the reference's own geometry (which welds back to the input): every sign differs where a
// triangle has uv area.
TEST_P(MikkTSpaceReference, MustFailTwinTheRawVFlipsTheSigns) {
    const ReferenceCase& c = GetParam();
    const GltfScene reference = load(std::string("mikktspace_reference/") + c.reference, false);
    std::size_t samples = 0, flipped = 0;
    for (const GltfPrimitive& p : reference.primitives) {
        Mesh raw = *p.mesh;
        buildMikkTSpaceFrames(raw, {.uvOrigin = UvOrigin::BottomLeft});
        const test::TangentComparison r = test::compareCorners(raw, *p.mesh, 0.01);
        samples += r.samples, flipped += r.signDiffers;
    }
    ASSERT_GT(samples, 0u);
    // Measured: every sample but those of degenerate_uv's zero-area corners (where the raw v keeps w).
    EXPECT_GT(double(flipped) / double(samples), 0.85) << flipped << " of " << samples;
}

INSTANTIATE_TEST_SUITE_P(Files, MikkTSpaceReference, ::testing::ValuesIn(kCases),
                         [](const auto& tested) { return std::string(tested.param.name); });

std::vector<ReferenceCase> allButFlatFaces() {
    std::vector<ReferenceCase> cases;
    for (const ReferenceCase& c : kCases)
        if (std::string(c.name) != "test_lights") cases.push_back(c);
    return cases;
}
INSTANTIATE_TEST_SUITE_P(Files, PerVertexAverageDiffers, ::testing::ValuesIn(allButFlatFaces()),
                         [](const auto& tested) { return std::string(tested.param.name); });

} // namespace
} // namespace wrinkle::io
