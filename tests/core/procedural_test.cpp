// Procedural meshes: counts, unit normals, winding, seams, handedness, and tangents against dP/du.
#include "core/error.h"
#include "core/procedural.h"
#include "core/tangent_frames.h"
#include "core_test_util.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <gtest/gtest.h>

namespace wrinkle {
namespace {

using test::bitangentOf;
using test::near;
using test::validFrames;

struct MeshCase {
    const char* name;
    std::function<Mesh()> make;
    std::size_t vertices;
    std::size_t triangles;
};

class EveryProceduralMesh : public ::testing::TestWithParam<MeshCase> {};

TEST_P(EveryProceduralMesh, HasTheExpectedCounts) {
    Mesh mesh = GetParam().make();
    EXPECT_EQ(mesh.vertices.size(), GetParam().vertices);
    EXPECT_EQ(mesh.triangleCount(), GetParam().triangles);
    EXPECT_TRUE(mesh.hasUvs);
    EXPECT_TRUE(mesh.hasTangents);
}

TEST_P(EveryProceduralMesh, HasUnitNormalsValidFramesAndNoUnusedVertex) {
    Mesh mesh = GetParam().make();
    ASSERT_TRUE(validFrames(mesh));
    std::vector<bool> used(mesh.vertices.size(), false);
    for (std::uint32_t i : mesh.indices)
        used[i] = true;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        EXPECT_NEAR(glm::length(mesh.vertices[i].normal), 1.0f, 1e-5f);
        EXPECT_TRUE(used[i]) << "vertex " << i;
    }
}

// Every triangle has area and its face normal on the side of its corners' normals.
::testing::AssertionResult windsCounterClockwise(const Mesh& mesh) {
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const Vertex &a = mesh.vertices[mesh.indices[3 * t]], &b = mesh.vertices[mesh.indices[3 * t + 1]],
                     &c = mesh.vertices[mesh.indices[3 * t + 2]];
        glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
        if (!(glm::length(face) > 0.0f)) return ::testing::AssertionFailure() << "triangle " << t << " has no area";
        face = glm::normalize(face);
        for (const Vertex* v : {&a, &b, &c})
            if (!(glm::dot(face, v->normal) > 0.0f))
                return ::testing::AssertionFailure() << "triangle " << t << " winds clockwise";
    }
    return ::testing::AssertionSuccess();
}

TEST_P(EveryProceduralMesh, WindsCounterClockwiseSeenFromOutside) {
    Mesh mesh = GetParam().make();
    EXPECT_TRUE(windsCounterClockwise(mesh));
    // Must-fail twins: the same mesh with its last triangle reversed, and with its normals flipped.
    Mesh reversed = mesh;
    std::swap(reversed.indices[reversed.indices.size() - 2], reversed.indices.back());
    EXPECT_FALSE(windsCounterClockwise(reversed));
    Mesh inward = mesh;
    for (Vertex& v : inward.vertices) v.normal = -v.normal;
    EXPECT_FALSE(windsCounterClockwise(inward));
}

TEST_P(EveryProceduralMesh, RebuildingFindsNothingDegenerateOrMixed) {
    Mesh mesh = GetParam().make();
    TangentFrameStats stats = buildTangentFrames(mesh);
    EXPECT_EQ(stats.degenerateTriangles, 0u);
    EXPECT_EQ(stats.fallbackVertices, 0u);
    EXPECT_EQ(stats.splitVertices, 0u); // the mirrored strip was split when it was made
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, EveryProceduralMesh,
    ::testing::Values(MeshCase{"sphere", [] { return makeUvSphere(16, 8, 2.0f); }, 17 * 7 + 2 * 16,
                               2 * 16 * 7},
                      MeshCase{"coarseSphere", [] { return makeUvSphere(3, 2); }, 4 * 1 + 2 * 3, 2 * 3 * 1},
                      MeshCase{"torus", [] { return makeTorus(12, 6); }, 13 * 7, 2 * 12 * 6},
                      MeshCase{"plane", [] { return makePlane(5); }, 36, 50},
                      MeshCase{"cube", [] { return makeCube(0.5f); }, 24, 12},
                      MeshCase{"mirroredStrip", [] { return makeMirroredStrip(4); }, 25 + 5, 32}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

TEST(Procedural, PlaneSphereTorusAndCubeAreRightHandedEverywhere) {
    for (const Mesh& mesh : {makePlane(3), makeUvSphere(24, 12), makeTorus(24, 12), makeCube()})
        for (const Vertex& v : mesh.vertices)
            ASSERT_EQ(v.tangent.w, 1.0f);
}

TEST(Procedural, CubeFacesHaveTheirOwnUvSquareWithTheImageTopUp) {
    Mesh cube = makeCube(1.0f);
    for (std::size_t face = 0; face < 6; ++face) {
        const Vertex* corners = &cube.vertices[4 * face];
        glm::vec3 top = corners[0].position - corners[2].position; // uv (0,0) minus uv (0,1)
        EXPECT_EQ(corners[0].uv, glm::vec2(0, 0));
        EXPECT_EQ(corners[3].uv, glm::vec2(1, 1));
        for (int k = 0; k < 4; ++k) {
            EXPECT_NEAR(glm::length(corners[k].position), std::sqrt(3.0f), 1e-5f);
            EXPECT_TRUE(near(bitangentOf(corners[k]), glm::normalize(top), 1e-5f)) << "face " << face;
        }
    }
}

TEST(Procedural, SphereFrontPointHasTangentXAndBitangentY) {
    Mesh sphere = makeUvSphere(32, 16, 1.5f);
    bool found = false;
    for (const Vertex& v : sphere.vertices) {
        EXPECT_NEAR(glm::length(v.position), 1.5f, 1e-5f);
        if (v.uv != glm::vec2(0.0f, 0.5f)) continue;
        found = true;
        EXPECT_TRUE(near(v.position, glm::vec3(0, 0, 1.5f), 1e-5f));
        EXPECT_TRUE(near(v.normal, glm::vec3(0, 0, 1), 1e-5f));
        EXPECT_TRUE(near(glm::vec3(v.tangent), glm::vec3(1, 0, 0), 1e-3f));
        EXPECT_TRUE(near(bitangentOf(v), glm::vec3(0, 1, 0), 1e-3f));
    }
    EXPECT_TRUE(found);
}

TEST(Procedural, SeamVerticesAreDuplicatedWithTheirOwnUv) {
    Mesh sphere = makeUvSphere(8, 4);
    const std::size_t stride = 9;
    for (std::size_t ring = 0; ring < 3; ++ring) {
        const Vertex &first = sphere.vertices[ring * stride], &last = sphere.vertices[ring * stride + 8];
        EXPECT_TRUE(near(first.position, last.position, 1e-6f));
        EXPECT_EQ(first.uv.x, 0.0f);
        EXPECT_EQ(last.uv.x, 1.0f);
    }
}

// Angle between each vertex tangent and the analytic dP/du, over vertices whose uv is at least `margin`
// from the seam (u = 0, 1) and, for the sphere, from the poles (v = 0, 1).
struct AngleError {
    float mean = 0.0f;
    float max = 0.0f;
    int count = 0;
};

AngleError tangentErrorAgainst(const Mesh& mesh, float margin, glm::vec3 (*analytic)(glm::vec2)) {
    AngleError e;
    for (const Vertex& v : mesh.vertices) {
        if (v.uv.x < margin || v.uv.x > 1.0f - margin || v.uv.y < margin || v.uv.y > 1.0f - margin) continue;
        float degrees = test::angleDegrees(glm::vec3(v.tangent), analytic(v.uv));
        e.mean += degrees;
        e.max = std::max(e.max, degrees);
        ++e.count;
    }
    e.mean /= float(e.count);
    return e;
}

glm::vec3 sphereDpDu(glm::vec2 uv) {
    float phi = glm::two_pi<float>() * uv.x;
    return {std::cos(phi), 0.0f, -std::sin(phi)};
}
glm::vec3 torusDpDu(glm::vec2 uv) {
    return sphereDpDu(uv);
} // the same longitude direction

// Measures and prints (the numbers go in the note).
AngleError measured(const char* label, const Mesh& mesh, float margin, glm::vec3 (*analytic)(glm::vec2)) {
    AngleError e = tangentErrorAgainst(mesh, margin, analytic);
    std::printf("%s: mean %.5f deg, max %.5f deg over %d vertices\n", label, double(e.mean), double(e.max), e.count);
    return e;
}

// The builder run the wrong way, for the twins: u and v swapped in the mesh (a flipped channel), so its
// T follows dP/dv. Printed like the measurements above; the uvs are put back for the comparison.
AngleError withUvChannelsSwapped(const char* label, Mesh mesh, float margin, glm::vec3 (*analytic)(glm::vec2)) {
    for (Vertex& v : mesh.vertices) v.uv = {v.uv.y, v.uv.x};
    buildTangentFrames(mesh);
    for (Vertex& v : mesh.vertices) v.uv = {v.uv.y, v.uv.x};
    return measured(label, mesh, margin, analytic);
}

TEST(Procedural, SphereTangentsFollowTheAnalyticDpDu) {
    Mesh sphere = makeUvSphere(64, 32);
    AngleError interior =
        measured("sphere 64x32, 2 rings off the poles and seam", sphere, 2.0f / 32.0f, sphereDpDu);
    EXPECT_EQ(interior.count, 1653);
    EXPECT_LT(interior.mean, 0.0005f); // measured 0.00010 deg (float rounding)
    EXPECT_LT(interior.max, 0.04f);    // measured 0.0198 deg
    // Must-fail twin: the builder on the sphere with u and v swapped follows dP/dv, 90 degrees away.
    AngleError twin = withUvChannelsSwapped("twin: sphere with u and v swapped", sphere, 2.0f / 32.0f, sphereDpDu);
    EXPECT_GT(twin.mean, 89.0f); // measured 89.91
}

TEST(Procedural, TorusTangentsFollowTheAnalyticDpDu) {
    Mesh torus = makeTorus(48, 24);
    AngleError interior = measured("torus 48x24, off the seams", torus, 1.0f / 48.0f, torusDpDu);
    EXPECT_EQ(interior.count, 1081);
    EXPECT_LT(interior.mean, 0.001f); // measured 0.00029 deg
    EXPECT_LT(interior.max, 0.04f);   // measured 0.0198 deg
    AngleError twin = withUvChannelsSwapped("twin: torus with u and v swapped", torus, 1.0f / 48.0f, torusDpDu);
    EXPECT_GT(twin.mean, 89.0f); // measured 90.00
    // A seam vertex sees one side only: off by up to half a segment's turn, 360 / 48 / 2 = 3.75 degrees.
    EXPECT_LT(measured("torus 48x24, everywhere", torus, 0.0f, torusDpDu).max, 3.8f); // measured 3.74998
}

TEST(Procedural, BadParametersThrow) {
    EXPECT_THROW(makeUvSphere(2, 8), Error);
    EXPECT_THROW(makeUvSphere(8, 1), Error);
    EXPECT_THROW(makeTorus(8, 8, 0.5f, 0.5f), Error);
    EXPECT_THROW(makePlane(0), Error);
    EXPECT_THROW(makeMirroredStrip(3), Error);
}

} // namespace
} // namespace wrinkle
