#!/usr/bin/env bash
# The reference MikkTSpace (mmikk/MikkTSpace mikktspace.c) against wrinkle's builders on the same 1M-vertex
# UV sphere, in one process, one thread (Google Benchmark): the speed ratio the README states.
# mikktspace.c may not live in this repository, so this script takes a checkout of it and builds a small
# driver in a scratch folder outside the tree, linking the wrinkle core library of a build:
#   scripts/bench_mikktspace.sh /path/to/MikkTSpace [build dir, default build/release] [benchmark flags...]
# The reference is fed (u, 1 - v) and built as its README was measured: cc -std=c99 -O2 -DNDEBUG.
set -euo pipefail
cd "$(dirname "$0")/.."
mikk="${1:?usage: scripts/bench_mikktspace.sh MIKKTSPACE_DIR [BUILD_DIR] [benchmark flags...]}"
build="${2:-build/release}"
shift $(( $# >= 2 ? 2 : 1 ))
[ -f "$mikk/mikktspace.c" ] || { echo "bench_mikktspace.sh: $mikk has no mikktspace.c" >&2; exit 1; }
[ -f "$build/libwrinkle_core.a" ] || { echo "bench_mikktspace.sh: $build/libwrinkle_core.a missing: build first" >&2; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/wrinkle-mikkbench.XXXXXX")"
trap 'rm -rf "$work"' EXIT

cat > "$work/driver.cpp" <<'EOF'
// The reference and wrinkle's builders on one mesh, per iteration one full build each.
extern "C" {
#include "mikktspace.h"
}
#include "core/mikktspace.h"
#include "core/procedural.h"
#include "core/tangent_frames.h"

#include <benchmark/benchmark.h>
#include <vector>

using namespace wrinkle;

namespace {

struct Context {
    const Mesh* mesh;
    std::vector<float> frames; // per corner: xyz, w
};
Context& of(const SMikkTSpaceContext* c) { return *static_cast<Context*>(c->m_pUserData); }
const Vertex& corner(const SMikkTSpaceContext* c, int face, int k) {
    const Mesh& m = *of(c).mesh;
    return m.vertices[m.indices[3 * std::size_t(face) + std::size_t(k)]];
}
int faces(const SMikkTSpaceContext* c) { return int(of(c).mesh->triangleCount()); }
int cornersOf(const SMikkTSpaceContext*, int) { return 3; }
void position(const SMikkTSpaceContext* c, float out[], int f, int k) {
    const glm::vec3 p = corner(c, f, k).position;
    out[0] = p.x, out[1] = p.y, out[2] = p.z;
}
void normal(const SMikkTSpaceContext* c, float out[], int f, int k) {
    const glm::vec3 n = corner(c, f, k).normal;
    out[0] = n.x, out[1] = n.y, out[2] = n.z;
}
void uv(const SMikkTSpaceContext* c, float out[], int f, int k) {
    out[0] = corner(c, f, k).uv.x, out[1] = 1.0f - corner(c, f, k).uv.y; // glTF's v grows downward
}
void frame(const SMikkTSpaceContext* c, const float t[], float sign, int f, int k) {
    float* out = of(c).frames.data() + 4 * (3 * std::size_t(f) + std::size_t(k));
    out[0] = t[0], out[1] = t[1], out[2] = t[2], out[3] = sign;
}

void reportVertices(benchmark::State& state, const Mesh& mesh) {
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(mesh.vertices.size()));
}

void BM_ReferenceMikkTSpace_UvSphere1M(benchmark::State& state) {
    const Mesh sphere = makeUvSphere(1000, 1000);
    SMikkTSpaceInterface callbacks{};
    callbacks.m_getNumFaces = faces, callbacks.m_getNumVerticesOfFace = cornersOf;
    callbacks.m_getPosition = position, callbacks.m_getNormal = normal, callbacks.m_getTexCoord = uv;
    callbacks.m_setTSpaceBasic = frame;
    for (auto _ : state) {
        Context context{&sphere, std::vector<float>(sphere.indices.size() * 4)};
        SMikkTSpaceContext c{&callbacks, &context};
        benchmark::DoNotOptimize(genTangSpaceDefault(&c));
        benchmark::DoNotOptimize(context.frames.data());
    }
    reportVertices(state, sphere);
}
BENCHMARK(BM_ReferenceMikkTSpace_UvSphere1M)->Unit(benchmark::kMillisecond);

template <typename Build>
void wrinkleOnTheSphere(benchmark::State& state, Build build) {
    Mesh sphere = makeUvSphere(1000, 1000);
    for (auto _ : state)
        build(sphere);
    reportVertices(state, sphere);
}
void BM_Wrinkle_MikkTSpace_UvSphere1M(benchmark::State& state) {
    MikkTSpaceScratch scratch;
    wrinkleOnTheSphere(state, [&](Mesh& m) { benchmark::DoNotOptimize(buildMikkTSpaceFrames(m, {}, &scratch)); });
}
void BM_Wrinkle_MikkTSpace_UvSphere1M_FreshBuffers(benchmark::State& state) {
    wrinkleOnTheSphere(state, [](Mesh& m) { benchmark::DoNotOptimize(buildMikkTSpaceFrames(m)); });
}
void BM_Wrinkle_PerVertexAverage_UvSphere1M(benchmark::State& state) {
    wrinkleOnTheSphere(state, [](Mesh& m) { benchmark::DoNotOptimize(buildTangentFrames(m)); });
}
BENCHMARK(BM_Wrinkle_MikkTSpace_UvSphere1M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Wrinkle_MikkTSpace_UvSphere1M_FreshBuffers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Wrinkle_PerVertexAverage_UvSphere1M)->Unit(benchmark::kMillisecond);

} // namespace
EOF

cc -std=c99 -O2 -DNDEBUG -c "$mikk/mikktspace.c" -I"$mikk" -o "$work/mikktspace.o"
c++ -std=c++20 -O3 -DNDEBUG -ffp-contract=off -DGLM_FORCE_DEPTH_ZERO_TO_ONE -DGLM_FORCE_RADIANS -DGLM_ENABLE_EXPERIMENTAL \
  -I"$mikk" -Isrc "$work/driver.cpp" "$work/mikktspace.o" "$build/libwrinkle_core.a" -lbenchmark -lbenchmark_main \
  -lpthread -o "$work/mikkbench"
"$work/mikkbench" "$@"
