// Per-vertex tangent frames: handedness rule, mirror split, degenerate input, angle weighting, random meshes.
#include "core/corner_accumulation.h"
#include "core/cpu_features.h"
#include "core/error.h"
#include "core/procedural.h"
#include "core/tangent_frames.h"
#include "core/tangent_space.h"
#include "core_test_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <random>

namespace wrinkle {
namespace {

using test::bitangentOf;
using test::near;
using test::validFrames;

Mesh rebuilt(Mesh mesh, TangentFrameOptions options = {}) {
    buildTangentFrames(mesh, options);
    return mesh;
}

Vertex vertexAt(glm::vec3 p, glm::vec2 uv, glm::vec3 n = {0, 0, 1}) {
    return Vertex{p, n, uv, glm::vec4(0.0f)};
}

TEST(TangentFrames, PlaneIsRightHandedWithBitangentTowardTheImageTop) {
    Mesh plane = makePlane(4);
    ASSERT_TRUE(validFrames(plane));
    for (const Vertex& v : plane.vertices) {
        EXPECT_EQ(v.tangent.w, 1.0f);
        EXPECT_TRUE(near(glm::vec3(v.tangent), glm::vec3(1, 0, 0), 1e-5f));
        EXPECT_TRUE(near(bitangentOf(v), glm::vec3(0, 1, 0), 1e-5f));
    }
}

TEST(TangentFrames, TheSlidesOpenGlBitangentOnGltfUvsIsDetected) {
    // Must-fail twin of the test above: B = +dP/dv (uv origin bottom-left) on glTF uvs flips every w, which
    // puts the normal map's +Y at the image's bottom: every bump lit from below.
    Mesh plane = rebuilt(makePlane(4), {.uvOrigin = UvOrigin::BottomLeft});
    for (const Vertex& v : plane.vertices) {
        EXPECT_EQ(v.tangent.w, -1.0f);
        EXPECT_TRUE(near(bitangentOf(v), glm::vec3(0, -1, 0), 1e-5f));
    }
}

TEST(TangentFrames, MirroredStripSplitsTheSeamAndKeepsTheBitangentUp) {
    const int divisions = 6;
    Mesh strip = makeMirroredStrip(divisions);
    Mesh unsplit = makeMirroredStrip(divisions);
    TangentFrameStats stats = buildTangentFrames(unsplit); // the same mesh again: nothing left to split
    EXPECT_EQ(stats.splitVertices, 0u);
    EXPECT_EQ(stats.degenerateTriangles, 0u);
    const std::size_t grid = std::size_t((divisions + 1) * (divisions + 1));
    ASSERT_EQ(strip.vertices.size(), grid + std::size_t(divisions + 1)); // one copy per seam vertex
    ASSERT_TRUE(validFrames(strip));
    for (std::size_t t = 0; t < strip.triangleCount(); ++t) {
        const Vertex* corner[3];
        for (std::size_t k = 0; k < 3; ++k)
            corner[k] = &strip.vertices[strip.indices[3 * t + k]];
        float centreX = (corner[0]->position.x + corner[1]->position.x + corner[2]->position.x) / 3.0f;
        float expectedW = centreX < 0.0f ? 1.0f : -1.0f; // u runs 0 -> 1 on the left, 1 -> 0 on the right
        for (const Vertex* v : corner) {
            EXPECT_EQ(v->tangent.w, expectedW) << "triangle " << t;
            EXPECT_TRUE(near(glm::vec3(v->tangent), glm::vec3(expectedW, 0, 0), 1e-5f));
            EXPECT_TRUE(near(bitangentOf(*v), glm::vec3(0, 1, 0), 1e-5f)); // both halves: +Y is the image top
        }
    }
    for (std::size_t i = grid; i < strip.vertices.size(); ++i)
        EXPECT_EQ(strip.vertices[i].position.x, 0.0f);
}

TEST(TangentFrames, AveragingAcrossTheMirrorSeamWouldCancel) {
    // Why the split exists: at a seam vertex the two halves' unit tangents are +X and -X, their sum ~0.
    Mesh strip = makeMirroredStrip(2);
    glm::vec3 seamSum(0.0f);
    for (std::size_t t = 0; t < strip.triangleCount(); ++t) {
        const Vertex &a = strip.vertices[strip.indices[3 * t]], &b = strip.vertices[strip.indices[3 * t + 1]],
                     &c = strip.vertices[strip.indices[3 * t + 2]];
        bool touchesCentre =
            a.position == glm::vec3(0.0f) || b.position == glm::vec3(0.0f) || c.position == glm::vec3(0.0f);
        if (touchesCentre)
            seamSum += glm::normalize(
                triangleDerivatives(a.position, b.position, c.position, a.uv, b.uv, c.uv).dPdu);
    }
    EXPECT_LT(glm::length(seamSum), 1e-5f);
}

TEST(TangentFrames, DegenerateUvTriangleContributesNothing) {
    Mesh mesh;
    mesh.vertices = {vertexAt({0, 0, 0}, {0, 0}), vertexAt({1, 0, 0}, {1, 0}), vertexAt({0, 1, 0}, {0, -1}),
                     vertexAt({-1, 0, 0}, {0, 0}), vertexAt({0, -1, 0}, {0, 0})};
    mesh.indices = {0, 1, 2, 0, 3, 4}; // the second triangle has one uv at all three corners
    TangentFrameStats stats = buildTangentFrames(mesh);
    EXPECT_EQ(stats.degenerateTriangles, 1u);
    EXPECT_EQ(stats.fallbackVertices, 2u); // vertices 3 and 4 only touch the degenerate triangle
    ASSERT_TRUE(validFrames(mesh));
    EXPECT_TRUE(near(mesh.vertices[0].tangent, glm::vec4(1, 0, 0, 1), 1e-6f)); // the good triangle only
    // Must-fail twin: the unguarded closed form on that triangle is not a number.
    TriangleDerivatives raw = triangleDerivatives({0, 0, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0}, {0, 0}, {0, 0});
    EXPECT_FALSE(std::isfinite(raw.dPdu.x));
}

TEST(TangentFrames, ZeroAreaAndNaNTrianglesContributeNothing) {
    Mesh mesh;
    mesh.vertices = {vertexAt({0, 0, 0}, {0, 0}), vertexAt({1, 0, 0}, {1, 0}), vertexAt({2, 0, 0}, {0, 1}),
                     vertexAt({NAN, 0, 0}, {0.5f, 0.5f})};
    mesh.indices = {0, 1, 2, 0, 1, 1, 0, 1, 3}; // collinear, repeated index, NaN position
    TangentFrameStats stats = buildTangentFrames(mesh);
    EXPECT_EQ(stats.degenerateTriangles, 3u);
    EXPECT_EQ(stats.fallbackVertices, 4u);
    EXPECT_TRUE(validFrames(mesh));
}

TEST(TangentFrames, NoUvsMeansFallbackFramesEverywhere) {
    Mesh mesh = makePlane(2);
    mesh.hasUvs = false;
    TangentFrameStats stats = buildTangentFrames(mesh);
    EXPECT_EQ(stats.degenerateTriangles, mesh.triangleCount());
    EXPECT_EQ(stats.fallbackVertices, mesh.vertices.size());
    EXPECT_TRUE(validFrames(mesh));
}

TEST(TangentFrames, SuppliedTangentsAreKeptOnlyWhenAsked) {
    Mesh supplied = makePlane(1);
    for (Vertex& v : supplied.vertices)
        v.tangent = {0, 1, 0, -1};
    Mesh kept = supplied;
    EXPECT_TRUE(buildTangentFrames(kept, {.keepSuppliedTangents = true}).keptSupplied);
    EXPECT_TRUE(near(kept.vertices[0].tangent, glm::vec4(0, 1, 0, -1), 0.0f));
    Mesh replaced = supplied;
    EXPECT_FALSE(buildTangentFrames(replaced).keptSupplied);
    EXPECT_TRUE(near(replaced.vertices[0].tangent, glm::vec4(1, 0, 0, 1), 1e-6f));
    Mesh absent = supplied;
    absent.hasTangents = false; // nothing to keep: built even when asked to keep
    EXPECT_FALSE(buildTangentFrames(absent, {.keepSuppliedTangents = true}).keptSupplied);
    EXPECT_TRUE(absent.hasTangents);
    EXPECT_TRUE(near(absent.vertices[0].tangent, glm::vec4(1, 0, 0, 1), 1e-6f));
}

TEST(TangentFrames, BadIndicesThrowAndLeaveTheMeshAlone) {
    Mesh mesh = makePlane(1);
    mesh.indices.back() = 99;
    Mesh before = mesh;
    EXPECT_THROW(buildTangentFrames(mesh), Error);
    EXPECT_EQ(mesh.indices, before.indices);
    mesh.indices.pop_back();
    EXPECT_THROW(buildTangentFrames(mesh), Error);
}

TEST(TangentFrames, CornersAreWeightedByTheirAngleAsMikkTSpaceDoes) {
    // Vertex 0 at the origin: triangle A has a right angle there and uv axes aligned with x; triangle B has
    // a 0.395 rad angle and uvs rotated by 60 degrees (still right-handed).
    const float alpha = glm::radians(60.0f);
    auto rotatedUv = [&](glm::vec3 p) {
        return glm::vec2(p.x * std::cos(alpha) + p.y * std::sin(alpha),
                         p.x * std::sin(alpha) - p.y * std::cos(alpha));
    };
    glm::vec3 p3{-1.0f, 0.2f, 0.0f}, p4{-1.0f, -0.2f, 0.0f};
    Mesh mesh;
    mesh.vertices = {vertexAt({0, 0, 0}, {0, 0}), vertexAt({1, 0, 0}, {1, 0}), vertexAt({0, 1, 0}, {0, -1}),
                     vertexAt(p3, rotatedUv(p3)), vertexAt(p4, rotatedUv(p4))};
    mesh.indices = {0, 1, 2, 0, 3, 4};
    buildTangentFrames(mesh);
    float angleB = 2.0f * std::atan(0.2f);
    glm::vec3 tA{1, 0, 0}, tB{std::cos(alpha), std::sin(alpha), 0};
    EXPECT_EQ(mesh.vertices[0].tangent.w, 1.0f);
    glm::vec3 expected = glm::normalize(glm::half_pi<float>() * tA + angleB * tB);
    EXPECT_LT(test::angleDegrees(glm::vec3(mesh.vertices[0].tangent), expected), 0.05f);
    // Must-fail twin: the builder on the same mesh with B's corner opened to a right angle (same uvs'
    // rotation, so the same tB) weights both triangles alike, as an unweighted builder would weight the
    // mesh above: it lands ~19 degrees from the weighted answer.
    Mesh opened = mesh;
    opened.vertices[3] = vertexAt({-1, 1, 0}, rotatedUv({-1, 1, 0}));
    opened.vertices[4] = vertexAt({-1, -1, 0}, rotatedUv({-1, -1, 0}));
    buildTangentFrames(opened);
    EXPECT_GT(test::angleDegrees(glm::vec3(opened.vertices[0].tangent), expected), 10.0f);
}

TEST(TangentFrames, NonUnitNormalsStillGivePerpendicularUnitTangents) {
    Mesh mesh = makePlane(2);
    for (Vertex& v : mesh.vertices)
        v.normal = 3.0f * glm::normalize(glm::vec3(0.2f, 0.1f, 1.0f));
    buildTangentFrames(mesh);
    EXPECT_TRUE(validFrames(mesh));
}

TEST(TangentFrames, AnyPerpendicularIsUnitAndPerpendicularForEveryDirection) {
    std::mt19937 rng(7);
    std::normal_distribution<float> gauss;
    std::vector<glm::vec3> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}};
    for (int i = 0; i < 1000; ++i)
        normals.push_back(glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng))));
    for (glm::vec3 n : normals) {
        glm::vec3 t = anyPerpendicular(n);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-5f);
    }
}

// Random soups: random positions, unit normals, uvs (some snapped to a coarse grid so that collinear and
// repeated uvs happen), random and repeated indices.
Mesh randomMesh(std::mt19937& rng) {
    std::uniform_int_distribution<int> count(1, 40);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::normal_distribution<float> gauss;
    Mesh mesh;
    int vertices = count(rng);
    bool coarseUvs = rng() % 3 == 0;
    for (int i = 0; i < vertices; ++i) {
        glm::vec2 uv{unit(rng), unit(rng)};
        if (coarseUvs) uv = glm::round(uv * 2.0f) / 2.0f;
        glm::vec3 n = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)) + glm::vec3(0, 0, 1e-3f));
        mesh.vertices.push_back(vertexAt({unit(rng), unit(rng), unit(rng)}, uv, n));
    }
    std::uniform_int_distribution<std::uint32_t> index(0, std::uint32_t(vertices - 1));
    int triangles = count(rng) * 2;
    for (int i = 0; i < 3 * triangles; ++i)
        mesh.indices.push_back(index(rng));
    return mesh;
}

TEST(TangentFrames, RandomMeshesAlwaysGetValidFrames) {
    std::mt19937 rng(20240611);
    std::size_t splits = 0, degenerate = 0;
    for (int trial = 0; trial < 500; ++trial) {
        Mesh mesh = randomMesh(rng);
        const Mesh input = mesh;
        TangentFrameStats stats = buildTangentFrames(mesh);
        ASSERT_TRUE(validFrames(mesh)) << "trial " << trial;
        ASSERT_EQ(mesh.vertices.size(), input.vertices.size() + stats.splitVertices);
        ASSERT_EQ(mesh.indices.size(), input.indices.size());
        for (std::size_t i = 0; i < mesh.indices.size(); ++i) { // a rewritten index points at a faithful copy
            const Vertex &now = mesh.vertices[mesh.indices[i]], &was = input.vertices[input.indices[i]];
            ASSERT_EQ(now.position, was.position);
            ASSERT_EQ(now.uv, was.uv);
            ASSERT_EQ(now.normal, was.normal);
        }
        splits += stats.splitVertices;
        degenerate += stats.degenerateTriangles;
    }
    // The soups did exercise both paths: measured 5994 split vertices (bound at half: a new grouping rule may
    // split differently) and 6268 degenerate triangles.
    EXPECT_GT(splits, 3000u);
    EXPECT_GT(degenerate, 5000u);
}

// The 8-lane AVX2 paths (where this CPU has them) and the 4-lane ones every other CPU takes must do the
// same operations in the same order: sums and frames equal bit for bit, over random soups whose triangle
// counts leave short last groups, with degenerate triangles and mirrored corners. (On a CPU without AVX2
// both requests take the 4-lane path and this only checks that it is deterministic.)
TEST(TangentFrames, EightAndFourLanePassesGiveTheSameBits) {
    std::mt19937 rng(7);
    std::size_t left = 0, degenerate = 0;
    for (int trial = 0; trial < 200; ++trial) {
        Mesh mesh = randomMesh(rng);
        for (bool vGrowsUp : {false, true}) {
            CornerSums wide = accumulateCorners(mesh, vGrowsUp, CornerLanes::Eight);
            CornerSums four = accumulateCorners(mesh, vGrowsUp, CornerLanes::Four);
            ASSERT_EQ(wide.degenerateTriangles, four.degenerateTriangles) << trial;
            ASSERT_TRUE(wide.leftCorners == four.leftCorners) << trial;
            ASSERT_EQ(wide.leftHanded.size(), four.leftHanded.size()) << trial;
            ASSERT_TRUE(wide.rightHanded == four.rightHanded) << trial; // the same bytes
            ASSERT_TRUE(wide.leftHanded == four.leftHanded) << trial;
            left += std::size_t(std::count_if(wide.leftCorners.begin(), wide.leftCorners.end(),
                                              [](std::uint8_t c) { return c != 0; }));
            degenerate += wide.degenerateTriangles;
            // The whole builder, vertex pass included.
            TangentFrameOptions options;
            options.uvOrigin = vGrowsUp ? UvOrigin::BottomLeft : UvOrigin::TopLeft;
            Mesh wideMesh = mesh, fourMesh = mesh;
            buildTangentFrames(wideMesh, options);
            options.widestSimd = false;
            buildTangentFrames(fourMesh, options);
            ASSERT_EQ(wideMesh.indices, fourMesh.indices) << trial;
            ASSERT_EQ(wideMesh.vertices.size(), fourMesh.vertices.size()) << trial;
            ASSERT_EQ(std::memcmp(wideMesh.vertices.data(), fourMesh.vertices.data(),
                                  wideMesh.vertices.size() * sizeof(Vertex)),
                      0)
                << trial;
            // Twin: the other uv origin flips every corner's handedness, so the comparison can tell passes apart.
            if (!vGrowsUp && wide.degenerateTriangles < mesh.triangleCount()) {
                CornerSums flipped = accumulateCorners(mesh, true, CornerLanes::Four);
                ASSERT_FALSE(flipped.leftCorners == wide.leftCorners) << trial;
            }
        }
    }
    EXPECT_GT(left, 9000u);       // measured 10474 left-handed corners
    EXPECT_GT(degenerate, 4000u); // measured 4754 degenerate triangles
    // What was compared, in the test's output: without AVX2 both requests take the 4-lane path.
    const char* compared = cpuHasAvx2() ? "8 lanes (AVX2) against 4" : "4 lanes against 4: no AVX2, determinism only";
    RecordProperty("lanes_compared", compared);
    std::printf("lane passes compared: %s\n", compared);
}

TEST(TangentFrames, AnIndexOutOfRangeIsRefusedInFullAndShortGroups) {
    for (int triangles : {8, 9, 13}) {
        Mesh mesh = makePlane(4);
        mesh.indices.resize(3 * std::size_t(triangles));
        for (int bad : {0, triangles - 1}) {
            Mesh broken = mesh;
            broken.indices[3 * std::size_t(bad) + 1] = std::uint32_t(mesh.vertices.size());
            for (CornerLanes lanes : {CornerLanes::Eight, CornerLanes::Four})
                EXPECT_THROW(accumulateCorners(broken, false, lanes), Error) << triangles << " " << bad;
        }
        EXPECT_NO_THROW(accumulateCorners(mesh, false)); // twin: the same mesh with every index in range
    }
}

} // namespace
} // namespace wrinkle
