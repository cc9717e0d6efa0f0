#include "viewer/shader_watcher.h"

#include <system_error>

namespace wrinkle::viewer {

ShaderWatcher::ShaderWatcher(std::filesystem::path dir) : dir_(std::move(dir)), seen_(scan()) {
    lastLook_ = std::chrono::steady_clock::now();
}

std::map<std::filesystem::path, std::filesystem::file_time_type> ShaderWatcher::scan() const {
    std::map<std::filesystem::path, std::filesystem::file_time_type> times;
    std::error_code error;
    for (auto it = std::filesystem::recursive_directory_iterator(dir_, error);
         !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
        if (it->is_regular_file(error)) times[it->path()] = it->last_write_time(error);
    }
    return times;
}

bool ShaderWatcher::changed(std::chrono::milliseconds interval) {
    auto now = std::chrono::steady_clock::now();
    if (now - lastLook_ < interval) return false;
    lastLook_ = now;
    auto times = scan();
    if (times == seen_) return false;
    seen_ = std::move(times);
    return true;
}

} // namespace wrinkle::viewer
