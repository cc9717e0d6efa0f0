// Tangent frames for ~1M-vertex meshes, one thread: the MikkTSpace builder (core/mikktspace.h, the glTF
// default; issue 15's target >= 20 Mverts/s, splits included) and the per-vertex average builder
// (core/tangent_frames.h, the procedural scenes'). Anchors: a naive accumulate without angle weights or
// splits (BM_NaiveAccumulate below); the reference mikktspace.c itself, which may not live in this
// repository, is measured on the same mesh by scripts/bench_mikktspace.sh (a driver built outside it).
#include "core/mikktspace.h"
#include "core/procedural.h"
#include "core/tangent_frames.h"
#include "core/tangent_space.h"

#include <benchmark/benchmark.h>
#include <cmath>

namespace {

using namespace wrinkle;

constexpr int kGrid = 1000; // 1000 x 1000 quads: ~1M vertices

void reportVertices(benchmark::State& state, const Mesh& mesh) {
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(mesh.vertices.size()));
    state.counters["vertices"] = double(mesh.vertices.size());
}

// The UV sphere has no mirrored uvs: the split's detection runs, nothing is split, the mesh stays the same
// from one iteration to the next, so it is rebuilt in place.
void BM_TangentFrames_UvSphere1M(benchmark::State& state) {
    Mesh sphere = makeUvSphere(kGrid, kGrid);
    for (auto _ : state) {
        TangentFrameStats stats = buildTangentFrames(sphere);
        benchmark::DoNotOptimize(stats);
    }
    reportVertices(state, sphere);
}
BENCHMARK(BM_TangentFrames_UvSphere1M)->Unit(benchmark::kMillisecond);

// MikkTSpace on the same sphere: nothing splits there (seam and pole vertices are separate in the mesh),
// so the mesh stays the same and is rebuilt in place. The kept scratch is a loader's, kept across a file's
// primitives; FreshBuffers allocates them every build (their page faults included).
void mikkTSpaceOnTheSphere(benchmark::State& state, MikkTSpaceOptions options, bool keepBuffers) {
    Mesh sphere = makeUvSphere(kGrid, kGrid);
    MikkTSpaceScratch scratch;
    for (auto _ : state)
        benchmark::DoNotOptimize(buildMikkTSpaceFrames(sphere, options, keepBuffers ? &scratch : nullptr));
    reportVertices(state, sphere);
}
void BM_MikkTSpace_UvSphere1M(benchmark::State& state) { mikkTSpaceOnTheSphere(state, {}, true); }
void BM_MikkTSpace_UvSphere1M_FreshBuffers(benchmark::State& state) { mikkTSpaceOnTheSphere(state, {}, false); }
void BM_MikkTSpace_UvSphere1M_FourLanes(benchmark::State& state) {
    mikkTSpaceOnTheSphere(state, {.widestSimd = false}, true);
}
BENCHMARK(BM_MikkTSpace_UvSphere1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MikkTSpace_UvSphere1M_FreshBuffers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MikkTSpace_UvSphere1M_FourLanes)->Unit(benchmark::kMillisecond);

// The 4-lane path a CPU without AVX2 takes (same bits).
void BM_TangentFrames_UvSphere1M_FourLanes(benchmark::State& state) {
    Mesh sphere = makeUvSphere(kGrid, kGrid);
    TangentFrameOptions options;
    options.widestSimd = false;
    for (auto _ : state) {
        TangentFrameStats stats = buildTangentFrames(sphere, options);
        benchmark::DoNotOptimize(stats);
    }
    reportVertices(state, sphere);
}
BENCHMARK(BM_TangentFrames_UvSphere1M_FourLanes)->Unit(benchmark::kMillisecond);

// A plane whose uv columns mirror with `period` columns: every mirror column is split. The copy of the
// unsplit mesh before each run is not timed.
Mesh mirroredPlane(int period) {
    Mesh mesh = makePlane(kGrid);
    for (Vertex& v : mesh.vertices) {
        float column = std::round(v.uv.x * float(kGrid));
        float phase = std::fmod(column, float(2 * period));
        v.uv.x = (phase <= float(period) ? phase : float(2 * period) - phase) / float(kGrid);
    }
    mesh.hasTangents = false;
    return mesh;
}

void BM_TangentFrames_MirroredPlane1M(benchmark::State& state) {
    const Mesh unsplit = mirroredPlane(int(state.range(0)));
    Mesh mesh;
    std::size_t splits = 0;
    for (auto _ : state) {
        state.PauseTiming();
        mesh = unsplit;
        state.ResumeTiming();
        splits = buildTangentFrames(mesh).splitVertices;
        benchmark::DoNotOptimize(mesh.vertices.data());
    }
    reportVertices(state, unsplit);
    state.counters["split"] = double(splits);
}
// period 500: one mirror seam in the middle (as makeMirroredStrip); period 1: every column mirrors.
BENCHMARK(BM_TangentFrames_MirroredPlane1M)->Arg(500)->Arg(1)->Unit(benchmark::kMillisecond);

// The same for MikkTSpace: a mirror-seam vertex has two groups, so it takes the exact path.
void BM_MikkTSpace_MirroredPlane1M(benchmark::State& state) {
    const Mesh unsplit = mirroredPlane(int(state.range(0)));
    Mesh mesh;
    MikkTSpaceScratch scratch;
    MikkTSpaceStats stats;
    for (auto _ : state) {
        state.PauseTiming();
        mesh = unsplit;
        state.ResumeTiming();
        stats = buildMikkTSpaceFrames(mesh, {}, &scratch);
        benchmark::DoNotOptimize(mesh.vertices.data());
    }
    reportVertices(state, unsplit);
    state.counters["split"] = double(stats.splitVertices);
    state.counters["exact"] = double(stats.exactVertices);
}
BENCHMARK(BM_MikkTSpace_MirroredPlane1M)->Arg(500)->Arg(1)->Unit(benchmark::kMillisecond);

// The anchor: sum unnormalised per-triangle T and B per vertex, Gram-Schmidt, w from the summed B.
// No angle weights, no split, no degenerate guard.
void naiveAccumulate(Mesh& mesh, std::vector<glm::vec3>& t, std::vector<glm::vec3>& b) {
    t.assign(mesh.vertices.size(), glm::vec3(0.0f));
    b.assign(mesh.vertices.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const std::uint32_t i0 = mesh.indices[i], i1 = mesh.indices[i + 1], i2 = mesh.indices[i + 2];
        const Vertex &v0 = mesh.vertices[i0], &v1 = mesh.vertices[i1], &v2 = mesh.vertices[i2];
        TriangleDerivatives d =
            triangleDerivatives(v0.position, v1.position, v2.position, v0.uv, v1.uv, v2.uv);
        for (std::uint32_t v : {i0, i1, i2}) {
            t[v] += d.dPdu;
            b[v] -= d.dPdv;
        }
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        Vertex& vertex = mesh.vertices[v];
        glm::vec3 tangent = glm::normalize(t[v] - vertex.normal * glm::dot(vertex.normal, t[v]));
        float w = glm::dot(glm::cross(vertex.normal, tangent), b[v]) < 0.0f ? -1.0f : 1.0f;
        vertex.tangent = glm::vec4(tangent, w);
    }
}

void BM_NaiveAccumulate_UvSphere1M(benchmark::State& state) {
    Mesh sphere = makeUvSphere(kGrid, kGrid);
    std::vector<glm::vec3> t, b;
    for (auto _ : state) {
        naiveAccumulate(sphere, t, b);
        benchmark::DoNotOptimize(sphere.vertices.data());
    }
    reportVertices(state, sphere);
}
BENCHMARK(BM_NaiveAccumulate_UvSphere1M)->Unit(benchmark::kMillisecond);

} // namespace
