#include "viewer/scene_loader.h"

#include <algorithm>
#include <cctype>

namespace wrinkle::viewer {

std::variant<std::pair<std::string, std::string>, std::string> openFlag(const std::string& role,
                                                                      const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    std::string chosen = role;
    if (chosen.empty()) chosen = extension == ".gltf" || extension == ".glb" ? "model" : "albedo";
    if (chosen == "model") return std::pair<std::string, std::string>{"scene", path.string()};
    if (chosen == "albedo" || chosen == "normal" || chosen == "height")
        return std::pair<std::string, std::string>{chosen, path.string()};
    return "open takes model, albedo, normal or height before the path, not '" + role + "'";
}

SceneLoader::~SceneLoader() {
    if (pending_.valid()) pending_.wait();
}

bool SceneLoader::start(std::function<render::Scene()> build, SceneFlags flags, std::string line, bool keepView) {
    if (pending_.valid()) return false;
    flags_ = std::move(flags), line_ = std::move(line), keepView_ = keepView;
    error_.clear();
    pending_ = std::async(std::launch::async, [this, build = std::move(build)]() -> std::optional<render::Scene> {
        try {
            return build();
        } catch (const std::exception& e) {
            error_ = e.what(); // read only after the future is ready
            return std::nullopt;
        }
    });
    return true;
}

std::optional<LoadedScene> SceneLoader::finished() {
    if (!pending_.valid() || pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
    LoadedScene loaded{pending_.get(), error_, std::move(flags_), std::move(line_), keepView_};
    line_.clear();
    return loaded;
}

} // namespace wrinkle::viewer
