// FFTW3 (single precision) behind RAII: aligned buffers and plans that free themselves. FFTW's planner is
// not thread-safe, so every plan is made under one lock here; executing plans is safe from any thread.
#pragma once

#include <cstddef>
#include <memory>

#include <fftw3.h>

namespace wrinkle::normalmap::fftw {

struct FreeBuffer {
    void operator()(float* p) const { fftwf_free(p); }
};
// `count` floats from fftwf_malloc (SIMD-aligned, as FFTW's fast paths want); throws std::bad_alloc.
using Buffer = std::unique_ptr<float[], FreeBuffer>;
Buffer allocate(std::size_t count);

class Plan {
  public:
    Plan() = default;
    explicit Plan(fftwf_plan plan) : plan_(plan) {}
    Plan(Plan&& other) noexcept : plan_(other.plan_) { other.plan_ = nullptr; }
    Plan& operator=(Plan&& other) noexcept;
    Plan(const Plan&) = delete;
    Plan& operator=(const Plan&) = delete;
    ~Plan();
    void execute() const { fftwf_execute(plan_); }

  private:
    void reset();
    fftwf_plan plan_ = nullptr;
};

// 2-D transforms of a rows × columns array (row-major), in place, planned with FFTW_ESTIMATE, on `threads`
// threads (0: one per hardware thread). Measured at 4096² on 2 cores: FFTW_MEASURE planned the three plans
// integrate.cpp needs in 28 s to run them 1.2-1.6x faster (r2c 132 -> 83 ms, DCT-II 281 -> 236 ms).
// Real → half-complex spectrum; rows of the buffer are padded to 2·(columns / 2 + 1) floats.
Plan realToComplex(float* data, int rows, int columns, int threads);
Plan complexToReal(float* data, int rows, int columns, int threads);
// Real-to-real of the given kinds (FFTW_REDFT10 = DCT-II, FFTW_RODFT10 = DST-II, FFTW_REDFT01 = DCT-III),
// the first along rows (the slow index), the second along columns.
Plan realToReal(float* data, int rows, int columns, fftwf_r2r_kind alongRows, fftwf_r2r_kind alongColumns,
                int threads);

} // namespace wrinkle::normalmap::fftw
