// Turns the scene flags shared by `render` and `view` into a render::Scene.
#pragma once

#include <string>
#include <vector>

#include "request/args.h"
#include "request/asset_cache.h"
#include "render/scene.h"

namespace wrinkle::request {

// The flags every scene-drawing command accepts (names without the leading "--"), and its switches.
const std::vector<std::string>& sceneOptionNames();
const std::vector<std::string>& sceneSwitchNames();
// The options that name a file (a suite gives them relative to itself); --scene only when not procedural.
const std::vector<std::string>& sceneFileOptionNames();
// The --help text for them.
const char* sceneOptionsHelp();

std::vector<std::string> proceduralSceneNames();

// What the draws of a scene will read, so that a glTF scene decodes only those textures.
struct SceneReads {
    // The mode reads textures, so a procedural scene without any gets the default pattern (and a glTF
    // primitive without uvs is drawn in the renderer's fallback mode, with a warning).
    bool textures = true;
    bool normalMaps = true;        // some mode drawn samples the normal map
    bool metallicRoughness = true; // some draw shades with Cook-Torrance (Blinn-Phong reads neither)
};

// `aspect` (width / height) frames a glTF scene's bounds.
// `assets`: keeps meshes and decoded textures for later requests (`wrinkle check`); null: nothing is kept.
render::Scene buildScene(const Args& args, const SceneReads& reads, float aspect = 1.0f, AssetCache* assets = nullptr);

// The pieces buildScene assembles, shared with the glTF scene.
void applyLightFlags(const Args& args, render::Scene& scene, glm::vec3 defaultLight); // --light..., --lights
void applyDisplayFlags(const Args& args, render::Scene& scene, Tonemap fallback);      // --exposure, --tonemap
// --fov, checked; and with it --eye and --target, the camera's own as defaults (eye == target refused).
float fieldOfViewFlag(const Args& args);
void applyCameraFlags(const Args& args, Camera& camera);
Material materialFlags(const Args& args);          // --base-color, --metallic, --roughness, ...
render::MaterialMaps textureFileFlags(const Args& args, AssetCache& assets); // --albedo, --normal, --height and their scales

} // namespace wrinkle::request
