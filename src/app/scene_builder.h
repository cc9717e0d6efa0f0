// Turns the scene flags shared by `render` and `view` into a render::Scene.
#pragma once

#include <string>
#include <vector>

#include "app/args.h"
#include "render/scene.h"

namespace wrinkle::app {

// The flags every scene-drawing command accepts (names without the leading "--").
const std::vector<std::string>& sceneOptionNames();
// The --help text for them.
const char* sceneOptionsHelp();

std::vector<std::string> proceduralSceneNames();

// `textured`: the mode reads textures, so a scene without any gets the default pattern.
render::Scene buildScene(const Args& args, bool textured);

} // namespace wrinkle::app
