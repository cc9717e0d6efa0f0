// JPEG (ITU-T T.81 / JFIF) decoding through libjpeg-turbo's TurboJPEG API directly: a glTF model's JPEG
// textures and `--albedo x.jpg` must not pay for loading the OpenImageIO module (its 261 shared libraries
// cost 0.3 s of a 0.98 s render). Baseline, progressive and restart-marker files all decode; CMYK/YCCK files
// are refused (their ink values need a print profile to become RGB). Writing JPEG stays with OpenImageIO.
// Internal to src/io.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/image.h"
#include "io/image_io.h"

namespace wrinkle::io::jpeg {

bool hasSignature(const unsigned char* bytes, std::size_t size); // SOI followed by a marker

struct Header {
    int width = 0, height = 0;
    int channels = 0; // 1 (greyscale) or 3 (RGB, from YCbCr or RGB)
};

// Errors are one line without a file name (the caller knows which file or glTF image the bytes are).
// Limits are checked from the header, before anything of the image's size is allocated.
bool readHeader(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Header& out,
                std::string& error);
// 8-bit samples, 1 or 3 channels (4 with `rgba`: RGB with alpha 255, greyscale spread to RGB, as a texture
// wants them, written so by libjpeg-turbo without a copy). Any libjpeg warning (a truncated file, corrupt
// entropy data) fails the decode: a half-grey texture is worse than a clear error.
bool decode(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Image8& out, std::string& error,
            bool rgba = false);

} // namespace wrinkle::io::jpeg
