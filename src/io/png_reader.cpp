// PNG decoding with libdeflate (PNG spec 2nd ed. §5.3 chunks, §7.2 scanlines, §9 filters, §10.2 zlib): the
// IDAT stream is inflated in one call at libdeflate's speed (twice zlib's on wrinkle's maps), then
// unfiltered and expanded here as libpng's transforms would (palette -> RGB, tRNS -> alpha, 1/2/4-bit grey ->
// 8 bits, 16-bit samples to host order). Interlaced files go to libpng (png_codec.cpp): rare for textures,
// and Adam7 is not worth a second implementation. Errors are one line without the file name.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>

#include <libdeflate.h>

#include "io/png_codec.h"

namespace wrinkle::io::png {
namespace {

std::uint32_t be32(const unsigned char* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

struct Header {
    std::uint32_t width = 0, height = 0;
    int depth = 0, colour = 0;
    bool interlaced = false;
};

// The chunks the pixels need, CRC-checked; IDAT data gathered into one zlib stream.
struct Chunks {
    Header header;
    std::vector<unsigned char> palette; // RGB triples
    std::vector<unsigned char> transparency;
    std::vector<unsigned char> idat;
};

bool validDepth(int colour, int depth) {
    switch (colour) {
    case 0: return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
    case 3: return depth == 1 || depth == 2 || depth == 4 || depth == 8;
    case 2: case 4: case 6: return depth == 8 || depth == 16;
    default: return false;
    }
}

// Where a chunk stands among the others: PLTE and tRNS mean something only in their place (§5.6), and
// libpng (which reads interlaced files and every header) takes them by these rules; this reader must take
// them alike, or one file has two sizes or two palettes (the differences found by the PNG fuzzer: a second
// PLTE, a tRNS after the image data, a tRNS naming more entries than a 4-bit palette can use).
struct ChunkOrder {
    bool sawImageData = false, sawPalette = false, sawTransparency = false;
};

// PLTE (§11.2.3): a second one is an error; one after the image data, or in a grey image, is ignored; a
// palette image's palette is cut to the 2^depth entries its indices can name.
bool takePalette(const unsigned char* data, std::uint32_t length, ChunkOrder& order, Chunks& out,
                 std::string& error) {
    const Header& h = out.header;
    if (order.sawPalette) return error = "a second PLTE chunk", false;
    if (order.sawImageData) return true;
    order.sawPalette = true;
    if (!(h.colour & 2)) return true; // grey: no palette
    if (length == 0) return error = "malformed PLTE chunk (empty)", false;
    if (length % 3 != 0 || length > 768) {
        if (h.colour == 3) return error = "malformed PLTE chunk", false;
        return true; // a suggested palette of an RGB image, not used
    }
    const std::size_t entries = std::min<std::size_t>(length / 3, h.colour == 3 ? std::size_t(1) << h.depth : 256);
    out.palette.assign(data, data + 3 * entries);
    return true;
}

// tRNS (§11.3.2): used only before the image data, the first valid one, a palette image's after its PLTE;
// of the size its colour type needs (2 bytes grey, 6 RGB, 1 to the palette's entries); else ignored.
void takeTransparency(const unsigned char* data, std::uint32_t length, ChunkOrder& order, Chunks& out) {
    const Header& h = out.header;
    if (order.sawImageData || order.sawTransparency || (h.colour == 3 && !order.sawPalette)) return;
    const bool fits = h.colour == 0   ? length == 2
                      : h.colour == 2 ? length == 6
                      : h.colour == 3 ? length >= 1 && length <= out.palette.size() / 3
                                      : false; // grey + alpha, RGBA: they have alpha already
    if (!fits) return;
    order.sawTransparency = true;
    out.transparency.assign(data, data + length);
}

bool readChunks(const unsigned char* bytes, std::size_t size, Chunks& out, std::string& error) {
    std::size_t at = 8;
    bool sawHeader = false, sawEnd = false;
    ChunkOrder order;
    while (!sawEnd) {
        if (size - at < 12) return error = "truncated: the file ends inside a chunk (no IEND)", false;
        const std::uint32_t length = be32(bytes + at);
        const unsigned char* type = bytes + at + 4;
        const unsigned char* data = type + 4;
        if (length > size - at - 12) return error = "truncated: a chunk runs past the end of the file", false;
        const std::string name(reinterpret_cast<const char*>(type), 4);
        // §5.3: a chunk type is four ASCII letters. libpng refuses any other (and so readImageInfo did, while
        // this reader skipped it as an unknown ancillary chunk: found by the PNG fuzzer).
        for (int i = 0; i < 4; ++i)
            if (!((type[i] >= 'A' && type[i] <= 'Z') || (type[i] >= 'a' && type[i] <= 'z')))
                return error = "a chunk's type is not four letters (corrupt file)", false;
        if (libdeflate_crc32(0, type, length + 4) != be32(data + length))
            return error = "chunk " + name + " fails its CRC (corrupt file)", false;
        at += 12 + std::size_t(length);
        if (!sawHeader && name != "IHDR") return error = "the first chunk is " + name + ", not IHDR", false;
        if (name == "IHDR") {
            if (sawHeader || length != 13) return error = "malformed IHDR chunk", false;
            Header& h = out.header;
            h.width = be32(data);
            h.height = be32(data + 4);
            h.depth = data[8];
            h.colour = data[9];
            h.interlaced = data[12] == 1;
            if (h.width == 0 || h.height == 0 || h.width > 0x7fffffffu || h.height > 0x7fffffffu)
                return error = "IHDR gives an invalid size", false;
            if (!validDepth(h.colour, h.depth) || data[10] != 0 || data[11] != 0 || data[12] > 1)
                return error = "IHDR gives an invalid colour type, depth or method", false;
            sawHeader = true;
        } else if (name == "PLTE") {
            if (!takePalette(data, length, order, out, error)) return false;
        } else if (name == "tRNS") {
            takeTransparency(data, length, order, out);
        } else if (name == "IDAT") {
            order.sawImageData = true;
            out.idat.insert(out.idat.end(), data, data + length);
        } else if (name == "IEND") {
            sawEnd = true;
        } else if (!(type[0] & 0x20)) { // an unknown critical chunk (§5.4): its meaning cannot be skipped
            return error = "unknown critical chunk " + name, false;
        }
    }
    if (out.header.colour == 3 && out.palette.empty())
        return error = "palette image without a PLTE chunk before its image data", false;
    if (out.idat.empty()) return error = "no image data (IDAT)", false;
    return true;
}

int inputChannels(int colour) { return colour == 0 ? 1 : colour == 2 ? 3 : colour == 3 ? 1 : colour == 4 ? 2 : 4; }

// §9.2: the five filter types, undone in place on one scanline; `previous` is the unfiltered row above
// (zeros for the first row).
bool unfilter(int type, unsigned char* row, const unsigned char* previous, std::size_t length, std::size_t bpp) {
    switch (type) {
    case 0: return true;
    case 1:
        for (std::size_t i = bpp; i < length; ++i) row[i] = static_cast<unsigned char>(row[i] + row[i - bpp]);
        return true;
    case 2:
        for (std::size_t i = 0; i < length; ++i) row[i] = static_cast<unsigned char>(row[i] + previous[i]);
        return true;
    case 3:
        for (std::size_t i = 0; i < length; ++i) {
            const int left = i >= bpp ? row[i - bpp] : 0;
            row[i] = static_cast<unsigned char>(row[i] + ((left + previous[i]) >> 1));
        }
        return true;
    case 4:
        for (std::size_t i = 0; i < length; ++i) {
            const int a = i >= bpp ? row[i - bpp] : 0, b = previous[i], c = i >= bpp ? previous[i - bpp] : 0;
            const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
            row[i] = static_cast<unsigned char>(row[i] + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c));
        }
        return true;
    default: return false;
    }
}

// One unfiltered scanline in the file's own layout -> the output row (see png_codec.h's Decoded).
struct Expander {
    const Chunks& chunks;
    int outChannels;

    void row8(const unsigned char* in, std::uint8_t* out, std::uint32_t width) const {
        const Header& h = chunks.header;
        const std::vector<unsigned char>& trns = chunks.transparency;
        if (h.colour == 3 || (h.colour == 0 && h.depth < 8)) {
            const int perByte = 8 / h.depth, mask = (1 << h.depth) - 1;
            const int scale = h.colour == 0 ? 255 / mask : 1;
            const std::size_t entries = chunks.palette.size() / 3;
            // The grey key is two bytes (be32 here read two past the end of a 2-byte tRNS), of which libpng
            // compares the sample's bits only (png_do_expand: gray & mask), as this does (both found by the
            // PNG fuzzer against libpng).
            const int key = h.colour == 0 && trns.size() >= 2 ? (int(trns[0]) << 8 | int(trns[1])) & mask : -1;
            for (std::uint32_t x = 0; x < width; ++x) {
                const int shift = 8 - h.depth * int(x % std::uint32_t(perByte) + 1);
                const int v = (in[x / std::uint32_t(perByte)] >> shift) & mask;
                std::uint8_t* o = out + std::size_t(x) * std::size_t(outChannels);
                if (h.colour == 0) {
                    o[0] = std::uint8_t(v * scale);
                    if (outChannels == 2) o[1] = v == key ? 0 : 255;
                    continue;
                }
                // An index past the palette reads as opaque black, as libpng reads it.
                const bool inside = std::size_t(v) < entries;
                for (int c = 0; c < 3; ++c) o[c] = inside ? chunks.palette[std::size_t(v) * 3 + std::size_t(c)] : 0;
                if (outChannels == 4) o[3] = std::size_t(v) < trns.size() ? trns[std::size_t(v)] : 255;
            }
            return;
        }
        const int channels = inputChannels(h.colour);
        if (channels == outChannels) {
            std::memcpy(out, in, std::size_t(width) * std::size_t(channels));
            return;
        }
        // Grey or RGB with a tRNS key colour: one more channel, opaque unless the pixel is the key.
        for (std::uint32_t x = 0; x < width; ++x) {
            const unsigned char* i = in + std::size_t(x) * std::size_t(channels);
            std::uint8_t* o = out + std::size_t(x) * std::size_t(outChannels);
            bool keyed = true;
            for (int c = 0; c < channels; ++c) {
                o[c] = i[c];
                // The key's low byte only, as libpng compares 8-bit samples (trans_color & 0xff).
                keyed = keyed && std::size_t(2 * c + 1) < trns.size() && trns[std::size_t(2 * c + 1)] == i[c];
            }
            o[channels] = keyed ? 0 : 255;
        }
    }

    void row16(const unsigned char* in, std::uint16_t* out, std::uint32_t width) const {
        const int channels = inputChannels(chunks.header.colour);
        const std::vector<unsigned char>& trns = chunks.transparency;
        for (std::uint32_t x = 0; x < width; ++x) {
            const unsigned char* i = in + std::size_t(x) * std::size_t(channels) * 2;
            std::uint16_t* o = out + std::size_t(x) * std::size_t(outChannels);
            bool keyed = trns.size() >= std::size_t(2 * channels);
            for (int c = 0; c < channels; ++c) {
                o[c] = std::uint16_t(i[2 * c] << 8 | i[2 * c + 1]);
                keyed = keyed && trns[std::size_t(2 * c)] == i[2 * c] && trns[std::size_t(2 * c + 1)] == i[2 * c + 1];
            }
            if (outChannels > channels) o[channels] = keyed ? 0 : 65535;
        }
    }
};

std::string checkLimits(const Header& h, const ImageLimits& limits) {
    const long long w = h.width, hh = h.height;
    const std::string size = std::to_string(w) + "x" + std::to_string(hh);
    if (w > limits.maxSide || hh > limits.maxSide)
        return "image is " + size + "; each side may be at most " + std::to_string(limits.maxSide);
    if (w * hh > limits.maxPixels)
        return "image is " + size + " = " + std::to_string(w * hh) + " pixels; at most " +
               std::to_string(limits.maxPixels) + " are read";
    return "";
}

bool inflateAndExpand(const Chunks& chunks, Decoded& out, std::string& error) {
    const Header& h = chunks.header;
    const int channels = inputChannels(h.colour);
    const std::size_t rowBytes = (std::size_t(h.width) * std::size_t(channels) * std::size_t(h.depth) + 7) / 8;
    const std::size_t bpp = std::max<std::size_t>(1, std::size_t(channels) * std::size_t(h.depth) / 8);
    const std::size_t expected = std::size_t(h.height) * (rowBytes + 1);
    std::unique_ptr<unsigned char[]> filtered(new unsigned char[expected]); // no zero fill: inflate writes it all
    std::size_t produced = 0;
    libdeflate_decompressor* inflater = libdeflate_alloc_decompressor();
    if (!inflater) return error = "out of memory", false;
    const libdeflate_result result = libdeflate_zlib_decompress(inflater, chunks.idat.data(), chunks.idat.size(),
                                                                filtered.get(), expected, &produced);
    libdeflate_free_decompressor(inflater);
    if (result == LIBDEFLATE_INSUFFICIENT_SPACE)
        return error = "cannot decode its pixels (corrupt?): more image data than its header's size", false;
    if (result != LIBDEFLATE_SUCCESS)
        return error = "cannot decode its pixels (corrupt or truncated?): the zlib stream is damaged", false;
    if (produced != expected)
        return error = "cannot decode its pixels (truncated?): " + std::to_string(produced) + " of " +
                       std::to_string(expected) + " bytes of image data",
               false;

    const bool keyColour = !chunks.transparency.empty() && (h.colour == 0 || h.colour == 2 || h.colour == 3);
    out.width = int(h.width);
    out.height = int(h.height);
    out.channels = (h.colour == 3 ? 3 : channels) + (keyColour ? 1 : 0);
    out.bits = h.depth == 16 ? 16 : 8;
    const std::size_t outRow = std::size_t(h.width) * std::size_t(out.channels);
    if (out.bits == 16) out.samples16.resize(outRow * h.height);
    else out.samples8.resize(outRow * h.height);
    const Expander expand{chunks, out.channels};
    const std::vector<unsigned char> zeros(rowBytes, 0);
    for (std::uint32_t y = 0; y < h.height; ++y) {
        unsigned char* row = filtered.get() + std::size_t(y) * (rowBytes + 1);
        const unsigned char* previous = y == 0 ? zeros.data() : row - rowBytes;
        if (!unfilter(row[0], row + 1, previous, rowBytes, bpp))
            return error = "cannot decode its pixels (corrupt?): row " + std::to_string(y) + " has filter type " +
                           std::to_string(row[0]),
                   false;
        if (out.bits == 16) expand.row16(row + 1, out.samples16.data() + y * outRow, h.width);
        else expand.row8(row + 1, out.samples8.data() + y * outRow, h.width);
    }
    return true;
}

} // namespace

bool decode(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Decoded& out,
            std::string& error) {
    if (!hasPngSignature(bytes, size)) return error = "not PNG data (no PNG signature)", false;
    Chunks chunks;
    if (!readChunks(bytes, size, chunks, error)) {
        error = "cannot decode its pixels (corrupt or truncated?): " + error;
        return false;
    }
    if (std::string problem = checkLimits(chunks.header, limits); !problem.empty()) return error = problem, false;
    if (chunks.header.interlaced) return decodeWithLibpng(bytes, size, limits, out, error);
    return inflateAndExpand(chunks, out, error);
}

} // namespace wrinkle::io::png
