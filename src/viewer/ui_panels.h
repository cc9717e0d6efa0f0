// The overlay's panels (issue 18): scene, mode, BRDF, variant, debug view, split, light, material, camera,
// texture and the frame-time graph. Data-driven: modes, debug views, variants and BRDFs come from
// render's tables, so a mode or variant added there appears here without an edit. What needs the loop
// (a mode, a scene flag, a file) is asked for as a control-file line, served exactly as the control file's;
// what draws at once from the scene's uniforms (light, material factors, field of view) is edited in place.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/scene.h"
#include "viewer/frame_times.h"
#include "viewer/viewer_controls.h"

namespace wrinkle::viewer {

struct UiFacts {
    float scale = 1.0f; // the UI's content scale (HiDPI)
    std::string sceneName;
    std::vector<std::string> sceneChoices;   // procedural scenes `set scene` takes
    std::vector<std::string> textureChoices; // patterns `set texture` takes
    const FrameTimes* times = nullptr;
    std::string timingSetting; // the setting the frames now drawn are timed under
    std::string flatSetting;   // the same with mode flat (its median, where measured, is the reference)
    std::optional<double> difference; // the split's, when on
    std::string status;               // the last error or what is loading, for a person
};

struct UiRequests {
    std::vector<std::string> commands; // control-file lines
    std::vector<int> keys;             // key presses (GLFW codes) for what the keys already do
};

// Builds the panels for this frame; returns where the main panel is (window units: x, y, w, h).
std::vector<float> drawPanels(ViewerState& state, render::Scene& scene, const UiFacts& facts, UiRequests& out);

} // namespace wrinkle::viewer
