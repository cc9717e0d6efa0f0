// Opening files off the frame (issue 18): a model or an image is read and its scene built on a worker
// thread while the window goes on drawing the old scene; the loop takes the new scene (and prepares it on
// the GPU) once it is ready. A file that fails leaves the old scene; the error is reported.
#pragma once

#include <filesystem>
#include <functional>
#include <future>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "render/scene.h"

namespace wrinkle::viewer {

using SceneFlags = std::vector<std::pair<std::string, std::string>>;

// What `open [model|albedo|normal|height] PATH` (or a dropped file) asks for: the scene flag it sets.
// Without a role a .gltf/.glb is a model and anything else a base-colour image. A string for a person when
// the role is not one of those.
std::variant<std::pair<std::string, std::string>, std::string> openFlag(const std::string& role,
                                                                      const std::filesystem::path& path);

struct LoadedScene {
    std::optional<render::Scene> scene; // none: the build threw
    std::string error;
    SceneFlags flags;  // the scene flags it was built with
    std::string line;  // the request, to answer "done LINE"
    bool keepView = true;
};

class SceneLoader {
  public:
    ~SceneLoader(); // waits for a load in flight
    // Starts building on a worker; false (nothing started) while another load is in flight.
    bool start(std::function<render::Scene()> build, SceneFlags flags, std::string line, bool keepView);
    bool busy() const { return pending_.valid(); }
    // The finished load, once; none while it runs or when nothing was started.
    std::optional<LoadedScene> finished();
    const std::string& loading() const { return line_; }

  private:
    std::future<std::optional<render::Scene>> pending_;
    std::string error_;
    SceneFlags flags_;
    std::string line_;
    bool keepView_ = true;
};

} // namespace wrinkle::viewer
