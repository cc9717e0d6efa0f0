// Slide "Normal Mapping", read backwards: a normal map's texels decoded to vectors (n = v·2 − 1, DESIGN.md
// "Normal-map texels"), and the slope field a tangent-space normal implies, (∂h/∂x, ∂h/∂y) = (−nx/nz, −ny/nz)
// with the sign of y set by the green convention. What `inspect` judges and `normal2height` integrates.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/height_to_normal.h"
#include "core/image.h"

namespace wrinkle::normalmap {

// What happened to a texel's stored value v in [0, 1] (integer code / max) before it was written: nothing
// (a data texture, as it must be), or an sRGB transfer that decoding undoes first.
enum class Transfer {
    Linear,
    UndoSrgbEncode, // the map was saved as colour: v = srgbEncode(data); decoding applies srgbDecode
    UndoSrgbDecode, // the map was read as colour and re-saved: v = srgbDecode(data); decoding applies srgbEncode
};
// The code n = 0 encodes to: an integer map cannot hold 0 exactly, since c = round((n + 1)·127.5) sends it to
// 128, which the shaders decode as +1/255. Flat texels (most of a hard-surface bake) then decode tilted by
// 1/255, harmless for shading but a tilt of 0.0039·W texels once integrated. AsZero reads that one code as
// the 0 it almost always stands for (normal2height); AsShaders decodes as the renderer does.
enum class ZeroCode { AsShaders, AsZero };
// Float files hold n itself (wrinkle's EXR, "float32 n") or v in [0, 1] as integer files do.
enum class FloatLayout { Signed, Unorm };

struct NormalField {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> n;  // row-major, top row first; decoded, not normalised
    int bits = 8;              // 8, 16, or 32 for float files: the code step the data can hold
    std::size_t nonFinite = 0; // float texels holding NaN or Inf: stored here as (0, 0, 1)
    int firstNonFiniteX = -1, firstNonFiniteY = -1;

    glm::vec3& at(int x, int y) { return n[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    const glm::vec3& at(int x, int y) const { return n[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// Channels 0..2 are x, y, z; a two-channel map (BC5-style) gets z = sqrt(1 − x² − y²). Throws wrinkle::Error
// for fewer than two channels, an empty image, or a pixel buffer that does not match the shape.
NormalField decodeNormals(const Image8& image, Transfer transfer = Transfer::Linear,
                          ZeroCode zero = ZeroCode::AsShaders);
NormalField decodeNormals(const Image16& image, Transfer transfer = Transfer::Linear,
                          ZeroCode zero = ZeroCode::AsShaders);
NormalField decodeNormals(const ImageF& image, Transfer transfer = Transfer::Linear,
                          FloatLayout layout = FloatLayout::Signed);

// Slopes of the height field, in height texels per texel: p = ∂h/∂x (x to the right), q = ∂h/∂r with r the
// row index (growing down the image). Under y-up (OpenGL) green is +Y toward the top, so q = ny/nz; under
// y-down (DirectX) q = −ny/nz; p = −nx/nz either way. Texels with nz below kMinSlopeZ (at or past 88.9°,
// or pointing into the surface) are given nz = kMinSlopeZ, so a slope is at most 50; `capped` counts them.
inline constexpr float kMinSlopeZ = 0.02f;
struct SlopeField {
    int width = 0;
    int height = 0;
    std::vector<float> p, q;
    std::size_t capped = 0;
};
SlopeField slopesOf(const NormalField& field, GreenAxis green);

// The field as a unit-vector normal map in `to`'s convention (green flipped when it differs from `from`):
// every vector normalised, z < 0 lifted to the tangent plane, a zero vector made (0, 0, 1). The encodings
// are core's encodeNormal8/16: c = round((n + 1)·127.5) and its 16-bit twin; float keeps n.
Image8 encodeNormals8(const NormalField& field, GreenAxis from, GreenAxis to);
Image16 encodeNormals16(const NormalField& field, GreenAxis from, GreenAxis to);
ImageF encodeNormalsFloat(const NormalField& field, GreenAxis from, GreenAxis to);

} // namespace wrinkle::normalmap
