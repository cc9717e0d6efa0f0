// Finds and loads libwrinkle_oiio.so: $WRINKLE_IMAGE_MODULE, beside the executable, <prefix>/<libdir>/wrinkle
// for an installed <prefix>/bin/wrinkle, then the build tree it was built in.
#include "io/image_backend.h"

#include <cstdlib>
#include <dlfcn.h>
#include <mutex>
#include <system_error>
#include <vector>

#include "core/error.h"

#ifndef WRINKLE_IMAGE_MODULE_NAME
#define WRINKLE_IMAGE_MODULE_NAME "libwrinkle_oiio.so"
#endif

namespace wrinkle::io {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> candidates() {
    std::vector<fs::path> paths;
    if (const char* explicitPath = std::getenv("WRINKLE_IMAGE_MODULE")) paths.emplace_back(explicitPath);
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        paths.push_back(exe.parent_path() / WRINKLE_IMAGE_MODULE_NAME);
#ifdef WRINKLE_INSTALL_MODULE_SUBDIR
        paths.push_back(exe.parent_path().parent_path() / WRINKLE_INSTALL_MODULE_SUBDIR / WRINKLE_IMAGE_MODULE_NAME);
#endif
    }
#ifdef WRINKLE_BUILD_IMAGE_MODULE
    paths.emplace_back(WRINKLE_BUILD_IMAGE_MODULE);
#endif
    return paths;
}

ImageBackend* load() {
    std::string looked, reason;
    for (const fs::path& path : candidates()) {
        looked += (looked.empty() ? "" : ", ") + path.string();
        std::error_code ec;
        if (!fs::exists(path, ec)) continue;
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            reason = dlerror();
            continue;
        }
        auto factory = reinterpret_cast<ImageBackendFactory>(dlsym(handle, kImageBackendSymbol));
        if (factory) return factory(); // never unloaded: OpenImageIO keeps global state until exit
        reason = path.string() + " has no " + kImageBackendSymbol;
    }
    throw Error("cannot load wrinkle's OpenImageIO module " WRINKLE_IMAGE_MODULE_NAME " (looked in " + looked + ")" +
                (reason.empty() ? std::string() : ": " + reason));
}

} // namespace

ImageBackend& imageBackend() {
    static std::once_flag once;
    static ImageBackend* backend = nullptr;
    std::call_once(once, [] { backend = load(); });
    return *backend;
}

} // namespace wrinkle::io
