// deflate_pieces: libdeflate outputs joined into one stream, checked by an independent inflater (zlib) on
// data that drives every path (one-block joins, multi-block and fixed-code outputs split, stored floors).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include <libdeflate.h>
#include <zlib.h>

#include "io/deflate_pieces.h"
#include "support/raw_inflate.h"

namespace wrinkle::io {
namespace {

using Bytes = std::vector<unsigned char>;

// Raw inflate of the whole stream by zlib; `ended` says whether zlib met the final block.

// Pieces of several kinds: smooth bytes (long one-block calls), noise (stored blocks chosen by libdeflate),
// 100 literals below 144 (libdeflate picks fixed codes: written as a stored block instead), and a piece too long
// for one block at level 1 (split).
std::vector<Bytes> mixedPieces() {
    std::mt19937 rng(7);
    std::vector<Bytes> pieces;
    enum Kind { Smooth, Noise, Literals };
    const std::pair<std::size_t, Kind> plan[] = {{61440, Smooth}, {100, Noise},     {200000, Smooth}, {100, Literals},
                                                 {5000, Noise},   {61440, Smooth},  {100, Literals},  {61440, Smooth}};
    for (const auto& [size, kind] : plan) {
        Bytes piece(size);
        for (std::size_t i = 0; i < size; ++i)
            piece[i] = kind == Noise      ? std::uint8_t(rng())
                       : kind == Literals ? std::uint8_t(rng() % 144)
                                          : std::uint8_t((i / 7) % 40 + (rng() % 4 == 0 ? rng() % 3 : 0));
        pieces.push_back(std::move(piece));
    }
    return pieces;
}

TEST(DeflatePieces, JoinedPiecesInflateToTheInputWithZlibAtEveryLevel) {
    const std::vector<Bytes> pieces = mixedPieces();
    Bytes input;
    for (const Bytes& p : pieces) input.insert(input.end(), p.begin(), p.end());
    for (int level : {1, 6, 12}) {
        libdeflate_compressor* compressor = libdeflate_alloc_compressor(level);
        Bytes stream;
        deflate::PieceStats stats;
        for (std::size_t i = 0; i < pieces.size(); ++i)
            deflate::appendPiece(compressor, pieces[i].data(), pieces[i].size(), i + 1 == pieces.size(), stream,
                                 &stats);
        libdeflate_free_compressor(compressor);
        bool ended = false;
        EXPECT_EQ(test::inflateRaw(stream, input.size(), ended), input) << level;
        EXPECT_TRUE(ended) << level;
        // Every path taken: joins as they came, splits of the 200000-byte piece, stored floors for the literals.
        EXPECT_GE(stats.calls, pieces.size() - 2) << level;
        EXPECT_GE(stats.splits, 1u) << level;
        EXPECT_EQ(stats.storedBytes, 200u) << level;
        EXPECT_LT(stream.size(), input.size() * 3 / 4) << level; // the smooth pieces did compress
    }
}

TEST(DeflatePieces, LibdeflatesOwnOutputsSimplyConcatenatedAreNotOneStream) {
    // twin: what the join corrects. Each raw output ends in a final block, so an inflater stops after the first.
    const std::vector<Bytes> pieces = mixedPieces();
    libdeflate_compressor* compressor = libdeflate_alloc_compressor(1);
    Bytes stream;
    std::size_t total = 0;
    for (const Bytes& p : pieces) {
        Bytes out(libdeflate_deflate_compress_bound(compressor, p.size()));
        out.resize(libdeflate_deflate_compress(compressor, p.data(), p.size(), out.data(), out.size()));
        stream.insert(stream.end(), out.begin(), out.end());
        total += p.size();
    }
    libdeflate_free_compressor(compressor);
    bool ended = false;
    EXPECT_EQ(test::inflateRaw(stream, total, ended).size(), pieces[0].size());
    EXPECT_TRUE(ended);
}

} // namespace
} // namespace wrinkle::io
