// Least-squares integration of a slope field (see integrate.h for the method and its sources).
//
// Notation: W columns (x), M rows (r, growing downward); p = ∂h/∂x, q = ∂h/∂r. A filter with taps {side,
// centre} (core/height_to_normal.h) has the symbol i·d(ωx)·s(ωr) along x, with d(ω) = sin ω and the
// cross-smoothing s(ω) = (centre + 2·side·cos ω) / (centre + 2·side); along r the roles swap. The least-
// squares height of each mode is then H = conj(Sx)·P + conj(Sr)·Q over |Sx|² + |Sr|².
#include "normalmap/integrate.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <thread>
#include <vector>

#include "core/error.h"
#include "normalmap/fftw.h"

namespace wrinkle::normalmap {
namespace {

// Below this |S|², a mode is in the operator's null space (sin π is 1e-16 in doubles, not 0).
constexpr double kNullSymbol = 1e-20;

// d(ω) and s(ω) for one axis, per frequency index.
struct AxisSymbols {
    std::vector<double> derivative, smoothing;
};

// Fourier: ω = 2πk/n with k signed; cosine basis: ω = πk/n, k in [0, n).
AxisSymbols axisSymbols(int n, BorderWrap wrap, SlopeModel model, int count) {
    AxisSymbols a;
    a.derivative.resize(std::size_t(count));
    a.smoothing.resize(std::size_t(count));
    const FilterTaps taps = model == SlopeModel::Sobel    ? filterTaps(HeightFilter::Sobel)
                            : model == SlopeModel::Scharr ? filterTaps(HeightFilter::Scharr)
                                                          : filterTaps(HeightFilter::Central);
    for (int k = 0; k < count; ++k) {
        const bool fourier = wrap == BorderWrap::Repeat;
        const int signedK = fourier && k > n / 2 ? k - n : k;
        const double omega = (fourier ? 2.0 : 1.0) * std::numbers::pi * double(signedK) / double(n);
        const bool nyquist = fourier && 2 * k == n; // a real signal's Nyquist mode has no real derivative
        if (model == SlopeModel::Exact) {
            a.derivative[std::size_t(k)] = nyquist ? 0.0 : omega;
            a.smoothing[std::size_t(k)] = 1.0;
        } else {
            a.derivative[std::size_t(k)] = std::sin(omega);
            a.smoothing[std::size_t(k)] =
                (taps.centre + 2.0 * taps.side * std::cos(omega)) / double(taps.centre + 2 * taps.side);
        }
    }
    return a;
}

// Runs body(r0, r1) over bands of rows [0, rows) on up to `threads` threads.
template <typename Body>
void inRowBands(int rows, int threads, Body body) {
    int n = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    n = std::clamp(n, 1, std::max(1, rows / 16));
    std::vector<std::thread> workers;
    for (int t = 1; t < n; ++t)
        workers.emplace_back([&, t] { body(int(std::int64_t(rows) * t / n), int(std::int64_t(rows) * (t + 1) / n)); });
    body(0, int(std::int64_t(rows) / n));
    for (auto& w : workers) w.join();
}

void validate(const SlopeField& s) {
    const std::size_t texels = std::size_t(std::max(s.width, 0)) * std::size_t(std::max(s.height, 0));
    if (s.width < 1 || s.height < 1) throw Error("slope field is empty");
    if (s.p.size() != texels || s.q.size() != texels) throw Error("slope field does not match its shape");
    for (std::size_t i = 0; i < texels; ++i)
        if (!std::isfinite(s.p[i]) || !std::isfinite(s.q[i]))
            throw Error("slope at texel (" + std::to_string(i % std::size_t(s.width)) + ", " +
                        std::to_string(i / std::size_t(s.width)) + ") is not finite");
}

// Frankot–Chellappa: real-to-complex transforms of p and q (rows padded to 2·(W/2 + 1) floats), one pass
// that forms H in p's buffer, one complex-to-real transform back.
ImageF integrateFourier(const SlopeField& s, const IntegrateOptions& o) {
    const int w = s.width, m = s.height, half = w / 2 + 1;
    const std::size_t stride = 2 * std::size_t(half);
    fftw::Buffer p = fftw::allocate(stride * std::size_t(m)), q = fftw::allocate(stride * std::size_t(m));
    const fftw::Plan forwardP = fftw::realToComplex(p.get(), m, w, o.threads);
    const fftw::Plan forwardQ = fftw::realToComplex(q.get(), m, w, o.threads);
    const fftw::Plan inverse = fftw::complexToReal(p.get(), m, w, o.threads);
    for (int r = 0; r < m; ++r) {
        std::copy_n(s.p.data() + std::size_t(r) * std::size_t(w), w, p.get() + std::size_t(r) * stride);
        std::copy_n(s.q.data() + std::size_t(r) * std::size_t(w), w, q.get() + std::size_t(r) * stride);
    }
    forwardP.execute();
    forwardQ.execute();
    const AxisSymbols x = axisSymbols(w, BorderWrap::Repeat, o.model, half);
    const AxisSymbols y = axisSymbols(m, BorderWrap::Repeat, o.model, m);
    const double scale = 1.0 / (double(w) * double(m)); // FFTW leaves transforms unnormalised
    auto* P = reinterpret_cast<std::complex<float>*>(p.get());
    const auto* Q = reinterpret_cast<const std::complex<float>*>(q.get());
    inRowBands(m, o.threads, [&](int r0, int r1) {
        for (int l = r0; l < r1; ++l)
            for (int k = 0; k < half; ++k) {
                const std::size_t i = std::size_t(l) * std::size_t(half) + std::size_t(k);
                const double sx = x.derivative[std::size_t(k)] * y.smoothing[std::size_t(l)];
                const double sr = y.derivative[std::size_t(l)] * x.smoothing[std::size_t(k)];
                const double den = sx * sx + sr * sr;
                if (den < kNullSymbol) {
                    P[i] = 0.0f;
                    continue;
                }
                // H = −i·(sx·P + sr·Q) / |S|²: the symbols are i·sx and i·sr
                const std::complex<double> a = sx * std::complex<double>(P[i]) + sr * std::complex<double>(Q[i]);
                P[i] = std::complex<float>(std::complex<double>(a.imag(), -a.real()) * (scale / den));
            }
    });
    inverse.execute();
    ImageF heights(w, m, 1);
    for (int r = 0; r < m; ++r)
        std::copy_n(p.get() + std::size_t(r) * stride, w, heights.pixels.data() + std::size_t(r) * std::size_t(w));
    return heights;
}

// The cosine-basis solve. FFTW's DCT-II/DST-II outputs are 2·Σ x·cos / 2·Σ x·sin per dimension; its DST-II
// index j holds frequency j + 1. With those factors, the DCT-III input that returns h is, for every mode,
// Y = −(sx·P̃[k−1] + sr·Q̃[l−1]) / (4·W·M·|S|²) (worked through for the border modes too: the basis norms
// and DCT-III's weights cancel the same way).
ImageF integrateCosine(const SlopeField& s, const IntegrateOptions& o) {
    const int w = s.width, m = s.height;
    const std::size_t texels = std::size_t(w) * std::size_t(m);
    fftw::Buffer p = fftw::allocate(texels), q = fftw::allocate(texels);
    const fftw::Plan forwardP = fftw::realToReal(p.get(), m, w, FFTW_REDFT10, FFTW_RODFT10, o.threads);
    const fftw::Plan forwardQ = fftw::realToReal(q.get(), m, w, FFTW_RODFT10, FFTW_REDFT10, o.threads);
    const fftw::Plan inverse = fftw::realToReal(p.get(), m, w, FFTW_REDFT01, FFTW_REDFT01, o.threads);
    std::copy(s.p.begin(), s.p.end(), p.get());
    std::copy(s.q.begin(), s.q.end(), q.get());
    forwardP.execute();
    forwardQ.execute();
    const AxisSymbols x = axisSymbols(w, BorderWrap::Clamp, o.model, w);
    const AxisSymbols y = axisSymbols(m, BorderWrap::Clamp, o.model, m);
    const double scale = 1.0 / (4.0 * double(w) * double(m));
    float* P = p.get();
    const float* Q = q.get();
    inRowBands(m, o.threads, [&](int r0, int r1) {
        for (int l = r0; l < r1; ++l) {
            float* row = P + std::size_t(l) * std::size_t(w);
            const float* rowAboveQ = l > 0 ? Q + std::size_t(l - 1) * std::size_t(w) : nullptr;
            // k descends: Y[k] overwrites P̃[k] only after Y[k + 1] has read it as its P̃[(k + 1) − 1]
            for (int k = w - 1; k >= 0; --k) {
                const double sx = x.derivative[std::size_t(k)] * y.smoothing[std::size_t(l)];
                const double sr = y.derivative[std::size_t(l)] * x.smoothing[std::size_t(k)];
                const double den = sx * sx + sr * sr;
                double a = 0.0;
                if (k > 0) a += sx * double(row[k - 1]);
                if (rowAboveQ != nullptr) a += sr * double(rowAboveQ[k]);
                row[k] = den < kNullSymbol ? 0.0f : float(-a * scale / den);
            }
        }
    });
    inverse.execute();
    ImageF heights(w, m, 1);
    std::copy_n(p.get(), texels, heights.pixels.data());
    return heights;
}

} // namespace

ImageF integrateSlopes(const SlopeField& slopes, const IntegrateOptions& options) {
    validate(slopes);
    return options.wrap == BorderWrap::Repeat ? integrateFourier(slopes, options) : integrateCosine(slopes, options);
}

double heightNoiseGain(int width, int height, const IntegrateOptions& options) {
    const AxisSymbols x = axisSymbols(width, options.wrap, options.model, width);
    const AxisSymbols y = axisSymbols(height, options.wrap, options.model, height);
    double sum = 0.0;
    for (int l = 0; l < height; ++l)
        for (int k = 0; k < width; ++k) {
            const double sx = x.derivative[std::size_t(k)] * y.smoothing[std::size_t(l)];
            const double sr = y.derivative[std::size_t(l)] * x.smoothing[std::size_t(k)];
            const double den = sx * sx + sr * sr;
            if (den >= kNullSymbol) sum += 1.0 / den;
        }
    return std::sqrt(sum / (double(width) * double(height)));
}

SlopeModel slopeModelOf(HeightFilter filter) {
    switch (filter) {
    case HeightFilter::Sobel: return SlopeModel::Sobel;
    case HeightFilter::Scharr: return SlopeModel::Scharr;
    case HeightFilter::Central: break;
    }
    return SlopeModel::Central;
}

std::string toString(SlopeModel model) {
    switch (model) {
    case SlopeModel::Sobel: return "sobel";
    case SlopeModel::Scharr: return "scharr";
    case SlopeModel::Exact: return "exact";
    case SlopeModel::Central: break;
    }
    return "central";
}

} // namespace wrinkle::normalmap
