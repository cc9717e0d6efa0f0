// The MikkTSpace builder (core/mikktspace.h) on hand-made meshes whose frames the reference implementation
// gave (mmikk/MikkTSpace @3e895b4, genTangSpaceDefault fed (u, 1 - v), run by hand outside this repository
// on exactly these floats; the values are its output as printed with %.9g), and on random meshes where the
// SIMD path must agree with the exact path and 8 lanes with 4. Each comparison has a twin that runs real
// code the wrong way: the per-vertex average builder, or MikkTSpace fed the raw v.
#include "core/cpu_features.h"
#include "core/error.h"
#include "core/mikktspace.h"
#include "core/procedural.h"
#include "core/tangent_frames.h"
#include "core_test_util.h"
#include "support/test_env.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <random>

namespace wrinkle {
namespace {

using test::near;

Vertex at(glm::vec3 p, glm::vec2 uv, glm::vec3 n = {0, 0, 1}) { return Vertex{p, n, uv, glm::vec4(0.0f)}; }

Mesh meshOf(std::vector<Vertex> vertices, std::vector<std::uint32_t> indices) {
    Mesh mesh;
    mesh.vertices = std::move(vertices);
    mesh.indices = std::move(indices);
    mesh.hasTangents = false;
    return mesh;
}

glm::vec4 cornerFrame(const Mesh& mesh, std::size_t corner) { return mesh.vertices.at(mesh.indices.at(corner)).tangent; }

// Every corner's frame against the reference's, within 1e-5 (the reference prints 9 digits).
::testing::AssertionResult cornersMatch(const Mesh& mesh, const std::vector<glm::vec4>& reference) {
    if (mesh.indices.size() != reference.size()) return ::testing::AssertionFailure() << "corner count";
    for (std::size_t c = 0; c < reference.size(); ++c) {
        auto r = near(cornerFrame(mesh, c), reference[c], 1e-5f);
        if (!r) return r << " at corner " << c;
    }
    return ::testing::AssertionSuccess();
}

Mesh builtMikk(Mesh mesh, MikkTSpaceOptions options = {}) {
    buildMikkTSpaceFrames(mesh, options);
    return mesh;
}
Mesh builtPerVertex(Mesh mesh) {
    buildTangentFrames(mesh);
    return mesh;
}

// A flat disc of 4 wedges around a centre, uv polar (u around, v outward) with the u = 0 / 1 seam split:
// all four wedges are one group at the centre, but opposite wedges' tangents are exactly opposite, so the
// reference gives each wedge's centre corner the frame of its own subgroup (itself and its two neighbours).
Mesh oppositeDisc() {
    std::vector<Vertex> v = {at({0, 0, 0}, {0.5f, 0.0f})};
    const float ring[5][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}};
    for (int i = 0; i < 5; ++i)
        v.push_back(at({ring[i][0], ring[i][1], 0}, {float(i) / 4.0f, 1.0f}));
    return meshOf(v, {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5});
}

TEST(MikkTSpace, ExactlyOppositeTangentsInOneGroupMakeSubgroups) {
    const float h = 0.707106769f;
    const std::vector<glm::vec4> reference = {{-h, h, 0, 1},  {-h, h, 0, 1},  {-1, 0, 0, 1}, {-h, -h, 0, 1},
                                              {-1, 0, 0, 1},  {0, -1, 0, 1},  {h, -h, 0, 1}, {0, -1, 0, 1},
                                              {1, 0, 0, 1},   {h, h, 0, 1},   {1, 0, 0, 1},  {h, h, 0, 1}};
    Mesh mesh = oppositeDisc();
    const MikkTSpaceStats stats = buildMikkTSpaceFrames(mesh);
    EXPECT_TRUE(cornersMatch(mesh, reference));
    EXPECT_EQ(stats.splitVertices, 3u); // the centre gets four frames
    EXPECT_GE(stats.exactVertices, 1u);
    // Must-fail twin: the per-vertex average gives the centre one frame.
    EXPECT_FALSE(cornersMatch(builtPerVertex(oppositeDisc()), reference));
}

TEST(MikkTSpace, AFanOfThousandsOfOppositeWedgesStaysLinear) {
    // The same disc with 20,000 wedges: each centre corner's subgroup leaves out its opposite wedge, found
    // through the members sorted by direction (a quadratic search took minutes). Checked by hand against
    // the reference for 300 and 1,000 wedges: max 0.00001 deg, equal signs.
    const int n = 20000;
    std::vector<Vertex> v = {at({0, 0, 0}, {0.5f, 0.0f})};
    for (int i = 0; i <= n; ++i) {
        const float a = i == n ? 0.0f : 6.28318530718f * float(i) / float(n);
        v.push_back(at({std::cos(a), std::sin(a), 0}, {float(i) / float(n), 1.0f}));
    }
    std::vector<std::uint32_t> indices;
    for (int i = 0; i < n; ++i)
        indices.insert(indices.end(), {0u, std::uint32_t(1 + i), std::uint32_t(2 + i)});
    Mesh mesh = meshOf(v, indices);
    const MikkTSpaceStats stats = buildMikkTSpaceFrames(mesh);
    EXPECT_GT(stats.splitVertices, std::size_t(n / 4)); // measured 8,545: the centre gets thousands of frames
    EXPECT_TRUE(test::validFrames(mesh));
    // (Where a wedge has no exact opposite its subgroup is the whole disc, whose sum is the rounding left of
    // wedges cancelling all round: the reference's order decides that direction, and only the reference.)
}

TEST(MikkTSpace, ACornerOfZeroAngleAloneGetsAZeroTangent) {
    // Vertex 0's two edges project onto one line in the plane of its normal: corner angle 0.
    auto sliver = [] { return meshOf({at({0, 0, 0}, {0, 0}), at({1, 0, 0}, {1, 0}), at({1, 0, 1}, {1, -1})}, {0, 1, 2}); };
    const std::vector<glm::vec4> reference = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}};
    Mesh mesh = sliver();
    EXPECT_EQ(buildMikkTSpaceFrames(mesh).zeroTangents, 1u);
    EXPECT_TRUE(cornersMatch(mesh, reference));
    EXPECT_EQ(glm::length(glm::vec3(cornerFrame(mesh, 0))), 0.0f); // zero, not small
    EXPECT_FALSE(cornersMatch(builtPerVertex(sliver()), reference)); // twin: a unit tangent there
}

TEST(MikkTSpace, ACornerNoGroupReachesKeepsTheReferencesInitialFrame) {
    auto flat = [] {
        return meshOf({at({0, 0, 0}, {0.3f, 0.3f}), at({1, 0, 0}, {0.3f, 0.3f}), at({0, 1, 0}, {0.3f, 0.3f})}, {0, 1, 2});
    };
    const std::vector<glm::vec4> reference(3, glm::vec4(1, 0, 0, -1)); // (1, 0, 0), w = -1, whatever N
    Mesh mesh = flat();
    const MikkTSpaceStats stats = buildMikkTSpaceFrames(mesh);
    EXPECT_TRUE(cornersMatch(mesh, reference));
    EXPECT_EQ(stats.groupWithAnyTriangles, 1u);
    EXPECT_EQ(stats.unreachedCorners, 3u);
    EXPECT_FALSE(cornersMatch(builtPerVertex(flat()), reference)); // twin: w = +1 fallback frames
}

TEST(MikkTSpace, DegenerateTrianglesCopyTheFirstGoodCornerOfTheirVertex) {
    // Triangle 1 has two corners at one position: its corner at vertex 0 copies triangle 0's; vertex 3 has
    // no good corner, nor has triangle 2 (one point three times).
    auto mesh = [] {
        return meshOf({at({0, 0, 0}, {0, 0}), at({1, 0, 0}, {1, 0}), at({0, 1, 0}, {0, -1}), at({-1, 0, 0}, {-1, 0}),
                       at({2, 2, 0}, {0.2f, 0.7f})},
                      {0, 1, 2, 0, 3, 3, 4, 4, 4});
    };
    const glm::vec4 good(1, 0, 0, 1), initial(1, 0, 0, -1);
    const std::vector<glm::vec4> reference = {good, good, good, good, initial, initial, initial, initial, initial};
    Mesh built = mesh();
    const MikkTSpaceStats stats = buildMikkTSpaceFrames(built);
    EXPECT_TRUE(cornersMatch(built, reference));
    EXPECT_EQ(stats.degenerateTriangles, 2u);
    EXPECT_EQ(stats.unreachedCorners, 5u); // the corners at vertices 3 and 4
    EXPECT_EQ(stats.splitVertices, 0u);    // each vertex keeps one frame
    EXPECT_FALSE(cornersMatch(builtPerVertex(mesh()), reference));
}

// A strip whose two halves use separate copies of the middle column (same position, normal and uv): the
// reference welds them, so both copies get the frame of the whole fan.
Mesh twinColumn() {
    return meshOf({at({-1, 0, 0}, {0, 1}), at({0, 0, 0}, {0.5f, 1}), at({0, 1, 0}, {0.5f, 0}), at({-1, 1, 0}, {0, 0}),
                   at({0, 0, 0}, {0.5f, 1}), at({0, 1, 0}, {0.5f, 0}), at({1, 0.5f, 0}, {1, 1}), at({1, 1.5f, 0}, {1, 0})},
                  {0, 1, 2, 0, 2, 3, 4, 6, 7, 4, 7, 5});
}

TEST(MikkTSpace, VerticesEqualInPositionNormalAndUvAreWelded) {
    const glm::vec4 x(1, 0, 0, 1), low(0.98181963f, 0.189816043f, 0, 1), high(0.965828836f, 0.259180576f, 0, 1),
        lean(0.89442718f, 0.44721359f, 0, 1);
    const std::vector<glm::vec4> reference = {x, low, high, x, high, x, low, lean, lean, low, lean, high};
    EXPECT_TRUE(cornersMatch(builtMikk(twinColumn()), reference));
    EXPECT_FALSE(cornersMatch(builtPerVertex(twinColumn()), reference)); // twin: each copy its own half
}

// Random meshes: grids with perturbed, mirrored and coarse uvs, reversed and degenerate triangles, twins;
// and soups with repeated and coarse everything.
Mesh randomMesh(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    auto chance = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng) == 0; };
    Mesh mesh;
    mesh.hasTangents = false;
    if (chance(2)) {
        const int w = 2 + int(rng() % 10), h = 2 + int(rng() % 10);
        const bool clean = chance(2); // no extra triangles, twins or coarse uvs: mostly simple vertices
        const bool mirrored = chance(3), coarse = !clean && chance(4);
        for (int j = 0; j <= h; ++j)
            for (int i = 0; i <= w; ++i) {
                const float x = float(i) / float(w), y = float(j) / float(h);
                Vertex v = at({x, y, 0.2f * std::sin(7.0f * x + 3.0f * y)},
                              {mirrored ? std::abs(x - 0.5f) : x, y}, glm::normalize(glm::vec3(0.3f * unit(rng), 0.3f * unit(rng), 1)));
                if (chance(5)) v.uv += 0.05f * glm::vec2(unit(rng), unit(rng));
                if (coarse) v.uv = glm::round(v.uv * 4.0f) / 4.0f;
                mesh.vertices.push_back(v);
            }
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                const auto a = std::uint32_t(j * (w + 1) + i), b = a + 1, c = a + std::uint32_t(w) + 1, d = c + 1;
                mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
                if (!clean && chance(30)) mesh.indices.insert(mesh.indices.end(), {a, b, c});
                if (!clean && chance(40)) mesh.indices.insert(mesh.indices.end(), {a, a, d});
            }
        for (int t = !clean && chance(3) ? int(rng() % 6) : 0; t > 0; --t) {
            const auto v = std::uint32_t(rng() % mesh.vertices.size());
            mesh.vertices.push_back(mesh.vertices[v]);
            for (std::uint32_t& i : mesh.indices)
                if (i == v && chance(2)) i = std::uint32_t(mesh.vertices.size() - 1);
        }
        return mesh;
    }
    const int n = 3 + int(rng() % 30);
    for (int i = 0; i < n; ++i) {
        Vertex v = at({unit(rng), unit(rng), unit(rng)}, {0.5f + 0.5f * unit(rng), 0.5f + 0.5f * unit(rng)},
                      glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng) + 0.01f)));
        if (chance(5)) v.position = glm::round(v.position);
        if (chance(3)) v.uv = glm::round(v.uv * 2.0f) / 2.0f;
        mesh.vertices.push_back(v);
    }
    for (int i = 3 * (1 + int(rng() % 60)); i > 0; --i)
        mesh.indices.push_back(std::uint32_t(rng() % std::uint32_t(n)));
    return mesh;
}

// In double: float acos cannot resolve angles below 0.02 deg (acos(0.99999994f) is 0.0198 deg).
float angleDegrees(glm::vec3 a, glm::vec3 b) {
    const glm::dvec3 x = glm::normalize(glm::dvec3(a)), y = glm::normalize(glm::dvec3(b));
    return float(glm::degrees(std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y))));
}

// Largest angle between the frames of corresponding corners (w must be equal), or 180 where not.
float worstCornerAngle(const Mesh& a, const Mesh& b) {
    float worst = 0.0f;
    for (std::size_t c = 0; c < a.indices.size(); ++c) {
        const glm::vec4 x = cornerFrame(a, c), y = cornerFrame(b, c);
        if (x.w != y.w) return 180.0f;
        const float lx = glm::length(glm::vec3(x)), ly = glm::length(glm::vec3(y));
        if (lx == 0.0f || ly == 0.0f) {
            if (lx != ly) return 180.0f;
            continue;
        }
        worst = std::max(worst, angleDegrees(glm::vec3(x), glm::vec3(y)));
    }
    return worst;
}

TEST(MikkTSpace, TheSimdPathAgreesWithTheReferenceRulesEverywhere) {
    std::mt19937 rng(20261216);
    std::size_t fast = 0, corners = 0;
    float worst = 0.0f;
    for (int trial = 0; trial < 600; ++trial) {
        const Mesh input = randomMesh(rng);
        Mesh simd = input, exact = input;
        const MikkTSpaceStats s = buildMikkTSpaceFrames(simd);
        const MikkTSpaceStats e = buildMikkTSpaceFrames(exact, {.exactEverywhere = true});
        ASSERT_EQ(simd.indices, exact.indices) << trial; // the same splits, numbered alike
        ASSERT_EQ(simd.vertices.size(), exact.vertices.size()) << trial;
        const float angle = worstCornerAngle(simd, exact);
        EXPECT_LT(angle, 0.001f) << "trial " << trial;
        worst = std::max(worst, angle);
        fast += e.exactVertices - s.exactVertices;
        corners += input.indices.size();
    }
    std::printf("SIMD vs exact: worst %.6f deg over %zu corners, %zu vertices framed by the SIMD sum\n",
                double(worst), corners, fast);
    EXPECT_LT(worst, 0.001f); // measured 0.00004 deg (the SIMD path's approximations)
    EXPECT_GT(fast, 3000u);   // the SIMD path did frame many vertices
}

TEST(MikkTSpace, MustFailTwinTheRawVFlipsEverySign) {
    // MikkTSpace fed (u, v) instead of (u, 1 - v), as three.js does without negating w after.
    Mesh sphere = makeUvSphere(16, 8), raw = sphere;
    buildMikkTSpaceFrames(sphere);
    buildMikkTSpaceFrames(raw, {.uvOrigin = UvOrigin::BottomLeft});
    std::size_t flipped = 0;
    for (std::size_t c = 0; c < sphere.indices.size(); ++c)
        flipped += cornerFrame(sphere, c).w != cornerFrame(raw, c).w;
    EXPECT_EQ(flipped, sphere.indices.size());
    EXPECT_EQ(worstCornerAngle(sphere, raw), 180.0f);
}

TEST(MikkTSpace, EightAndFourLanesGiveTheSameBits) {
    std::mt19937 rng(7);
    std::size_t vertices = 0, exact = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const Mesh input = randomMesh(rng);
        Mesh wide = input, four = input;
        exact += buildMikkTSpaceFrames(wide).exactVertices;
        vertices += input.vertices.size();
        buildMikkTSpaceFrames(four, {.widestSimd = false});
        ASSERT_EQ(wide.indices, four.indices) << trial;
        ASSERT_EQ(wide.vertices.size(), four.vertices.size()) << trial;
        ASSERT_EQ(std::memcmp(wide.vertices.data(), four.vertices.data(), wide.vertices.size() * sizeof(Vertex)), 0)
            << trial;
    }
    // The lanes only matter for vertices the SIMD pass frames: most must go that way, or this compares the
    // exact path with itself (measured 6745 of 10901).
    std::printf("SIMD pass framed %zu of %zu vertices\n", vertices - exact, vertices);
    EXPECT_GT(vertices - exact, vertices / 2);
    // What was compared, in the test's output: without AVX2 both builds take the 4-lane path.
    const char* compared = cpuHasAvx2() ? "8 lanes (AVX2) against 4" : "4 lanes against 4: no AVX2, determinism only";
    RecordProperty("lanes_compared", compared);
    std::printf("lane passes compared: %s\n", compared);
}

TEST(MikkTSpace, ScratchBuffersKeptAcrossBuildsChangeNothing) {
    std::mt19937 rng(11);
    MikkTSpaceScratch scratch;
    for (int trial = 0; trial < 100; ++trial) {
        const Mesh input = randomMesh(rng);
        Mesh fresh = input, reused = input;
        buildMikkTSpaceFrames(fresh);
        buildMikkTSpaceFrames(reused, {}, &scratch);
        ASSERT_EQ(fresh.indices, reused.indices) << trial;
        ASSERT_EQ(std::memcmp(fresh.vertices.data(), reused.vertices.data(), fresh.vertices.size() * sizeof(Vertex)), 0)
            << trial;
    }
}

TEST(MikkTSpace, ProceduralMeshesGetTheAnalyticTangentAndNeedNoExactPath) {
    Mesh sphere = makeUvSphere(64, 32), plane = makePlane(8);
    const std::size_t vertices = sphere.vertices.size();
    const MikkTSpaceStats stats = buildMikkTSpaceFrames(sphere);
    EXPECT_EQ(stats.exactVertices, 0u);
    EXPECT_EQ(stats.splitVertices, 0u);
    EXPECT_EQ(sphere.vertices.size(), vertices);
    EXPECT_TRUE(test::validFrames(sphere));
    buildMikkTSpaceFrames(plane);
    for (const Vertex& v : plane.vertices)
        EXPECT_TRUE(near(v.tangent, glm::vec4(1, 0, 0, 1), 1e-5f));
}

TEST(MikkTSpace, BadInputThrowsAndLeavesTheMeshAlone) {
    Mesh mesh = makePlane(2);
    mesh.indices.back() = std::uint32_t(mesh.vertices.size());
    const Mesh before = mesh;
    EXPECT_NE(test::errorOf([&] { buildMikkTSpaceFrames(mesh); }).find("out of range"), std::string::npos);
    EXPECT_EQ(mesh.indices, before.indices);
    EXPECT_EQ(mesh.vertices.size(), before.vertices.size());
    mesh.indices.pop_back();
    EXPECT_NE(test::errorOf([&] { buildMikkTSpaceFrames(mesh); }).find("multiple of 3"), std::string::npos);
    Mesh fine = makePlane(2); // twin: the same mesh with every index in range
    EXPECT_NO_THROW(buildMikkTSpaceFrames(fine));
}

TEST(MikkTSpace, MeshesWithoutUvsOrCornersGetPerpendicularFrames) {
    Mesh noUvs = makePlane(2);
    noUvs.hasUvs = false;
    buildMikkTSpaceFrames(noUvs);
    EXPECT_TRUE(test::validFrames(noUvs));
    Mesh unused = makePlane(1);
    unused.vertices.push_back(at({5, 5, 5}, {0, 0}, glm::normalize(glm::vec3(1, 2, 3))));
    buildMikkTSpaceFrames(unused);
    EXPECT_TRUE(test::validFrames(unused)); // the unused vertex included
    Mesh empty;
    EXPECT_NO_THROW(buildMikkTSpaceFrames(empty));
}

} // namespace
} // namespace wrinkle
