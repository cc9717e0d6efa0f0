// Writing a file so that a failure never leaves half of it: write to a hidden temporary name in the same
// folder (a rename within a file system is atomic), then rename it over the target. Used by every writer
// of wrinkle: images, glTF models, benchmark JSON.
#pragma once

#include <filesystem>

namespace wrinkle::io {

class TemporaryFile {
  public:
    // A name beside `target`, hidden, unique to this process and call, ending in the target's extension
    // (some writers choose the format by it).
    explicit TemporaryFile(const std::filesystem::path& target);
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile(); // removes the temporary file unless commit() renamed it

    const std::filesystem::path& path() const { return path_; }
    // Renames the finished file over the target; throws wrinkle::Error("<target>: ...") when it cannot.
    void commit();

  private:
    std::filesystem::path target_, path_;
    bool committed_ = false;
};

} // namespace wrinkle::io
