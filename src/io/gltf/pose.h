// Posing a loaded glTF scene at a time of one of its animations (glTF 2.0 §3.11, §3.7.3.3 skins, §3.7.2.2
// morph targets): node world matrices from the rest pose with the animation's channels applied, then every
// draw's model matrix, its skinned or morphed mesh, the cameras and the bounds. Cheap enough per frame: the
// file is not read again and textures are untouched.
#pragma once

#include <string>

#include "io/gltf/loader.h"

namespace wrinkle::io {

// The animation `indexOrName` names: a number is an index, anything else a name. Throws
// wrinkle::Error("<path>: ...") listing the file's animations when none matches.
int findAnimation(const GltfScene& scene, const std::string& indexOrName);

// Poses `scene` at `time` seconds of `animation` (-1: the rest pose). Throws wrinkle::Error("<path>: ...")
// when the file's animation data cannot pose its meshes (more weights than targets, a joint out of range).
void poseGltfScene(GltfScene& scene, int animation, float time, bool deformTangents = true);

} // namespace wrinkle::io
