// normal2height's integration on a 4096² map (normalmap/integrate.h), against its floor measured in the same
// run: one FFTW transform of the same size (Frankot-Chellappa needs three: p and q forward, H back; the
// cosine solve three DCT/DST-IIs of its own).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "normalmap/fftw.h"
#include "normalmap/integrate.h"

namespace {

using namespace wrinkle;
using namespace wrinkle::normalmap;

constexpr int kSide = 4096;

// Slopes of smooth bumps plus a little per-texel noise (not integrable: the solver's worst case is the same).
const SlopeField& slopes() {
    static const SlopeField field = [] {
        SlopeField s;
        s.width = s.height = kSide;
        s.p.resize(std::size_t(kSide) * kSide);
        s.q.resize(s.p.size());
        std::uint32_t state = 12345u;
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) {
                state = state * 1664525u + 1013904223u;
                const std::size_t i = std::size_t(y) * kSide + std::size_t(x);
                s.p[i] = float(0.8 * std::cos(x * 0.013) * std::cos(y * 0.021)) + float(state >> 28) * 0.001f;
                s.q[i] = float(-0.6 * std::sin(x * 0.013) * std::sin(y * 0.021));
            }
        return s;
    }();
    return field;
}

void integrate(benchmark::State& state, BorderWrap wrap, int threads) {
    IntegrateOptions o;
    o.wrap = wrap;
    o.threads = threads;
    benchmark::DoNotOptimize(integrateSlopes(slopes(), o).pixels.data()); // warm: FFTW's twiddles, pages
    for (auto _ : state) {
        ImageF h = integrateSlopes(slopes(), o);
        benchmark::DoNotOptimize(h.pixels.data());
    }
    state.counters["Mpixel/s"] =
        benchmark::Counter(double(state.iterations()) * kSide * kSide / 1e6, benchmark::Counter::kIsRate);
}

void oneTransform(benchmark::State& state, bool cosine, int threads) {
    const std::size_t floats = std::size_t(kSide) * (cosine ? kSide : 2 * (kSide / 2 + 1));
    fftw::Buffer data = fftw::allocate(floats);
    const fftw::Plan plan = cosine ? fftw::realToReal(data.get(), kSide, kSide, FFTW_REDFT10, FFTW_REDFT10, threads)
                                   : fftw::realToComplex(data.get(), kSide, kSide, threads);
    for (std::size_t i = 0; i < floats; ++i) data[i] = float(i % 97) * 0.01f;
    plan.execute();
    for (auto _ : state) {
        plan.execute();
        benchmark::ClobberMemory();
    }
}

void BM_Normal2Height_Repeat_AllCores(benchmark::State& s) { integrate(s, BorderWrap::Repeat, 0); }
void BM_Normal2Height_Repeat_OneThread(benchmark::State& s) { integrate(s, BorderWrap::Repeat, 1); }
void BM_Normal2Height_Clamp_AllCores(benchmark::State& s) { integrate(s, BorderWrap::Clamp, 0); }
void BM_Normal2Height_Clamp_OneThread(benchmark::State& s) { integrate(s, BorderWrap::Clamp, 1); }
void BM_Floor_OneRealFFT_AllCores(benchmark::State& s) { oneTransform(s, false, 0); }
void BM_Floor_OneDCT2_AllCores(benchmark::State& s) { oneTransform(s, true, 0); }

} // namespace

BENCHMARK(BM_Normal2Height_Repeat_AllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Normal2Height_Repeat_OneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Normal2Height_Clamp_AllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Normal2Height_Clamp_OneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_OneRealFFT_AllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Floor_OneDCT2_AllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
