// What a normal map's texels say about its encoding (see encoding_checks.h).
#include "normalmap/encoding_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <type_traits>
#include <vector>

namespace wrinkle::normalmap {
namespace {

constexpr std::array<Transfer, 3> kTransfers{Transfer::Linear, Transfer::UndoSrgbEncode, Transfer::UndoSrgbDecode};

// The median of |len − 1| by a histogram of 1e-4 wide bins (exact enough, and no copy of the field).
double medianLengthError(const NormalField& field) {
    constexpr double kBin = 1e-4;
    constexpr std::size_t kBins = 20000; // up to 2.0; longer errors share the last bin
    std::vector<std::size_t> histogram(kBins + 1);
    for (const glm::vec3& n : field.n)
        ++histogram[std::min(kBins, std::size_t(std::abs(double(glm::length(n)) - 1.0) / kBin))];
    std::size_t seen = 0;
    for (std::size_t b = 0; b <= kBins; ++b)
        if ((seen += histogram[b]) * 2 >= field.n.size()) return (double(b) + 0.5) * kBin;
    return double(kBins) * kBin;
}

template <typename T>
int bitsOf() {
    if constexpr (std::is_floating_point_v<T>) return 32;
    else return int(sizeof(T)) * 8;
}

template <typename T>
NormalField decodeWith(const Image<T>& image, Transfer transfer, FloatLayout layout) {
    if constexpr (std::is_floating_point_v<T>) return decodeNormals(image, transfer, layout);
    else return decodeNormals(image, transfer);
}

// Float files: n itself when reading them so gives unit vectors more often than reading them as v in [0, 1].
FloatLayout chooseLayout(const ImageF& image) {
    const double asSigned = medianLengthError(decodeNormals(image, Transfer::Linear, FloatLayout::Signed));
    const double asUnorm = medianLengthError(decodeNormals(image, Transfer::Linear, FloatLayout::Unorm));
    return asUnorm < asSigned ? FloatLayout::Unorm : FloatLayout::Signed;
}

template <typename T>
void checkCodes(const Image<T>& image, EncodingReport& report) {
    const int channels = std::min(image.channels, 3);
    if constexpr (std::is_floating_point_v<T>) {
        bool byteCodes = true;
        for (std::size_t i = 0; i < image.pixels.size() && byteCodes; ++i) {
            if (int(i % std::size_t(image.channels)) >= channels) continue;
            const double v = report.layout == FloatLayout::Signed ? (double(image.pixels[i]) + 1.0) * 0.5
                                                                  : double(image.pixels[i]);
            byteCodes = std::abs(v * 255.0 - std::round(v * 255.0)) < 1e-3;
        }
        report.byteCodesInWideFile = byteCodes;
    } else {
        constexpr int kMax = std::numeric_limits<T>::max();
        std::vector<bool> used(std::size_t(kMax) + 1);
        bool byteCodes = true;
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            const int c = int(i % std::size_t(image.channels));
            if (c >= channels) continue;
            if (c < 2) used[image.pixels[i]] = true;
            byteCodes = byteCodes && image.pixels[i] % 257 == 0;
        }
        report.byteCodesInWideFile = kMax == 65535 && byteCodes;
        int step = 0, previous = -1;
        for (int code = 0; code <= kMax; ++code) {
            if (!used[std::size_t(code)]) continue;
            if (previous >= 0) step = std::gcd(step, code - previous);
            previous = code;
        }
        report.codeStep = std::max(step, 1);
    }
}

template <typename T>
bool atRangeEnd(T value) {
    if constexpr (std::is_floating_point_v<T>) return std::abs(value) >= 1.0f; // Signed; Unorm checked by caller
    else return value == 0 || value == std::numeric_limits<T>::max();
}

template <typename T>
void checkVectors(const Image<T>& image, const NormalField& field, EncodingReport& report) {
    glm::dvec3 sum(0.0);
    std::size_t nonUnit = 0, nearUnit = 0;
    for (std::size_t i = 0; i < field.n.size(); ++i) {
        const glm::vec3 n = field.n[i];
        const double error = std::abs(double(glm::length(n)) - 1.0);
        nonUnit += error > report.roundingTolerance ? 1 : 0;
        nearUnit += error <= kNearUnit ? 1 : 0;
        report.negativeZ += double(n.z) < -report.roundingTolerance ? 1 : 0;
        const T* texel = image.pixels.data() + i * std::size_t(image.channels);
        bool clipped = atRangeEnd(texel[0]) || atRangeEnd(texel[1]);
        if constexpr (std::is_floating_point_v<T>)
            if (report.layout == FloatLayout::Unorm)
                clipped = texel[0] <= 0.0f || texel[0] >= 1.0f || texel[1] <= 0.0f || texel[1] >= 1.0f;
        report.clamped += clipped && n.z > 0.1f ? 1 : 0;
        const float length = glm::length(n);
        if (length > 0.0f) sum += glm::dvec3(n / length);
    }
    const double texels = double(std::max<std::size_t>(field.n.size(), 1));
    report.shareNonUnit = double(nonUnit) / texels;
    report.shareNearUnit = double(nearUnit) / texels;
    report.meanUnit = sum / texels;
    const bool intoSurface = double(report.negativeZ) / texels > 0.05;
    report.space = report.meanUnit.z < 0.5 || intoSurface ? MapSpace::Object : MapSpace::Tangent;
    report.looksLikeNormalMap = report.shareNearUnit >= kMinNearUnitShare;
}

template <typename T>
EncodingReport check(const Image<T>& image) {
    EncodingReport report;
    if constexpr (std::is_floating_point_v<T>) report.layout = chooseLayout(image);
    for (std::size_t t = 0; t < kTransfers.size(); ++t)
        report.medianLengthError[t] = medianLengthError(decodeWith(image, kTransfers[t], report.layout));
    // Blame a transfer only when undoing it clearly helps: a good map reads best as data anyway.
    std::size_t best = 0;
    for (std::size_t t = 1; t < kTransfers.size(); ++t)
        if (report.medianLengthError[t] * kTransferGain < report.medianLengthError[best]) best = t;
    report.transfer = kTransfers[best];
    // Float files: as for half floats (11 significant bits), the usual EXR storage; 32-bit ones pass easily.
    const int bits = std::is_floating_point_v<T> ? 11 : bitsOf<T>();
    report.roundingTolerance = std::sqrt(3.0) / (std::ldexp(1.0, bits) - 1.0);
    const NormalField field = decodeWith(image, report.transfer, report.layout);
    report.texels = field.n.size();
    checkCodes(image, report);
    checkVectors(image, field, report);
    return report;
}

} // namespace

EncodingReport checkEncoding(const Image8& image) { return check(image); }
EncodingReport checkEncoding(const Image16& image) { return check(image); }
EncodingReport checkEncoding(const ImageF& image) { return check(image); }

NormalField decodeAsFound(const Image8& image, const EncodingReport& report, ZeroCode zero) {
    return decodeNormals(image, report.transfer, zero);
}
NormalField decodeAsFound(const Image16& image, const EncodingReport& report, ZeroCode zero) {
    return decodeNormals(image, report.transfer, zero);
}
NormalField decodeAsFound(const ImageF& image, const EncodingReport& report, ZeroCode) { // floats hold 0

    return decodeNormals(image, report.transfer, report.layout);
}

} // namespace wrinkle::normalmap
