// Deflate blocks of literals only (RFC 1951 §3.2.5 with no length/distance pairs, §3.2.7 dynamic codes): the
// fastest encoding that still compresses, for data where LZ77 finds almost no repeats — a normal map baked from
// a noisy height field is such data, and there libdeflate's level 1 spends 5x the time for 1 % less size.
// Internal to src/io (the PNG encoder, beside deflate_pieces.h).
#pragma once

#include <cstddef>
#include <vector>

namespace wrinkle::io::deflate {

// Appends `data` as one dynamic block of literals. `endsStream`: the block is final and the stream ends
// with it; otherwise it is not final and an empty stored block realigns to a byte (as Z_SYNC_FLUSH does),
// so the next piece may follow directly. Any size, 0 included.
void appendLiterals(const unsigned char* data, std::size_t size, bool endsStream, std::vector<unsigned char>& out);

// Code lengths of at most `limit` bits for `frequencies` (zero frequency: length 0), optimal before the
// limit is applied and repaired after it as JPEG's Annex K.3 does. At least two symbols get a code.
std::vector<int> limitedCodeLengths(const std::vector<std::size_t>& frequencies, int limit);

} // namespace wrinkle::io::deflate
