// A glTF file as a render::Scene: one SceneObject per drawn primitive with its node's model matrix and its
// material, a camera that frames the bounds (or one of the file's), a light placed from the bounds.
#pragma once

#include <filesystem>

#include "request/args.h"
#include "request/scene_builder.h"
#include "render/scene.h"

namespace wrinkle::request {

// True when `name` (a --scene value) names a glTF file rather than a procedural scene.
bool isGltfPath(const std::string& name);

// `reads.textures`: the mode samples textures through uvs, so the primitives without uvs are named in one
// warning (the renderer draws them in render::kFallbackMode); the textures no draw reads are not decoded. Prints the loader's warnings to stderr, one line each,
// prefixed with the file.
// The loaded file is kept in `assets` by its path and the load options, for later requests.
render::Scene buildGltfScene(const Args& args, const std::filesystem::path& path, const SceneReads& reads,
                             float aspect, AssetCache& assets);

} // namespace wrinkle::request
