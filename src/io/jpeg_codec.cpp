// JPEG decoding through TurboJPEG (libjpeg-turbo 2.1 API: tjDecompressHeader3, tjDecompress2); see
// jpeg_codec.h. One decompressor handle per call, so textures can be decoded on several threads at once.
#include "io/jpeg_codec.h"

#include <memory>

#include <turbojpeg.h>

namespace wrinkle::io::jpeg {
namespace {

struct HandleCloser {
    void operator()(void* handle) const { tjDestroy(handle); }
};
using Decompressor = std::unique_ptr<void, HandleCloser>;

// TurboJPEG prefixes libjpeg's message with the function's name ("tjDecompress2(): ..."): not for users.
std::string messageOf(void* handle) {
    std::string message = tjGetErrorStr2(handle);
    const std::size_t cut = message.find("(): ");
    if (cut != std::string::npos && message.compare(0, 2, "tj") == 0) message.erase(0, cut + 4);
    return message.empty() ? "unknown libjpeg error" : message;
}

// Opens a decompressor on the bytes and reads the header; false with `error` set on any problem.
bool open(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Decompressor& handle, Header& out,
          std::string& error) {
    if (!hasSignature(bytes, size)) return error = "not JPEG data (no start-of-image marker)", false;
    handle.reset(tjInitDecompress());
    if (!handle) return error = "cannot start the JPEG decoder (out of memory?)", false;
    int width = 0, height = 0, subsampling = 0, colourspace = 0;
    if (tjDecompressHeader3(handle.get(), bytes, static_cast<unsigned long>(size), &width, &height, &subsampling,
                            &colourspace) != 0)
        return error = "cannot read its JPEG header (corrupt or truncated?): " + messageOf(handle.get()), false;
    if (colourspace == TJCS_CMYK || colourspace == TJCS_YCCK)
        return error = "is a CMYK JPEG; wrinkle reads greyscale and RGB JPEGs only (ink values need a print "
                       "profile to become RGB: save it as RGB)",
               false;
    const long long w = width, h = height;
    const std::string sizeText = std::to_string(w) + "x" + std::to_string(h);
    out.width = width;
    out.height = height;
    out.channels = colourspace == TJCS_GRAY ? 1 : 3;
    if (w < 1 || h < 1) // TurboJPEG accepts a file cut before its frame header and reports 0x0
        return error = "cannot read its JPEG header (corrupt or truncated?): no image size (" + sizeText + ")", false;
    if (w > limits.maxSide || h > limits.maxSide)
        return error = "image is " + sizeText + "; each side may be at most " + std::to_string(limits.maxSide), false;
    if (w * h > limits.maxPixels)
        return error = "image is " + sizeText + " = " + std::to_string(w * h) + " pixels; at most " +
                       std::to_string(limits.maxPixels) + " are read",
               false;
    if (out.channels > limits.maxChannels)
        return error = "image has " + std::to_string(out.channels) + " channels; 1 to " +
                       std::to_string(limits.maxChannels) + " are read",
               false;
    return true;
}

} // namespace

bool hasSignature(const unsigned char* bytes, std::size_t size) {
    return size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
}

bool readHeader(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Header& out,
                std::string& error) {
    Decompressor handle;
    return open(bytes, size, limits, handle, out, error);
}

bool decode(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Image8& out, std::string& error,
            bool rgba) {
    Decompressor handle;
    Header header;
    if (!open(bytes, size, limits, handle, header, error)) return false;
    const int channels = rgba ? 4 : header.channels;
    if (channels > limits.maxChannels)
        return error = std::to_string(channels) + " channels asked for; at most " + std::to_string(limits.maxChannels),
               false;
    Image8 image(header.width, header.height, channels);
    const int format = rgba ? TJPF_RGBA : header.channels == 1 ? TJPF_GRAY : TJPF_RGB;
    // Warnings stop the decode: libjpeg would otherwise fill a truncated image with grey and succeed.
    // LIMITSCANS refuses progressive files with absurd scan counts, which take minutes to decode.
    const int flags = TJFLAG_STOPONWARNING | TJFLAG_LIMITSCANS;
    if (tjDecompress2(handle.get(), bytes, static_cast<unsigned long>(size), image.pixels.data(), header.width, 0,
                      header.height, format, flags) != 0)
        return error = "cannot decode its pixels (corrupt or truncated?): " + messageOf(handle.get()), false;
    out = std::move(image);
    return true;
}

} // namespace wrinkle::io::jpeg
