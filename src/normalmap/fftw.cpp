// FFTW3 behind RAII (see fftw.h).
#include "normalmap/fftw.h"

#include <algorithm>
#include <mutex>
#include <new>
#include <thread>

namespace wrinkle::normalmap::fftw {
namespace {

std::mutex& plannerLock() {
    static std::mutex lock;
    return lock;
}

// Called with the lock held: FFTW's thread count is planner state, set before each plan.
void prepareThreads(int threads) {
    static const bool ready = fftwf_init_threads() != 0;
    if (!ready) return; // FFTW still works, one thread
    const int n = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    fftwf_plan_with_nthreads(n);
}

Plan checked(fftwf_plan plan) {
    if (plan == nullptr) throw std::bad_alloc(); // FFTW fails to plan only when it cannot allocate
    return Plan(plan);
}

} // namespace

Buffer allocate(std::size_t count) {
    auto* p = static_cast<float*>(fftwf_malloc(sizeof(float) * std::max<std::size_t>(count, 1)));
    if (p == nullptr) throw std::bad_alloc();
    return Buffer(p);
}

Plan& Plan::operator=(Plan&& other) noexcept {
    if (this != &other) {
        reset();
        plan_ = other.plan_;
        other.plan_ = nullptr;
    }
    return *this;
}

Plan::~Plan() { reset(); }

void Plan::reset() {
    if (plan_ != nullptr) {
        std::lock_guard<std::mutex> guard(plannerLock());
        fftwf_destroy_plan(plan_);
        plan_ = nullptr;
    }
}

Plan realToComplex(float* data, int rows, int columns, int threads) {
    std::lock_guard<std::mutex> guard(plannerLock());
    prepareThreads(threads);
    return checked(fftwf_plan_dft_r2c_2d(rows, columns, data, reinterpret_cast<fftwf_complex*>(data), FFTW_ESTIMATE));
}

Plan complexToReal(float* data, int rows, int columns, int threads) {
    std::lock_guard<std::mutex> guard(plannerLock());
    prepareThreads(threads);
    return checked(fftwf_plan_dft_c2r_2d(rows, columns, reinterpret_cast<fftwf_complex*>(data), data, FFTW_ESTIMATE));
}

Plan realToReal(float* data, int rows, int columns, fftwf_r2r_kind alongRows, fftwf_r2r_kind alongColumns,
                int threads) {
    std::lock_guard<std::mutex> guard(plannerLock());
    prepareThreads(threads);
    return checked(fftwf_plan_r2r_2d(rows, columns, data, data, alongRows, alongColumns, FFTW_ESTIMATE));
}

} // namespace wrinkle::normalmap::fftw
