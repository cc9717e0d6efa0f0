// What `wrinkle render` is asked to do, parsed from its flags: shared by the CLI, the golden suite and
// the viewer, so a golden case line is exactly a command line.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "request/args.h"
#include "request/asset_cache.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace wrinkle::request {

struct RenderRequest {
    render::DrawSettings settings;
    render::Scene scene;
    glm::ivec2 size{512, 512};
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool allModes = false;
    std::optional<std::filesystem::path> output;
};

// The option and switch names `render` accepts (the scene's, the device's and its own).
std::set<std::string> renderOptionNames();
std::set<std::string> renderSwitchNames();
const char* renderOptionsHelp();

// Throws UsageError for bad flags and wrinkle::Error for unreadable texture files. `modesChangeLive` (the
// viewer): every texture is decoded, since any mode may be drawn; otherwise only what the request's draws read.
// `assets`: meshes and textures kept across requests (null: none kept).
RenderRequest parseRenderRequest(const Args& args, bool modesChangeLive = false, AssetCache* assets = nullptr);

// The options whose value names a file (see sceneFileOptionNames).
const std::vector<std::string>& renderFileOptionNames();

// --pom-steps MIN,MAX, checked (UsageError naming the flag).
render::ParallaxSteps parallaxStepsFlag(const Args& args);
// --specular-aa none|toksvig|kaplanyan (UsageError listing the names).
render::SpecularAa specularAaFlag(const Args& args);

// "-o FILE" is "--output FILE".
std::vector<std::string> expandShortOptions(std::vector<std::string> args);

} // namespace wrinkle::request
