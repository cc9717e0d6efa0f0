// Joining libdeflate's outputs into one deflate stream (RFC 1951 §3.2.3 block headers, §3.2.7 dynamic codes,
// §3.2.4 stored blocks); see deflate_pieces.h. The end of a block is found from its end-of-block code: libdeflate
// pads its last byte with zero bits, so the block ends at the one position p in the last byte where the code's
// bits end and only zeros follow. When that position is not unique the call is split instead, so the join is
// exact whenever it is made, never a guess.
#include "io/deflate_pieces.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

#include <libdeflate.h>

namespace wrinkle::io::deflate {
namespace {

// Bits in deflate order: bit q of the stream is bit q % 8 of byte q / 8.
struct BitReader {
    const unsigned char* bytes;
    std::size_t size;
    std::size_t position = 0; // in bits
    bool overrun = false;

    unsigned bit(std::size_t q) const { return (bytes[q >> 3] >> (q & 7)) & 1u; }
    unsigned read(int count) { // LSB first, as header fields are stored
        unsigned value = 0;
        for (int i = 0; i < count; ++i) {
            if (position >= size * 8) return overrun = true, 0;
            value |= bit(position++) << i;
        }
        return value;
    }
};

// Decodes one symbol of a canonical Huffman code given by its code lengths (codes are stored MSB first).
std::optional<int> decodeSymbol(BitReader& in, const std::array<int, 16>& countPerLength,
                                const std::vector<int>& symbolsByCode) {
    int code = 0, first = 0, index = 0;
    for (int length = 1; length < 16; ++length) {
        code |= int(in.read(1));
        if (in.overrun) return std::nullopt;
        const int count = countPerLength[std::size_t(length)];
        if (code - first < count) return symbolsByCode[std::size_t(index + code - first)];
        index += count;
        first = (first + count) << 1;
        code <<= 1;
    }
    return std::nullopt;
}

struct CanonicalCode {
    std::array<int, 16> countPerLength{};
    std::vector<int> symbolsByCode;
    explicit CanonicalCode(const std::vector<int>& lengths) {
        for (int length : lengths) ++countPerLength[std::size_t(length)];
        countPerLength[0] = 0;
        for (int length = 1; length < 16; ++length)
            for (std::size_t s = 0; s < lengths.size(); ++s)
                if (lengths[s] == length) symbolsByCode.push_back(int(s));
    }
};

struct EndOfBlockCode {
    unsigned code = 0;
    int length = 0;
};

// The literal/length code lengths of a dynamic block (§3.2.7), read far enough to know symbol 256's code.
std::optional<EndOfBlockCode> dynamicEndOfBlock(const unsigned char* bytes, std::size_t size) {
    BitReader in{bytes, size, 3};
    const int literalCodes = int(in.read(5)) + 257;
    in.read(5); // distance code count: not needed
    const int precodeLengths = int(in.read(4)) + 4;
    static constexpr int kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    std::vector<int> precode(19, 0);
    for (int i = 0; i < precodeLengths; ++i) precode[std::size_t(kOrder[i])] = int(in.read(3));
    if (in.overrun) return std::nullopt;
    const CanonicalCode pre(precode);
    std::vector<int> lengths;
    while (int(lengths.size()) < literalCodes) {
        std::optional<int> symbol = decodeSymbol(in, pre.countPerLength, pre.symbolsByCode);
        if (!symbol) return std::nullopt;
        if (*symbol < 16) {
            lengths.push_back(*symbol);
            continue;
        }
        if (*symbol == 16 && lengths.empty()) return std::nullopt;
        const int repeat = *symbol == 16 ? 3 + int(in.read(2)) : *symbol == 17 ? 3 + int(in.read(3)) : 11 + int(in.read(7));
        const int value = *symbol == 16 ? lengths.back() : 0;
        lengths.insert(lengths.end(), std::size_t(repeat), value);
    }
    if (in.overrun) return std::nullopt;
    lengths.resize(std::size_t(literalCodes)); // a repeat may run on into the distance lengths
    EndOfBlockCode end;
    end.length = lengths[256];
    if (end.length == 0) return std::nullopt;
    // §3.2.2: the first code of each length follows from the counts of the shorter ones.
    std::array<unsigned, 16> count{}, next{};
    for (int length : lengths) ++count[std::size_t(length)];
    count[0] = 0;
    for (int bits = 1; bits < 16; ++bits) next[std::size_t(bits)] = (next[std::size_t(bits - 1)] + count[std::size_t(bits - 1)]) << 1;
    end.code = next[std::size_t(end.length)];
    for (int s = 0; s < 256; ++s) end.code += lengths[std::size_t(s)] == end.length ? 1u : 0u;
    return end;
}

// The bit position where a one-block libdeflate output ends, when exactly one position in its last byte fits.
std::optional<std::size_t> blockEnd(const unsigned char* bytes, std::size_t size, const EndOfBlockCode& end) {
    const BitReader in{bytes, size};
    std::optional<std::size_t> found;
    for (std::size_t p = size * 8; p > (size - 1) * 8; --p) {
        if (p < size * 8 && in.bit(p)) break; // from here down, a set bit would lie in the padding
        if (p < std::size_t(end.length) + 3) break;
        bool matches = true;
        for (int i = 0; i < end.length && matches; ++i) // code bits are stored MSB first
            matches = in.bit(p - std::size_t(end.length) + std::size_t(i)) == ((end.code >> (end.length - 1 - i)) & 1u);
        if (!matches) continue;
        if (found) return std::nullopt; // two positions fit: not decidable from the bits alone
        found = p;
    }
    return found;
}

void appendStored(const unsigned char* data, std::size_t size, bool endsStream, std::vector<unsigned char>& out) {
    do {
        const std::size_t length = std::min<std::size_t>(size, 65535);
        const bool final = endsStream && length == size;
        out.push_back(final ? 1 : 0); // BFINAL, BTYPE 00, then padding to the byte
        out.insert(out.end(), {static_cast<unsigned char>(length), static_cast<unsigned char>(length >> 8),
                               static_cast<unsigned char>(~length), static_cast<unsigned char>(~length >> 8)});
        out.insert(out.end(), data, data + length);
        data += length;
        size -= length;
    } while (size > 0);
}

// Appends one-block output made non-final and realigned; false when it cannot be joined exactly.
bool appendJoined(std::vector<unsigned char>& compressed, std::vector<unsigned char>& out) {
    const std::size_t size = compressed.size();
    if (size == 0 || !(compressed[0] & 1u)) return false; // the first block is not the last: several blocks
    const unsigned type = (compressed[0] >> 1) & 3u;
    std::size_t endBit = 0;
    if (type == 0) {
        endBit = size * 8; // a stored block ends on a byte
    } else if (type == 2) {
        std::optional<EndOfBlockCode> code = dynamicEndOfBlock(compressed.data(), size);
        std::optional<std::size_t> end = code ? blockEnd(compressed.data(), size, *code) : std::nullopt;
        if (!end) return false;
        endBit = *end;
    } else {
        return false; // fixed codes end in seven zero bits: any padding would fit
    }
    compressed[0] &= 0xFEu; // not the final block any more
    out.insert(out.end(), compressed.begin(), compressed.end());
    if (type == 0) return true;
    // An empty stored block: its three header bits sit in the zero padding when there is room, else in one
    // more zero byte; then LEN 0, NLEN 0xFFFF on the byte boundary.
    if (size * 8 - endBit < 3) out.push_back(0);
    out.insert(out.end(), {0x00, 0x00, 0xFF, 0xFF});
    return true;
}

constexpr std::size_t kSmallestSplit = 4096; // below this, stored blocks cost at most 0.1 % of the image

} // namespace

void appendPiece(libdeflate_compressor* compressor, const unsigned char* data, std::size_t size, bool endsStream,
                 std::vector<unsigned char>& out, PieceStats* stats) {
    std::vector<unsigned char> compressed(libdeflate_deflate_compress_bound(compressor, size));
    compressed.resize(libdeflate_deflate_compress(compressor, data, size, compressed.data(), compressed.size()));
    if (compressed.empty()) { // libdeflate found no room: cannot happen with its own bound, but stay valid
        appendStored(data, size, endsStream, out);
        if (stats) stats->storedBytes += size;
        return;
    }
    if (endsStream) {
        out.insert(out.end(), compressed.begin(), compressed.end());
        if (stats) ++stats->calls;
        return;
    }
    if (appendJoined(compressed, out)) {
        if (stats) ++stats->calls;
        return;
    }
    if (size < kSmallestSplit) {
        appendStored(data, size, false, out);
        if (stats) stats->storedBytes += size;
        return;
    }
    if (stats) ++stats->splits;
    appendPiece(compressor, data, size / 2, false, out, stats);
    appendPiece(compressor, data + size / 2, size - size / 2, false, out, stats);
}

} // namespace wrinkle::io::deflate
