// File arguments the image-converting commands share (see file_args.h).
#include "app/file_args.h"

#include <algorithm>
#include <cctype>

#include "app/commands.h"

namespace wrinkle::app {

namespace fs = std::filesystem;

std::string dataImageFormat(const fs::path& output, const std::string& role) {
    std::string ext = output.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".png") return "png";
    if (ext == ".tif" || ext == ".tiff") return "tiff";
    if (ext == ".exr") return "exr";
    throw UsageError(role + " must end in .png, .tif, .tiff or .exr (normal and height maps are data: JPEG's loss "
                            "would bend them), got '" + output.string() + "'");
}

bool samePath(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

} // namespace wrinkle::app
