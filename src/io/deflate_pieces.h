// One raw deflate stream (RFC 1951) written by libdeflate in independent pieces, so that several threads can
// each compress a part of it. libdeflate has no streaming API: every call writes a complete stream whose last
// block is marked final and ends at a bit position it does not report. Joining needs both fixed; a piece here
// is a run of small calls, each (but the very last of the stream) one block whose final bit is cleared and
// whose end is found from the block's own end-of-block code, followed by an empty stored block that realigns
// to a byte, as zlib's Z_SYNC_FLUSH does. Calls that cannot be joined that way (several blocks, a fixed-code
// block, an end that two bit positions would fit) are split in half and retried, down to stored blocks.
// Internal to src/io (the PNG encoder).
#pragma once

#include <cstddef>
#include <vector>

struct libdeflate_compressor;

namespace wrinkle::io::deflate {

// What a piece is made of, for tests and the encoder's choice of level.
struct PieceStats {
    std::size_t calls = 0;       // libdeflate calls that produced joinable output as they were
    std::size_t splits = 0;      // calls whose output could not be joined and were split in half
    std::size_t storedBytes = 0; // input written as stored blocks after splitting down to the floor
};

// Appends `data` to `out` as deflate blocks, from one libdeflate call when its output can be joined (give at
// most kCallBytes). `endsStream`: the stream's last piece (its last block stays final); otherwise the piece
// ends byte-aligned and not final, and the next piece may follow it directly.
void appendPiece(libdeflate_compressor* compressor, const unsigned char* data, std::size_t size, bool endsStream,
                 std::vector<unsigned char>& out, PieceStats* stats = nullptr);

// libdeflate's level 1 ends a block every 65535 input bytes or at the end of the input: calls of at most this
// many bytes come back as one block at level 1 (other levels mostly do too; PieceStats::splits counts the rest).
inline constexpr std::size_t kCallBytes = 60 * 1024;

} // namespace wrinkle::io::deflate
