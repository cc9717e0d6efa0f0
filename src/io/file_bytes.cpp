#include "io/file_bytes.h"

#include <fstream>
#include <system_error>

namespace wrinkle::io {

namespace fs = std::filesystem;

bool readBoundedFile(const fs::path& path, std::uintmax_t limit, std::vector<unsigned char>& out,
                     std::string& error) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        error = fs::exists(path, ec) ? "not a regular file" : "no such file";
        return false;
    }
    std::uintmax_t size = fs::file_size(path, ec);
    if (ec) {
        error = ec.message();
        return false;
    }
    if (size > limit) {
        error = std::to_string(size) + " bytes, more than the " + std::to_string(limit) + " wrinkle reads";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    out.resize(std::size_t(size));
    if (!in || (size > 0 && !in.read(reinterpret_cast<char*>(out.data()), std::streamsize(size)))) {
        error = "cannot read it";
        return false;
    }
    return true;
}

} // namespace wrinkle::io
