// A whole file read into memory, refusing what is not a regular file (a fifo that never ends, /dev/zero)
// and files over a size limit. Internal to src/io: the glTF reader and the PNG and JPEG decoders use it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wrinkle::io {

// False with a one-line `error` (without the file name) when the file cannot be read whole.
bool readBoundedFile(const std::filesystem::path& path, std::uintmax_t limit, std::vector<unsigned char>& out,
                     std::string& error);

} // namespace wrinkle::io
