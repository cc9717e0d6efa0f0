#include "io/deflate_huffman.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>

namespace wrinkle::io::deflate {
namespace {

// Bits LSB first into bytes, as deflate stores them.
class BitWriter {
  public:
    explicit BitWriter(std::vector<unsigned char>& out) : out_(out) {}
    void put(std::uint64_t bits, int count) {
        buffer_ |= bits << filled_;
        filled_ += count;
        while (filled_ >= 8) {
            out_.push_back(static_cast<unsigned char>(buffer_));
            buffer_ >>= 8;
            filled_ -= 8;
        }
    }
    void alignToByte() {
        if (filled_ > 0) put(0, 8 - filled_);
    }
    int pending() const { return filled_; }

  private:
    std::vector<unsigned char>& out_;
    std::uint64_t buffer_ = 0;
    int filled_ = 0;
};

// Canonical codes (§3.2.2) for the lengths, bit-reversed so they can be written LSB first.
std::vector<std::uint32_t> canonicalCodes(const std::vector<int>& lengths) {
    std::array<std::uint32_t, 17> count{}, next{};
    for (int length : lengths) ++count[std::size_t(length)];
    count[0] = 0;
    for (int bits = 1; bits <= 16; ++bits) next[std::size_t(bits)] = (next[std::size_t(bits - 1)] + count[std::size_t(bits - 1)]) << 1;
    std::vector<std::uint32_t> codes(lengths.size(), 0);
    for (std::size_t s = 0; s < lengths.size(); ++s) {
        const int length = lengths[s];
        if (length == 0) continue;
        std::uint32_t code = next[std::size_t(length)]++, reversed = 0;
        for (int i = 0; i < length; ++i) reversed |= ((code >> i) & 1u) << (length - 1 - i);
        codes[s] = reversed;
    }
    return codes;
}

} // namespace

std::vector<int> limitedCodeLengths(const std::vector<std::size_t>& frequencies, int limit) {
    const std::size_t n = frequencies.size();
    std::vector<std::size_t> used;
    for (std::size_t s = 0; s < n; ++s)
        if (frequencies[s] > 0) used.push_back(s);
    // Deflate wants at least two codes in a tree that is used (a lone symbol gets length 1 with a partner).
    for (std::size_t s = 0; used.size() < 2 && s < n; ++s)
        if (std::find(used.begin(), used.end(), s) == used.end()) used.push_back(s);
    std::sort(used.begin(), used.end(), [&](std::size_t a, std::size_t b) {
        return frequencies[a] != frequencies[b] ? frequencies[a] < frequencies[b] : a < b;
    });
    // Huffman's merge with two queues over the sorted leaves: nodes 0..m-1 leaves, m.. internal.
    const std::size_t m = used.size();
    std::vector<std::size_t> weight(2 * m), parent(2 * m, 0);
    for (std::size_t i = 0; i < m; ++i) weight[i] = std::max<std::size_t>(frequencies[used[i]], 1);
    std::size_t leaf = 0, inner = m, made = m;
    auto smallest = [&]() {
        if (leaf < m && (inner >= made || weight[leaf] <= weight[inner])) return leaf++;
        return inner++;
    };
    while (made < 2 * m - 1) {
        std::size_t a = smallest(), b = smallest();
        weight[made] = weight[a] + weight[b];
        parent[a] = parent[b] = made++;
    }
    std::vector<int> depth(2 * m - 1, 0);
    for (std::size_t i = 2 * m - 2; i-- > 0;) depth[i] = depth[parent[i]] + 1;
    // Counts per length, then JPEG Annex K.3's repair of lengths over the limit (keeps the Kraft sum at 1).
    std::vector<std::size_t> perLength(std::size_t(std::max(limit, *std::max_element(depth.begin(), depth.begin() + long(m)))) + 1, 0);
    for (std::size_t i = 0; i < m; ++i) ++perLength[std::size_t(depth[i])];
    for (std::size_t i = perLength.size() - 1; i > std::size_t(limit); --i)
        while (perLength[i] > 0) {
            std::size_t j = i - 2;
            while (perLength[j] == 0) --j;
            perLength[i] -= 2;
            perLength[i - 1] += 1;
            perLength[j + 1] += 2;
            perLength[j] -= 1;
        }
    // The shortest codes to the most frequent symbols.
    std::vector<int> lengths(n, 0);
    std::size_t next = m; // walk from the most frequent leaf down
    for (int length = 1; length <= limit; ++length)
        for (std::size_t k = 0; k < perLength[std::size_t(length)]; ++k) lengths[used[--next]] = length;
    return lengths;
}

void appendLiterals(const unsigned char* data, std::size_t size, bool endsStream, std::vector<unsigned char>& out) {
    std::vector<std::size_t> frequency(257, 0);
    for (std::size_t i = 0; i < size; ++i) ++frequency[data[i]];
    frequency[256] = 1; // end of block
    const std::vector<int> literalLengths = limitedCodeLengths(frequency, 15);
    const std::vector<std::uint32_t> literalCodes = canonicalCodes(literalLengths);

    // The code lengths to send: 257 literal/length codes, then one distance code of length 0 ("no distance
    // codes at all", §3.2.7), each as a symbol 0-15 of the code-length alphabet (no run-length symbols).
    std::vector<int> sent(literalLengths);
    sent.push_back(0);
    std::vector<std::size_t> precodeFrequency(19, 0);
    for (int length : sent) ++precodeFrequency[std::size_t(length)];
    const std::vector<int> precodeLengths = limitedCodeLengths(precodeFrequency, 7);
    const std::vector<std::uint32_t> precodeCodes = canonicalCodes(precodeLengths);
    static constexpr int kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    int precodeCount = 19;
    while (precodeCount > 4 && precodeLengths[std::size_t(kOrder[precodeCount - 1])] == 0) --precodeCount;

    out.reserve(out.size() + size + 256);
    BitWriter bits(out);
    bits.put(endsStream ? 1u : 0u, 1); // BFINAL
    bits.put(2u, 2);                   // BTYPE 10: dynamic Huffman codes
    bits.put(0u, 5);                   // HLIT: 257 literal/length codes
    bits.put(0u, 5);                   // HDIST: 1 distance code
    bits.put(std::uint64_t(precodeCount - 4), 4);
    for (int i = 0; i < precodeCount; ++i) bits.put(std::uint64_t(precodeLengths[std::size_t(kOrder[i])]), 3);
    for (int length : sent) bits.put(precodeCodes[std::size_t(length)], precodeLengths[std::size_t(length)]);
    for (std::size_t i = 0; i < size; ++i) bits.put(literalCodes[data[i]], literalLengths[data[i]]);
    bits.put(literalCodes[256], literalLengths[256]);
    if (endsStream) {
        bits.alignToByte();
        return;
    }
    // An empty stored block (BFINAL 0, BTYPE 00), padded to the byte, LEN 0, NLEN 0xFFFF: the next piece
    // starts on a byte.
    bits.put(0u, 3);
    bits.alignToByte();
    out.insert(out.end(), {0x00, 0x00, 0xFF, 0xFF});
}

} // namespace wrinkle::io::deflate
