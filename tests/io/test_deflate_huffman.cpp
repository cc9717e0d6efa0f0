// deflate_huffman: blocks of literals only, checked by two independent inflaters (zlib and libdeflate) on data
// that drives every path: empty, one symbol, noise, a skewed alphabet that needs the 15-bit limit, and several
// pieces joined into one stream; plus the length limiter against Kraft's equality and its twin without limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <libdeflate.h>
#include <zlib.h>

#include "io/deflate_huffman.h"
#include "support/raw_inflate.h"

namespace wrinkle::io {
namespace {

using Bytes = std::vector<unsigned char>;


Bytes libdeflateInflate(const Bytes& stream, std::size_t expected, bool& ok) {
    Bytes out(expected);
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    std::size_t actual = 0;
    ok = libdeflate_deflate_decompress(d, stream.data(), stream.size(), out.data(), out.size(), &actual) ==
         LIBDEFLATE_SUCCESS;
    libdeflate_free_decompressor(d);
    out.resize(actual);
    return out;
}

double kraftSum(const std::vector<int>& lengths) {
    double sum = 0;
    for (int l : lengths)
        if (l > 0) sum += std::ldexp(1.0, -l);
    return sum;
}

} // namespace

TEST(DeflateLiterals, EveryKindOfInputInflatesBackThroughZlibAndLibdeflate) {
    std::mt19937 rng(11);
    std::vector<Bytes> inputs;
    inputs.push_back({});                      // nothing: one end-of-block code
    inputs.push_back(Bytes(5000, 0x42));       // one symbol (a partner code is made)
    Bytes noise(70000);
    for (auto& b : noise) b = static_cast<unsigned char>(rng());
    inputs.push_back(noise);
    Bytes skewed; // Fibonacci counts: the unlimited Huffman code would need lengths over 15
    std::size_t a = 1, b = 1;
    for (int symbol = 0; symbol < 26; ++symbol) {
        skewed.insert(skewed.end(), a, static_cast<unsigned char>(symbol));
        std::size_t c = a + b;
        a = b, b = c;
    }
    std::shuffle(skewed.begin(), skewed.end(), rng);
    inputs.push_back(skewed);
    for (const Bytes& input : inputs) {
        Bytes stream;
        io::deflate::appendLiterals(input.data(), input.size(), true, stream);
        bool ended = false, ok = false;
        EXPECT_EQ(test::inflateRaw(stream, input.size(), ended), input) << input.size() << " bytes";
        EXPECT_TRUE(ended) << "the final block was not final";
        EXPECT_EQ(libdeflateInflate(stream, input.size(), ok), input);
        EXPECT_TRUE(ok);
    }
    // Noise compresses to no more than its entropy (8 bits) plus the header; the skewed input far below.
    Bytes stream;
    io::deflate::appendLiterals(noise.data(), noise.size(), true, stream);
    EXPECT_LT(stream.size(), noise.size() + 300);
    stream.clear();
    io::deflate::appendLiterals(skewed.data(), skewed.size(), true, stream);
    EXPECT_LT(stream.size(), skewed.size() / 3); // measured: about 1.4 bits per symbol
}

TEST(DeflateLiterals, NonFinalPiecesJoinIntoOneStreamAndTheTwinWithoutTheFinalPieceDoesNotEnd) {
    std::mt19937 rng(3);
    Bytes all, stream;
    for (int piece = 0; piece < 5; ++piece) {
        Bytes part(1000 + std::size_t(rng() % 40000));
        for (auto& b : part) b = static_cast<unsigned char>(rng() % (16 + 48 * piece));
        io::deflate::appendLiterals(part.data(), part.size(), piece == 4, stream);
        all.insert(all.end(), part.begin(), part.end());
    }
    bool ended = false, ok = false;
    EXPECT_EQ(test::inflateRaw(stream, all.size(), ended), all);
    EXPECT_TRUE(ended);
    EXPECT_EQ(libdeflateInflate(stream, all.size(), ok), all);
    EXPECT_TRUE(ok);
    // The twin: the same pieces all non-final give every byte but never a stream end.
    Bytes open;
    io::deflate::appendLiterals(all.data(), all.size(), false, open);
    EXPECT_EQ(test::inflateRaw(open, all.size(), ended), all);
    EXPECT_FALSE(ended);
}

TEST(DeflateLiterals, CodeLengthsAreLimitedAndStillComplete) {
    std::vector<std::size_t> fibonacci(30);
    fibonacci[0] = fibonacci[1] = 1;
    for (std::size_t i = 2; i < fibonacci.size(); ++i) fibonacci[i] = fibonacci[i - 1] + fibonacci[i - 2];
    auto limited = io::deflate::limitedCodeLengths(fibonacci, 15);
    EXPECT_EQ(*std::max_element(limited.begin(), limited.end()), 15);
    EXPECT_DOUBLE_EQ(kraftSum(limited), 1.0) << "the limited code is not complete (a decoder would refuse it)";
    // The twin: with room for every length the optimal code is 29 bits deep for these counts.
    auto unlimited = io::deflate::limitedCodeLengths(fibonacci, 40);
    EXPECT_EQ(*std::max_element(unlimited.begin(), unlimited.end()), 29);
    EXPECT_DOUBLE_EQ(kraftSum(unlimited), 1.0);
    // More frequent never longer.
    for (std::size_t i = 1; i < limited.size(); ++i) EXPECT_LE(limited[i], limited[i - 1]) << i;
}

} // namespace wrinkle::io
