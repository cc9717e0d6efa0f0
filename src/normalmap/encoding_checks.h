// What a normal map's texels say about how it was encoded (DESIGN.md "Normal-map texels": data, not colour;
// n = v·2 − 1; c = round((n + 1)·127.5)): an sRGB transfer somewhere on the way, vectors that are not unit
// length or point into the surface, coarse or clipped codes, object rather than tangent space, and whether the
// image is a normal map at all.
#pragma once

#include <array>
#include <cstddef>

#include <glm/glm.hpp>

#include "core/image.h"
#include "normalmap/normal_field.h"

namespace wrinkle::normalmap {

enum class MapSpace { Tangent, Object };

// A decoded texel within this of unit length counts as "near unit". Measured: wrinkle's maps 100 %, ambientCG
// Chip005's JPEG NormalGL 79 % (JPEG and an unnormalised bake), its colour photo 14 %, its grey roughness 19 %.
inline constexpr double kNearUnit = 0.1;
inline constexpr double kMinNearUnitShare = 0.5;
// An sRGB transfer is blamed when undoing it makes the median length error at least this many times smaller
// than reading the file as data: a flat texel (128, 128, 255) through an sRGB encode decodes 20 % long.
inline constexpr double kTransferGain = 2.0;
// Clipped codes: x or y at the code range's ends while z is clearly positive (a unit vector reaches |x| = 1
// only at the horizon). Reported as a fault above this share of texels.
inline constexpr double kMaxClampedShare = 0.001;
// Texels pointing into the surface (z < 0 beyond rounding): a fault above this share.
inline constexpr double kMaxNegativeZShare = 0.001;

struct EncodingReport {
    std::size_t texels = 0;
    Transfer transfer = Transfer::Linear;     // the decoding under which texels are most nearly unit length
    FloatLayout layout = FloatLayout::Signed; // float files: n itself, or v in [0, 1]
    std::array<double, 3> medianLengthError{}; // median |len − 1| reading as Linear, UndoSrgbEncode, UndoSrgbDecode
    double roundingTolerance = 0.0; // the largest |len − 1| rounding to the file's codes can cause: √3 / (2^bits − 1)
    double shareNonUnit = 0.0;      // texels beyond it, under `transfer`
    double shareNearUnit = 0.0;     // texels within kNearUnit, under `transfer`
    std::size_t negativeZ = 0;      // z < −roundingTolerance
    std::size_t clamped = 0;        // x or y at a code range end with z > 0.1
    int codeStep = 1;               // gcd of the steps between the codes used in x and y (1: every code used)
    bool byteCodesInWideFile = false; // a 16-bit or float file whose every value is an 8-bit code
    glm::dvec3 meanUnit{0.0};         // mean of the normalised texels
    MapSpace space = MapSpace::Tangent;
    bool looksLikeNormalMap = true;
};

EncodingReport checkEncoding(const Image8& image);
EncodingReport checkEncoding(const Image16& image);
EncodingReport checkEncoding(const ImageF& image);

// The field decoded the way the report found right (its transfer and float layout).
NormalField decodeAsFound(const Image8& image, const EncodingReport& report, ZeroCode zero = ZeroCode::AsShaders);
NormalField decodeAsFound(const Image16& image, const EncodingReport& report, ZeroCode zero = ZeroCode::AsShaders);
NormalField decodeAsFound(const ImageF& image, const EncodingReport& report, ZeroCode zero = ZeroCode::AsShaders);

} // namespace wrinkle::normalmap
