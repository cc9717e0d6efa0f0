// File arguments the image-converting commands share (height2normal, normal2height, inspect --fix).
#pragma once

#include <filesystem>
#include <string>

namespace wrinkle::app {

// "png", "tiff" or "exr" from the output's extension; anything else is a UsageError naming `role` (e.g.
// "NORMAL"): data maps must not go through JPEG's loss.
std::string dataImageFormat(const std::filesystem::path& output, const std::string& role);

// Whether two paths name the same file (existing or not), so a command never overwrites its own input.
bool samePath(const std::filesystem::path& a, const std::filesystem::path& b);

} // namespace wrinkle::app
