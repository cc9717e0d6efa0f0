// A PNG encoder (PNG spec 2nd ed. §5 datastream, §9 filter type 1 "Sub", §10 zlib) that deflates row
// bands in parallel: each band is a run of deflate pieces that ends byte-aligned and not final
// (deflate_pieces.h; the last band's last piece ends the stream), so the concatenation is one valid zlib
// stream; the Adler-32 of the whole is combined from the bands'. At level 1 a piece is libdeflate's level 1
// or a block of literals only (deflate_huffman.h), whichever came out smaller the last time both were tried.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <thread>

#include <libdeflate.h>
#include <zlib.h> // adler32_combine only

#include "io/deflate_huffman.h"
#include "io/deflate_pieces.h"
#include "io/png_codec.h"

namespace wrinkle::io::png {
namespace {

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

void chunk(std::vector<unsigned char>& out, const char type[4], const unsigned char* data, std::size_t size) {
    put32(out, std::uint32_t(size));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + size);
    put32(out, libdeflate_crc32(0, out.data() + start, size + 4));
}

struct Band {
    int firstRow = 0, rows = 0;
    bool last = false;
    std::vector<unsigned char> deflated;
    std::uint32_t adler = 1;
    std::size_t filteredSize = 0;
    bool ok = false;
};

// How the pieces of a band are coded at level 1: literals only (no LZ77 search) where that is no more than 2 %
// larger than libdeflate's level 1 — on noisy data LZ77 finds almost nothing and costs 5x the time; both are
// tried on every 32nd piece, so a band whose content changes switches back.
class PieceCoder {
  public:
    explicit PieceCoder(int level) : level_(level) {}
    void append(libdeflate_compressor* compressor, const unsigned char* data, std::size_t size, bool endsStream,
                std::vector<unsigned char>& out) {
        if (level_ != 1) return deflate::appendPiece(compressor, data, size, endsStream, out);
        if (piece_++ % 32 == 0) {
            trialLz_.clear(), trialLiterals_.clear();
            deflate::appendPiece(compressor, data, size, endsStream, trialLz_);
            deflate::appendLiterals(data, size, endsStream, trialLiterals_);
            literals_ = trialLiterals_.size() <= trialLz_.size() + trialLz_.size() / 50;
            const auto& chosen = literals_ ? trialLiterals_ : trialLz_;
            out.insert(out.end(), chosen.begin(), chosen.end());
            return;
        }
        if (literals_) deflate::appendLiterals(data, size, endsStream, out);
        else deflate::appendPiece(compressor, data, size, endsStream, out);
    }

  private:
    int level_;
    std::size_t piece_ = 0;
    bool literals_ = false;
    std::vector<unsigned char> trialLz_, trialLiterals_;
};

// Filters the band's rows (type byte + Sub differences, big-endian samples) a few at a time and deflates each
// group as one piece: whole rows of at most deflate::kCallBytes (one row when a row is longer).
void encodeBand(Band& band, int width, int channels, int bits, const unsigned char* samples, int level) {
    const std::size_t bytesPerPixel = std::size_t(channels) * std::size_t(bits / 8);
    const std::size_t rowBytes = std::size_t(width) * bytesPerPixel;
    const int rowsPerPiece = int(std::max<std::size_t>(1, deflate::kCallBytes / (rowBytes + 1)));
    std::vector<unsigned char> row(rowBytes), filtered;
    std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> compressor(
        libdeflate_alloc_compressor(level), libdeflate_free_compressor);
    if (!compressor) return;
    band.deflated.reserve(std::size_t(band.rows) * (rowBytes + 1) / 2);
    PieceCoder coder(level);
    for (int y0 = band.firstRow; y0 < band.firstRow + band.rows; y0 += rowsPerPiece) {
        const int y1 = std::min(y0 + rowsPerPiece, band.firstRow + band.rows);
        filtered.resize(std::size_t(y1 - y0) * (rowBytes + 1));
        for (int y = y0; y < y1; ++y) {
            const unsigned char* source = samples + std::size_t(y) * rowBytes;
            if (bits == 16) // host order (little-endian) to PNG's big-endian
                for (std::size_t i = 0; i < rowBytes; i += 2) row[i] = source[i + 1], row[i + 1] = source[i];
            else std::memcpy(row.data(), source, rowBytes);
            unsigned char* out = filtered.data() + std::size_t(y - y0) * (rowBytes + 1);
            out[0] = 1; // Sub
            for (std::size_t i = 0; i < rowBytes; ++i)
                out[i + 1] = static_cast<unsigned char>(row[i] - (i >= bytesPerPixel ? row[i - bytesPerPixel] : 0));
        }
        band.adler = libdeflate_adler32(band.adler, filtered.data(), filtered.size());
        band.filteredSize += filtered.size();
        const bool endsStream = band.last && y1 == band.firstRow + band.rows;
        coder.append(compressor.get(), filtered.data(), filtered.size(), endsStream, band.deflated);
    }
    band.ok = true;
}

} // namespace

bool write(const std::filesystem::path& path, int width, int height, int channels, int bits, const void* samples,
           int compressionLevel, const std::vector<std::pair<std::string, std::string>>& text, std::string& error) {
    if (channels < 1 || channels > 4 || (bits != 8 && bits != 16))
        return error = "PNG holds 1-4 channels of 8 or 16 bits", false;
    const int level = std::clamp(compressionLevel, 0, 12);
    const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, std::max(1, height / 64));
    std::vector<Band> bands(static_cast<std::size_t>(threads));
    for (int i = 0; i < threads; ++i) {
        bands[std::size_t(i)].firstRow = height * i / threads;
        bands[std::size_t(i)].rows = height * (i + 1) / threads - height * i / threads;
        bands[std::size_t(i)].last = i + 1 == threads;
    }
    const auto* bytes = static_cast<const unsigned char*>(samples);
    {
        std::vector<std::jthread> workers;
        for (std::size_t i = 1; i < bands.size(); ++i)
            workers.emplace_back([&, i] { encodeBand(bands[i], width, channels, bits, bytes, level); });
        encodeBand(bands[0], width, channels, bits, bytes, level);
    }
    std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<unsigned char> header;
    put32(header, std::uint32_t(width));
    put32(header, std::uint32_t(height));
    static const unsigned char colourTypes[] = {0, 4, 2, 6}; // grey, grey+alpha, RGB, RGBA
    header.insert(header.end(), {static_cast<unsigned char>(bits), colourTypes[channels - 1], 0, 0, 0});
    chunk(out, "IHDR", header.data(), header.size());
    for (const auto& [key, value] : text) {
        if (key.empty() || key.size() > 79) return error = "metadata key '" + key + "' is not 1-79 characters", false;
        std::vector<unsigned char> body(key.begin(), key.end());
        body.push_back(0);
        body.insert(body.end(), value.begin(), value.end());
        chunk(out, "tEXt", body.data(), body.size());
    }
    std::vector<unsigned char> zlibHeader = {0x78, 0x01};
    uLong adler = 1;
    for (const Band& band : bands) {
        if (!band.ok) return error = "cannot compress the pixels (out of memory?)", false;
        adler = adler32_combine(adler, band.adler, z_off_t(band.filteredSize));
    }
    // IDAT chunks: the zlib header, each band's deflate output, the Adler-32 (chunk boundaries are free).
    chunk(out, "IDAT", zlibHeader.data(), zlibHeader.size());
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return error = "cannot create the file", false;
    bool ok = std::fwrite(out.data(), 1, out.size(), file) == out.size();
    for (const Band& band : bands) {
        std::vector<unsigned char> idat;
        idat.reserve(band.deflated.size() + 12);
        chunk(idat, "IDAT", band.deflated.data(), band.deflated.size());
        ok = ok && std::fwrite(idat.data(), 1, idat.size(), file) == idat.size();
    }
    std::vector<unsigned char> tail, checksum;
    put32(checksum, std::uint32_t(adler));
    chunk(tail, "IDAT", checksum.data(), checksum.size());
    chunk(tail, "IEND", nullptr, 0);
    ok = ok && std::fwrite(tail.data(), 1, tail.size(), file) == tail.size();
    ok = std::fclose(file) == 0 && ok;
    if (!ok) return error = "cannot write the file (disk full?)", false;
    return true;
}

} // namespace wrinkle::io::png
