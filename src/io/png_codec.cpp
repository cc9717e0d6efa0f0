// PNG through libpng's classic API (libpng 1.6 manual, "Reading PNG files"): headers with their text chunks,
// and interlaced files. Non-interlaced pixels are read by png_reader.cpp, the encoder is png_encoder.cpp.
// libpng reports errors by longjmp: every function here that calls into libpng keeps its C++ objects
// (vectors, strings) in its caller, so a longjmp never skips a destructor.
#include "io/png_codec.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <png.h>

#include "io/file_bytes.h"

namespace wrinkle::io::png {

namespace {

struct ErrorSink {
    char message[256] = {0};
};

void onError(png_structp png, png_const_charp message) {
    auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
    std::snprintf(sink->message, sizeof sink->message, "%s", message);
    png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {} // e.g. "iCCP: known incorrect sRGB profile": not our concern

struct MemoryReader {
    const unsigned char* bytes;
    std::size_t size, offset;
};

void readFromMemory(png_structp png, png_bytep data, png_size_t length) {
    auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
    if (length > reader->size - reader->offset) png_error(png, "truncated data");
    std::memcpy(data, reader->bytes + reader->offset, length);
    reader->offset += length;
}

// Everything the decoder needs that must outlive a longjmp, owned by the caller.
struct DecodeState {
    Decoded* out;
    const ImageLimits* limits;
    std::vector<png_bytep> rows;
    std::string limitError;
    bool headerOnly = false;
};

// Called with the header read: checks limits, sizes the buffers. Returns false (with limitError) when the
// image is beyond the limits; nothing is allocated then.
bool prepare(png_structp png, png_infop info, DecodeState& state) {
    png_uint_32 width = 0, height = 0;
    int depth = 0, colour = 0;
    png_get_IHDR(png, info, &width, &height, &depth, &colour, nullptr, nullptr, nullptr);
    const ImageLimits& limits = *state.limits;
    const long long w = width, h = height;
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    if (w > limits.maxSide || h > limits.maxSide)
        state.limitError = "image is " + size + "; each side may be at most " + std::to_string(limits.maxSide);
    else if (w * h > limits.maxPixels)
        state.limitError = "image is " + size + " = " + std::to_string(w * h) + " pixels; at most " +
                           std::to_string(limits.maxPixels) + " are read";
    if (!state.limitError.empty()) return false;
    if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth == 16) png_set_swap(png); // PNG stores big-endian samples
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    Decoded& out = *state.out;
    out.width = int(width);
    out.height = int(height);
    out.channels = png_get_channels(png, info);
    out.bits = png_get_bit_depth(png, info);
    if (state.headerOnly) return true;
    const std::size_t samples = std::size_t(width) * std::size_t(height) * std::size_t(out.channels);
    state.rows.resize(height);
    const std::size_t stride = std::size_t(width) * std::size_t(out.channels);
    if (out.bits == 16) {
        out.samples16.resize(samples);
        for (png_uint_32 y = 0; y < height; ++y) state.rows[y] = reinterpret_cast<png_bytep>(&out.samples16[y * stride]);
    } else {
        out.samples8.resize(samples);
        for (png_uint_32 y = 0; y < height; ++y) state.rows[y] = &out.samples8[y * stride];
    }
    return true;
}

void collectText(png_structp png, png_infop info, Decoded& out) {
    png_textp text = nullptr;
    int count = 0;
    png_get_text(png, info, &text, &count);
    for (int i = 0; i < count; ++i)
        out.text.emplace_back(text[i].key, text[i].text ? std::string(text[i].text, text[i].text_length) : "");
}

// 0: decoded; 1: libpng error (sink.message); 2: beyond the limits (state.limitError).
int decodeWith(FILE* file, MemoryReader* memory, DecodeState& state, ErrorSink& sink) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, onError, onWarning);
    if (!png) return std::snprintf(sink.message, sizeof sink.message, "out of memory"), 1;
    png_infop info = png_create_info_struct(png);
    int result = 0;
    if (setjmp(png_jmpbuf(png))) {
        result = 1;
    } else if (info == nullptr) {
        std::snprintf(sink.message, sizeof sink.message, "out of memory");
        result = 1;
    } else {
        png_set_user_limits(png, 0x7fffffff, 0x7fffffff); // our own limits are checked in prepare()
        png_set_chunk_malloc_max(png, 64u << 20);
        if (file) png_init_io(png, file);
        else png_set_read_fn(png, memory, readFromMemory);
        png_read_info(png, info);
        if (!prepare(png, info, state)) {
            result = 2;
        } else if (state.headerOnly) {
            collectText(png, info, *state.out); // the chunks before the pixels: where writers put them
        } else {
            png_read_image(png, state.rows.data());
            png_read_end(png, info);
            collectText(png, info, *state.out);
        }
    }
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    return result;
}

bool finish(int result, const DecodeState& state, const ErrorSink& sink, std::string& error) {
    if (result == 1) error = std::string("cannot decode its pixels (corrupt or truncated?): ") + sink.message;
    if (result == 2) error = state.limitError;
    return result == 0;
}

} // namespace

bool hasPngSignature(const unsigned char* bytes, std::size_t size) {
    return size >= 8 && png_sig_cmp(bytes, 0, 8) == 0;
}


bool readHeader(const std::filesystem::path& path, const ImageLimits& limits, Decoded& out, std::string& error) {
    FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return error = "cannot open the file", false;
    DecodeState state{&out, &limits, {}, {}, true};
    ErrorSink sink;
    int result = decodeWith(file, nullptr, state, sink);
    std::fclose(file);
    return finish(result, state, sink, error);
}

bool decode(const std::filesystem::path& path, const ImageLimits& limits, Decoded& out, std::string& error) {
    std::vector<unsigned char> bytes;
    if (!readBoundedFile(path, limits.maxFileBytes, bytes, error)) return false;
    return decode(bytes.data(), bytes.size(), limits, out, error);
}

bool decodeWithLibpng(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Decoded& out,
                      std::string& error) {
    MemoryReader memory{bytes, size, 0};
    DecodeState state{&out, &limits, {}, {}, false};
    ErrorSink sink;
    return finish(decodeWith(nullptr, &memory, state, sink), state, sink, error);
}

} // namespace wrinkle::io::png
