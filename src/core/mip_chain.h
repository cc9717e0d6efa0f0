// Mip chains built on the CPU (no Vulkan): a box filter over exactly the footprint a texel of the next level
// covers, with an explicit rule per texture for what its values mean. Odd sizes get the box's exact area, not a
// blit's two bilinear taps (which drop a third of the texels): along an odd axis of 2n+1 texels, level texel i
// takes texels 2i, 2i+1, 2i+2 with weights (n-i), n, (i+1) over 2n+1 (the 3-tap polyphase box of NVIDIA's
// non-power-of-two mipmapping note); an even axis takes two texels of weight 1/2; an axis of one texel stays one.
//
// Each level is filtered from the previous level as stored (8 bits), as a GPU blit chain does: no float copy of a
// level is kept (the chain costs its own bytes and nothing else), and the figures stay comparable with the blit
// chain the renderer used before.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/image.h"

namespace wrinkle {

// What a texture's values mean, and so how its texels are averaged.
enum class MipRule {
    // sRGB-encoded colour (base colour, emissive): decode to linear light, box-filter, encode to the nearest
    // 8-bit code (the mean of 0 and 255 is 188, not 128). Channel 3 (alpha) is averaged linearly and *not*
    // premultiplied into the colour: glTF stores straight alpha and an OPAQUE material shows the stored RGB
    // even where alpha is 0, so weighting colour by alpha would change what an opaque draw shows; this is also
    // what the GPU's linear blit of an _SRGB image does.
    Colour,
    // Data (metallic-roughness, occlusion, height, a font's coverage): the stored values box-filtered as they are.
    Linear,
    // A normal map stored as c = (n + 1) / 2: the decoded vectors averaged and *not* renormalised, so a mip's
    // length carries how far its normals spread (Toksvig's specular anti-aliasing reads it). For 8-bit data this
    // is Linear's arithmetic exactly (the decode is affine); the rule says what the texture is. Channel 3 linear.
    NormalKeepLength,
    // The usual mistake, kept as a named wrong-way variant for specular-AA comparisons: the averaged vector
    // renormalised to unit length, so every mip looks perfectly smooth. A footprint whose normals cancel
    // exactly has no direction and gets the flat normal (0, 0, 1). Channel 3 linear.
    NormalRenormalised,
};

// How a texel's channels are stored. Normal rules need Unorm8 with at least 3 channels; the float texels take
// Linear and Colour (float colour is linear light already, so both are the plain box filter). Float16 levels
// are filtered in float and rounded to the nearest half.
enum class MipTexel { Unorm8, Float16, Float32 };

struct MipChainShape {
    std::uint32_t width = 1;
    std::uint32_t height = 1;
    int channels = 4; // 1..4
    MipTexel texel = MipTexel::Unorm8;
    std::size_t bytesPerTexel() const;
};

struct MipLevel {
    std::uint32_t width = 1;
    std::uint32_t height = 1;
    std::size_t offset = 0; // bytes from the start of the chain's buffer
    std::size_t bytes = 0;  // width * height * bytesPerTexel, rows tightly packed, top row first
};

// Every level of a full chain (down to 1x1, floor(log2(max(w, h))) + 1 levels) in one buffer, level 0 first,
// each level starting on a multiple of `alignment` bytes (a power of two; Vulkan's buffer-to-image copies want
// offsets that are multiples of the texel size and of 4).
struct MipChainLayout {
    std::vector<MipLevel> levels;
    std::size_t bytes = 0; // the whole buffer
};

std::uint32_t mipLevelCount(std::uint32_t width, std::uint32_t height);
MipChainLayout mipChainLayout(const MipChainShape& shape, std::size_t alignment = 16);

// Fills levels 1.. of `chain` (laid out as `layout`, level 0 already in place) under `rule`. Rows of a level are
// split across `threads` (0 = one per hardware thread; small levels run on the calling thread). Throws
// std::invalid_argument when `chain` is smaller than the layout or the rule does not fit the texel type.
void buildMipChain(std::span<std::byte> chain, const MipChainShape& shape, const MipChainLayout& layout, MipRule rule,
                   int threads = 0);

// The same for a CPU image: element 0 is `base` itself, the last is 1x1.
std::vector<Image8> mipChain(const Image8& base, MipRule rule, int threads = 0);
std::vector<ImageF> mipChain(const ImageF& base, MipRule rule, int threads = 0);

} // namespace wrinkle
