// A raw deflate stream (RFC 1951) inflated by zlib, an inflater independent of the encoders under test.
#pragma once

#include <vector>

#include <zlib.h>

namespace wrinkle::test {

// The whole stream inflated; `ended` says whether zlib met the final block.
inline std::vector<unsigned char> inflateRaw(const std::vector<unsigned char>& stream, std::size_t expected,
                                             bool& ended) {
    std::vector<unsigned char> out(expected + 1024);
    z_stream z{};
    inflateInit2(&z, -15);
    z.next_in = const_cast<unsigned char*>(stream.data());
    z.avail_in = uInt(stream.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    ended = inflate(&z, Z_FINISH) == Z_STREAM_END;
    out.resize(z.total_out);
    inflateEnd(&z);
    return out;
}

} // namespace wrinkle::test
