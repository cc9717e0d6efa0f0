// What the viewer's keys and mouse change: mode, BRDF, variant, debug view, camera, light. Pure state,
// no window: the key map is printed by F1 and tested without a display.
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"
#include "viewer/split_view.h"
#include "viewer/viewer_window.h"
#include "render/scene.h"

namespace wrinkle::viewer {

struct ViewerState {
    render::DrawSettings settings;
    Camera initialCamera;
    glm::vec3 initialLight{0.0f};
    glm::vec3 boundsLo{-1.0f}, boundsHi{1.0f};
    bool animateLight = false;
    float lightAngle = 0.0f; // radians the light has turned about the up axis since the start
    SplitView split;         // the right half's change; off: one rendering across the window
    SplitView lastSplit = {SplitView::Change::Mode, "", 0.5f}; // what S turns back on (empty: the default)
    bool draggingDivider = false;
    bool showUi = true; // the on-screen panels (key U)
    // Requests the loop carries out (they need the GPU or the file system).
    bool screenshot = false;
    bool reload = false;
    bool quit = false;
};

const char* viewerKeyMap();

// Applies one frame of input to the state and the scene's camera.
void applyInput(const FrameInput& input, ViewerState& state, render::Scene& scene, float aspect);
// Advances the light's animation by `dt` seconds (a fixed timestep in scripted runs).
void advanceLight(ViewerState& state, render::Scene& scene, float dt);

std::string viewerTitle(const std::string& sceneName, const ViewerState& state, double msPerFrame);

} // namespace wrinkle::viewer
