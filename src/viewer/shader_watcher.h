// Notices edits under the shader folder by polling modification times (a few dozen files: cheaper and
// more portable than inotify, and it sees editors that replace files by rename).
#pragma once

#include <chrono>
#include <filesystem>
#include <map>

namespace wrinkle::viewer {

class ShaderWatcher {
  public:
    explicit ShaderWatcher(std::filesystem::path dir);
    // True when a file changed, appeared or vanished since the last call that returned true. Looks at the
    // disk at most every `interval`.
    bool changed(std::chrono::milliseconds interval = std::chrono::milliseconds(200));

  private:
    std::map<std::filesystem::path, std::filesystem::file_time_type> scan() const;
    std::filesystem::path dir_;
    std::map<std::filesystem::path, std::filesystem::file_time_type> seen_;
    std::chrono::steady_clock::time_point lastLook_;
};

} // namespace wrinkle::viewer
