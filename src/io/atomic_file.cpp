#include "io/atomic_file.h"

#include <atomic>
#include <string>
#include <system_error>

#include <unistd.h>

#include "core/error.h"

namespace wrinkle::io {

namespace fs = std::filesystem;

TemporaryFile::TemporaryFile(const fs::path& target) : target_(target) {
    static std::atomic<unsigned> counter{0};
    std::string name = ".";
    name.append(target.stem().string()).append(".tmp-").append(std::to_string(::getpid()));
    name.append("-").append(std::to_string(counter++)).append(target.extension().string());
    path_ = target.parent_path() / name;
}

TemporaryFile::~TemporaryFile() {
    if (committed_) return;
    std::error_code ignored;
    fs::remove(path_, ignored);
}

void TemporaryFile::commit() {
    std::error_code ec;
    fs::rename(path_, target_, ec);
    if (ec) throw Error(target_.string() + ": cannot move the finished file into place: " + ec.message());
    committed_ = true;
}

} // namespace wrinkle::io
