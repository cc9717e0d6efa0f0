// The CPU mip chain (core/mip_chain.h) of a 2048² RGBA8 texture, the size of NormalTangentTest's and
// DamagedHelmet's maps, per rule, on one thread and on all; against the floor of copying the chain's bytes.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "core/mip_chain.h"

namespace {

constexpr std::uint32_t kSide = 2048;

struct Chain {
    wrinkle::MipChainShape shape{kSide, kSide, 4, wrinkle::MipTexel::Unorm8};
    wrinkle::MipChainLayout layout = wrinkle::mipChainLayout(shape);
    std::vector<std::byte> bytes = std::vector<std::byte>(layout.bytes);
    Chain() {
        std::mt19937 random(16);
        for (std::size_t i = 0; i < layout.levels[0].bytes; ++i) bytes[i] = std::byte(random() & 0xff);
    }
};

void build(benchmark::State& state, wrinkle::MipRule rule, int threads) {
    static Chain chain; // pages mapped once: the figure is the filter, not page faults
    for (auto _ : state) {
        wrinkle::buildMipChain(chain.bytes, chain.shape, chain.layout, rule, threads);
        benchmark::ClobberMemory();
    }
    state.counters["Mtexel/s"] =
        benchmark::Counter(double(state.iterations()) * kSide * kSide / 1e6, benchmark::Counter::kIsRate);
}

void BM_MipChainColour_AllCores(benchmark::State& s) { build(s, wrinkle::MipRule::Colour, 0); }
void BM_MipChainColour_OneThread(benchmark::State& s) { build(s, wrinkle::MipRule::Colour, 1); }
void BM_MipChainLinear_AllCores(benchmark::State& s) { build(s, wrinkle::MipRule::Linear, 0); }
void BM_MipChainLinear_OneThread(benchmark::State& s) { build(s, wrinkle::MipRule::Linear, 1); }
void BM_MipChainNormalKeepLength_OneThread(benchmark::State& s) { build(s, wrinkle::MipRule::NormalKeepLength, 1); }
void BM_MipChainNormalRenormalised_OneThread(benchmark::State& s) {
    build(s, wrinkle::MipRule::NormalRenormalised, 1);
}

void BM_MemcpyFloor(benchmark::State& state) { // the bytes of levels 1.. (a third of level 0)
    static Chain chain;
    std::size_t mips = chain.layout.bytes - chain.layout.levels[1].offset;
    std::vector<std::byte> target(mips);
    for (auto _ : state) {
        std::memcpy(target.data(), chain.bytes.data(), mips);
        benchmark::ClobberMemory();
    }
}

} // namespace

BENCHMARK(BM_MipChainColour_AllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MipChainColour_OneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MipChainLinear_AllCores)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MipChainLinear_OneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MipChainNormalKeepLength_OneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MipChainNormalRenormalised_OneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MemcpyFloor)->Unit(benchmark::kMillisecond)->UseRealTime();
