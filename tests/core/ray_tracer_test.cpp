// The CPU ray tracer (core/ray_tracer.h) and its SAH BVH: traversal against brute force, the Whitted image
// against the analytic ray-cast sphere of reference_renderer.h (a second, independent intersection and
// shading path), shadows against a hand-placed occluder. Each comparison has a twin that runs the real code
// the wrong way.
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/procedural.h"
#include "core/ray_tracer.h"
#include "core/reference_renderer.h"

namespace wrinkle::test {
namespace {

void addMesh(TraceScene& scene, const Mesh& mesh, const glm::mat4& model, const Material& material) {
    auto base = std::uint32_t(scene.vertices.size());
    auto index = std::uint32_t(scene.materials.size());
    TraceMaterial m;
    m.surface = material;
    scene.materials.push_back(m);
    for (const Vertex& v : mesh.vertices) {
        TraceVertex t;
        t.position = model * glm::vec4(v.position, 1.0f);
        t.normal = glm::vec4(glm::normalize(glm::mat3(model) * v.normal), 0.0f);
        t.tangent = glm::vec4(glm::mat3(model) * glm::vec3(v.tangent), v.tangent.w);
        t.uv = glm::vec4(v.uv, 0.0f, 0.0f);
        scene.vertices.push_back(t);
    }
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        scene.triangles.push_back({{base + mesh.indices[i], base + mesh.indices[i + 1], base + mesh.indices[i + 2]}, index});
}

// Every triangle tested: the closest front face by brute force.
std::optional<TraceHit> bruteForce(const TraceScene& scene, const Ray& ray) {
    TraceScene flat = scene;
    flat.bvh.nodes = {BvhNode{glm::vec3(-1e30f), 0, glm::vec3(1e30f), std::int32_t(scene.triangles.size())}};
    return closestHit(flat, ray, 0.0f, 1e30f);
}

float meanAbs(const ImageF& a, const ImageF& b, int& pixels) {
    double sum = 0.0;
    pixels = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (a.at(x, y, 3) == 0.0f || b.at(x, y, 3) == 0.0f) continue; // both must see the surface
            for (int c = 0; c < 3; ++c) sum += std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c)));
            ++pixels;
        }
    return pixels == 0 ? 0.0f : float(sum / (3.0 * pixels));
}

} // namespace

TEST(Bvh, EveryTriangleLivesInExactlyOneLeafInsideEveryBoxOnItsPath) {
    TraceScene scene;
    addMesh(scene, makeTorus(48, 24), glm::mat4(1.0f), Material{});
    buildTraceBvh(scene);
    std::vector<int> seen(scene.triangles.size(), 0);
    std::vector<std::pair<int, int>> stack{{0, -1}};
    while (!stack.empty()) {
        auto [index, parent] = stack.back();
        stack.pop_back();
        const BvhNode& n = scene.bvh.nodes[std::size_t(index)];
        if (parent >= 0) {
            const BvhNode& p = scene.bvh.nodes[std::size_t(parent)];
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(n.min, p.min)) && glm::all(glm::lessThanEqual(n.max, p.max)));
        }
        if (n.count > 0) {
            for (int i = n.first; i < n.first + n.count; ++i) {
                ++seen[std::size_t(i)];
                for (std::uint32_t v : scene.triangles[std::size_t(i)].v) {
                    glm::vec3 p(scene.vertices[v].position);
                    EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, n.min)) && glm::all(glm::lessThanEqual(p, n.max)));
                }
            }
        } else {
            stack.push_back({n.first, index});
            stack.push_back({n.first + 1, index});
        }
    }
    for (int count : seen) EXPECT_EQ(count, 1);
    EXPECT_LE(scene.bvh.depth, kBvhMaxDepth);
    // The SAH tree against the root as one leaf: cost per ray in triangle tests, area-weighted.
    float cost = sahCost(scene.bvh);
    std::printf("torus %zu triangles: SAH cost %.1f, depth %d, %zu nodes\n", scene.triangles.size(), cost,
                scene.bvh.depth, scene.bvh.nodes.size());
    EXPECT_LT(cost, 0.02f * float(scene.triangles.size())); // measured 28.0 of 2304 triangles (1.2 %)
}

TEST(Bvh, TraversalFindsTheBruteForceHitOnRandomRays) {
    TraceScene scene;
    addMesh(scene, makeTorus(32, 16), glm::mat4(1.0f), Material{});
    addMesh(scene, makeCube(0.3f), glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0.1f, 0.9f)), Material{});
    buildTraceBvh(scene);
    // The twin: the tree with the triangles left in the caller's order (the reorder forgotten).
    TraceScene unordered = scene;
    unordered.triangles.clear();
    std::vector<TraceTriangle> original(scene.triangles.size());
    for (std::size_t i = 0; i < scene.triangles.size(); ++i) original[scene.bvh.triangleOrder[i]] = scene.triangles[i];
    unordered.triangles = original;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int hits = 0, agree = 0, twinAgree = 0;
    const int rays = 2000;
    for (int i = 0; i < rays; ++i) {
        glm::vec3 origin = 3.0f * glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        glm::vec3 target = 0.8f * glm::vec3(u(rng), u(rng), u(rng));
        Ray ray{origin, glm::normalize(target - origin)};
        auto expected = bruteForce(scene, ray);
        auto actual = closestHit(scene, ray, 0.0f, 1e30f);
        auto twin = closestHit(unordered, ray, 0.0f, 1e30f);
        auto same = [&](const std::optional<TraceHit>& a) {
            return a.has_value() == expected.has_value() && (!a || std::abs(a->t - expected->t) < 1e-5f);
        };
        hits += expected.has_value();
        agree += same(actual);
        twinAgree += same(twin);
        EXPECT_EQ(anyHit(scene, ray, 0.0f, 1e30f), expected.has_value());
    }
    std::printf("%d of %d rays hit; the unordered twin agrees on %d\n", hits, rays, twinAgree);
    EXPECT_GT(hits, 1200); // measured 1,351
    EXPECT_EQ(agree, rays);
    EXPECT_LT(twinAgree, rays / 2) << "the unordered twin found the same hits"; // measured 658
}

// The traced tessellated sphere against the exact ray-cast sphere of the reference renderer: a different
// intersection (analytic) and the shading of brdf.h, worked independently of the TraceScene path.
TEST(RayTracer, TessellatedSphereConvergesToTheAnalyticSphere) {
    ReferenceView view;
    view.camera.eye = {0.4f, 0.7f, 3.4f};
    view.width = view.height = 96;
    view.light.position = {2.0f, 2.5f, 3.0f};
    view.light.radiance = glm::vec3(2.2f);
    view.material.baseColor = {0.6f, 0.45f, 0.3f};
    ImageF exact = renderReferenceSphere(view, AnalyticSphere{});
    TraceScene scene;
    scene.camera = view.camera;
    scene.ambient = view.light.ambient;
    scene.lights = {TraceLight{view.light.position, view.light.radiance}};
    addMesh(scene, makeUvSphere(256, 128), glm::mat4(1.0f), view.material);
    buildTraceBvh(scene);
    TraceOptions options;
    options.bounces = 0; // a lone sphere: mirror rays only see the background
    int pixels = 0;
    float error = meanAbs(traceImage(scene, view.width, view.height, options), exact, pixels);
    std::printf("traced 256x128 sphere vs the analytic one: mean %.5f over %d px\n", error, pixels);
    EXPECT_GT(pixels, 4500);           // measured 4,864
    EXPECT_LT(error, 0.0001f) << error; // measured 0.00005 (linear units; the facets of 256 x 128)
    // The twin: the other BRDF, the real code asked the wrong way.
    options.brdf = Brdf::CookTorrance;
    float twin = meanAbs(traceImage(scene, view.width, view.height, options), exact, pixels);
    std::printf("  twin (Cook-Torrance against Blinn-Phong): %.5f\n", twin);
    EXPECT_GT(twin, 0.04f) << twin; // measured 0.079
}

// A unit quad on the floor and a small square held above it, the light straight above: the square's shadow
// falls where the ray tracer says, worked by hand (similar triangles), and is absent with shadows off.
TEST(RayTracer, HardShadowFallsWhereSimilarTrianglesPutIt) {
    TraceScene scene;
    Material m;
    m.specular = 0.0f;
    addMesh(scene, makePlane(1, 4.0f), glm::mat4(1.0f), m); // z = 0, facing +z
    // A square of side 0.5 at height 1, centred on the axis; the light at height 4: shadow side 0.5 * 4/3.
    glm::mat4 up = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    addMesh(scene, makePlane(1, 0.5f), up, m);
    scene.lights = {TraceLight{{0.0f, 0.0f, 4.0f}, glm::vec3(1.0f)}};
    scene.ambient = glm::vec3(0.0f);
    buildTraceBvh(scene);
    TraceOptions options;
    options.bounces = 0;
    float half = 0.25f * 4.0f / 3.0f; // 0.3333
    auto lit = [&](float x, const TraceOptions& o) {
        Ray down{{x, 0.01f, 0.5f}, {0.0f, 0.0f, -1.0f}}; // below the square, looking at the floor
        return traceRay(scene, down, o).r;
    };
    EXPECT_EQ(lit(half - 0.01f, options), 0.0f);
    EXPECT_GT(lit(half + 0.01f, options), 0.2f);
    options.shadows = false; // the twin: no-shadows lights the umbra
    EXPECT_GT(lit(half - 0.01f, options), 0.2f);
}

} // namespace wrinkle::test
