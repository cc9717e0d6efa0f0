// Per-frame cost of posing an animated glTF scene on the CPU (io/gltf/pose.h: animation sampling, node
// world matrices, morph and skin of positions, normals and tangents): the Khronos Fox (1728 vertices, 24
// joints) and a synthetic 100k-vertex strip skinned to two bones, against its floor measured in the same
// run — one copy of the same vertices (what any re-pose must at least write).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/gltf/loader.h"
#include "io/gltf/pose.h"
#include "support/gltf_rig_files.h"

namespace {

std::filesystem::path assets() {
    const char* dir = std::getenv("WRINKLE_SHARED_ASSETS");
    return dir ? std::filesystem::path(dir) : std::filesystem::path("../shared/assets");
}

void poseLoop(benchmark::State& state, wrinkle::io::GltfScene& scene) {
    float time = 0.0f;
    std::size_t vertices = 0;
    for (const auto& draw : scene.draws) vertices += wrinkle::io::drawnMesh(scene, draw)->vertices.size();
    for (auto _ : state) {
        time += 1.0f / 60.0f;
        wrinkle::io::poseGltfScene(scene, 0, std::fmod(time, 1.0f));
        benchmark::DoNotOptimize(scene.draws.front().posed.get());
    }
    state.counters["Mverts/s"] = benchmark::Counter(double(vertices) * double(state.iterations()) / 1e6,
                                                    benchmark::Counter::kIsRate);
}

void BM_PoseFox(benchmark::State& state) {
    auto scene = wrinkle::io::loadGltf(assets() / "Khronos_Fox/Fox.gltf");
    poseLoop(state, scene);
}
BENCHMARK(BM_PoseFox)->Unit(benchmark::kMicrosecond);

wrinkle::io::GltfScene& strip() {
    static wrinkle::io::GltfScene scene = [] {
        auto dir = std::filesystem::temp_directory_path() / "wrinkle-bench-skinning";
        std::filesystem::create_directories(dir);
        return wrinkle::io::loadGltf(wrinkle::test::writeTwoBoneStrip(dir, "strip", true, 50000)); // 100k vertices
    }();
    return scene;
}

void BM_PoseStrip100k(benchmark::State& state) { poseLoop(state, strip()); }
BENCHMARK(BM_PoseStrip100k)->Unit(benchmark::kMillisecond);

// The floor: copying the posed vertices once, as any CPU re-pose must write them.
void BM_CopyStrip100k(benchmark::State& state) {
    const wrinkle::Mesh& mesh = *strip().draws.front().posed;
    for (auto _ : state) {
        wrinkle::Mesh copy = mesh;
        benchmark::DoNotOptimize(copy.vertices.data());
    }
    state.counters["Mverts/s"] = benchmark::Counter(double(mesh.vertices.size()) * double(state.iterations()) / 1e6,
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CopyStrip100k)->Unit(benchmark::kMillisecond);

} // namespace
