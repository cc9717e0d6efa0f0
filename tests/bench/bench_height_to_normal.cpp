// Slide "Normal Mapping": the cost of converting a 4096² 8-bit height map into an 8-bit RGB normal map,
// against the floor of simply writing that much memory (memcpy of the same output size).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/height_to_normal.h"

namespace {

constexpr int kSide = 4096;

// Smooth bumps plus a little per-texel noise: every code path and every gradient size gets exercised.
const wrinkle::Image8& heightMap() {
    static const wrinkle::Image8 image = [] {
        wrinkle::Image8 h(kSide, kSide, 1);
        std::uint32_t state = 12345u;
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) {
                state = state * 1664525u + 1013904223u;
                double smooth = 60.0 * std::sin(x * 0.013) * std::cos(y * 0.021) + 30.0 * std::sin((x + y) * 0.05);
                double noise = double(state >> 28) - 7.5;
                h.at(x, y) = std::uint8_t(std::lround(std::clamp(127.5 + smooth + noise, 0.0, 255.0)));
            }
        return h;
    }();
    return image;
}

void convert(benchmark::State& state, int threads, bool simd,
             wrinkle::GradientLookup lookup = wrinkle::GradientLookup::Auto) {
    const wrinkle::Image8& height = heightMap();
    wrinkle::HeightToNormalOptions options;
    options.threads = threads;
    options.simd = simd;
    options.lookup = lookup;
    wrinkle::Image8 normal = wrinkle::heightToNormal<std::uint8_t>(height, options); // warm: pages mapped
    for (auto _ : state) {
        wrinkle::heightToNormal(height, normal, options);
        benchmark::DoNotOptimize(normal.pixels.data());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(normal.pixels.size()));
    state.counters["Mpixel/s"] = benchmark::Counter(double(state.iterations()) * kSide * kSide / 1e6,
                                                    benchmark::Counter::kIsRate);
}

void BM_HeightToNormal8_AllCores(benchmark::State& state) { convert(state, 0, true); }
void BM_HeightToNormal8_OneThread(benchmark::State& state) { convert(state, 1, true); }
void BM_HeightToNormal8_OneThreadScalar(benchmark::State& state) { convert(state, 1, false); }
// Every texel normalised by the kernel (what sobel, scharr and 16-bit or float input always do).
void BM_HeightToNormal8_AllCoresNoTable(benchmark::State& state) {
    convert(state, 0, true, wrinkle::GradientLookup::Never);
}
void BM_HeightToNormal8_OneThreadNoTable(benchmark::State& state) {
    convert(state, 1, true, wrinkle::GradientLookup::Never);
}

void BM_HeightToNormal8_FreshOutput(benchmark::State& state) { // includes allocating and faulting 48 MiB
    const wrinkle::Image8& height = heightMap();
    for (auto _ : state) {
        wrinkle::Image8 normal = wrinkle::heightToNormal<std::uint8_t>(height, {});
        benchmark::DoNotOptimize(normal.pixels.data());
    }
}

void BM_MemcpyFloor(benchmark::State& state) { // same output size: 4096² RGB bytes
    std::vector<std::uint8_t> source(std::size_t(kSide) * kSide * 3, 7), target(source.size(), 0);
    for (auto _ : state) {
        std::memcpy(target.data(), source.data(), source.size());
        benchmark::DoNotOptimize(target.data());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(target.size()));
}

} // namespace

BENCHMARK(BM_HeightToNormal8_AllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HeightToNormal8_OneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HeightToNormal8_OneThreadScalar)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HeightToNormal8_AllCoresNoTable)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HeightToNormal8_OneThreadNoTable)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HeightToNormal8_FreshOutput)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MemcpyFloor)->Unit(benchmark::kMillisecond)->UseRealTime();
