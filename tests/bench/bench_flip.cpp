// LDR-FLIP (compare/flip.h) on a 512² and a 1024² pair, against its peer measured in the same run: the pixel
// metrics of compare/metrics.h (mean, max, RMSE, PSNR, SSIM) on the same images, what every golden case
// already pays.
#include "compare/flip.h"
#include "compare/metrics.h"

#include <benchmark/benchmark.h>
#include <cstdint>
#include <map>

namespace {

// Smooth gradients, a disc with a hard edge and fine stripes; the test has the disc moved by `shift`
// pixels and a little brighter: errors of both terms, like a render that drifted.
wrinkle::Image8 picture(int side, int shift) {
    wrinkle::Image8 image(side, side, 4, 255);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const int dx = x - side / 3 - shift, dy = y - side / 2;
            const bool disc = dx * dx + dy * dy < side * side / 9;
            image.at(x, y, 0) = disc ? std::uint8_t(200 + shift * 5) : std::uint8_t(x * 255 / side);
            image.at(x, y, 1) = disc ? 60 : std::uint8_t(y * 255 / side);
            image.at(x, y, 2) = std::uint8_t((x / 3 + y / 5) % 2 ? 40 : 160);
        }
    return image;
}

struct Pair {
    wrinkle::Image8 reference, test;
};

const Pair& pair(int side) {
    static std::map<int, Pair> pairs;
    auto it = pairs.find(side);
    if (it == pairs.end()) it = pairs.emplace(side, Pair{picture(side, 0), picture(side, 2)}).first;
    return it->second;
}

void perPixel(benchmark::State& state, int side) {
    state.counters["Mpixel/s"] =
        benchmark::Counter(double(state.iterations()) * side * side / 1e6, benchmark::Counter::kIsRate);
}

void BM_Flip(benchmark::State& state) {
    const int side = int(state.range(0));
    const Pair& p = pair(side);
    wrinkle::compare::FlipOptions options;
    options.threads = int(state.range(1));
    for (auto _ : state) {
        wrinkle::ImageF map = wrinkle::compare::flipErrorMap(p.reference, p.test, options);
        benchmark::DoNotOptimize(map.pixels.data());
    }
    perPixel(state, side);
}

void BM_FlipWithStats(
    benchmark::State& state) { // what `wrinkle compare` does: map, then mean and percentiles
    const int side = int(state.range(0));
    const Pair& p = pair(side);
    for (auto _ : state) {
        wrinkle::compare::FlipStats stats =
            wrinkle::compare::flipStats(wrinkle::compare::flipErrorMap(p.reference, p.test));
        benchmark::DoNotOptimize(stats.mean);
    }
    perPixel(state, side);
}

void BM_PixelMetricsPeer(benchmark::State& state) {
    const int side = int(state.range(0));
    const Pair& p = pair(side);
    for (auto _ : state) {
        wrinkle::compare::Metrics m = wrinkle::compare::compareImages(p.reference, p.test);
        benchmark::DoNotOptimize(m.ssim);
    }
    perPixel(state, side);
}

} // namespace

// (side, threads): 0 threads = one per core.
BENCHMARK(BM_Flip)
    ->Args({512, 0})
    ->Args({512, 1})
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FlipWithStats)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PixelMetricsPeer)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
