#include "viewer/viewer_controls.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/orbit_camera.h"
#include "render/modes.h"

namespace wrinkle::viewer {

namespace {
constexpr float kRadiansPerPixel = 0.008f;
constexpr float kLightSpeed = 0.8f; // radians per second
constexpr double kDividerGrab = 6.0; // window units either side of the divider a press grabs it
constexpr float kDividerStep = 0.05f;

const std::vector<std::string> kNumberedModes = {"flat", "vertex", "fragment", "bump", "normalmap-object",
                                                 "normalmap-tangent"};

template <typename T>
T nextOf(const std::vector<T>& list, const T& current) {
    auto it = std::find(list.begin(), list.end(), current);
    return it == list.end() || it + 1 == list.end() ? list.front() : *(it + 1);
}

std::vector<std::string> debugModes() {
    std::vector<std::string> names;
    for (const auto& m : render::modes())
        if (m.debugView) names.push_back(m.name);
    return names;
}

std::vector<std::string> variantsFor(const std::string& mode) {
    std::vector<std::string> names{"none"};
    for (const auto& v : render::variants())
        if (std::find(v.modes.begin(), v.modes.end(), mode) != v.modes.end()) names.push_back(v.name);
    return names;
}

void setMode(ViewerState& state, const std::string& mode) {
    state.settings.mode = mode;
    auto valid = variantsFor(mode);
    if (std::find(valid.begin(), valid.end(), state.settings.variant) == valid.end()) state.settings.variant = "none";
}

void placeLight(ViewerState& state, render::Scene& scene) {
    glm::vec3 centre = (state.boundsLo + state.boundsHi) * 0.5f;
    glm::mat4 turn = glm::rotate(glm::mat4(1.0f), state.lightAngle, glm::vec3(0.0f, 1.0f, 0.0f));
    scene.light.position = centre + glm::vec3(turn * glm::vec4(state.initialLight - centre, 0.0f));
}
} // namespace

const char* viewerKeyMap() {
    return R"(wrinkle view keys:
  1..6        flat, vertex, fragment, bump, normalmap-object, normalmap-tangent
  D           next debug view (normal, tangent, bitangent, handedness, uv, normal-map texel, height)
  B           switch BRDF (Blinn-Phong / Cook-Torrance)
  V           next wrong-way variant that applies to the mode (none first)
  left drag   orbit       right/middle drag  pan       wheel  zoom
  F           frame the scene           R  reset the camera
  arrows      move the light around / up and down      L  pause or run the light's animation
  P, F12      screenshot (PNG, same readback path as `wrinkle render`)
  F5          reload shaders (they also reload by themselves when a file under the shader folder changes)
  S           split the window: right half another mode (the current one's lecture partner), again: off
  [ ]         move the divider          left drag on the divider  move it
  Space       play or pause an animated model's clip      N  next clip
  , .         scrub the clip back / on by 0.1 s          - =  half / double speed
  U           show or hide the on-screen panels (never in screenshots unless --screenshot-ui)
  drop a file on the window: a .gltf/.glb opens as the scene, an image as the base colour (with Shift
              held: the normal map, Ctrl: the height map); the old scene draws until the new is ready
  F1, H       print this key map        Esc, Q  quit
)";
}

namespace {
void toggleSplit(ViewerState& state) {
    if (state.split.on()) {
        state.lastSplit = state.split;
        state.split.change = SplitView::Change::Off;
    } else {
        state.split = state.lastSplit.value.empty() ? defaultSplit(state.settings, state.split.at) : state.lastSplit;
    }
}

// A press within reach of the divider grabs it; while held, the divider follows the cursor and the camera
// stays still. True while the divider is held.
bool dragDivider(const FrameInput& input, ViewerState& state) {
    if (!state.split.on() || input.windowWidth <= 0 || !input.leftDown) {
        state.draggingDivider = false;
        return false;
    }
    double divider = state.split.at * input.windowWidth;
    if (input.leftPressed && std::abs(input.cursorX - divider) <= kDividerGrab) state.draggingDivider = true;
    if (state.draggingDivider) state.split.at = std::clamp(float(input.cursorX / input.windowWidth), 0.0f, 1.0f);
    return state.draggingDivider;
}
} // namespace

void applyInput(const FrameInput& input, ViewerState& state, render::Scene& scene, float aspect) {
    for (int key : input.keysPressed) {
        if (key >= GLFW_KEY_1 && key <= GLFW_KEY_6) setMode(state, kNumberedModes[std::size_t(key - GLFW_KEY_1)]);
        switch (key) {
        case GLFW_KEY_D:
            setMode(state, nextOf(debugModes(), state.settings.mode));
            break;
        case GLFW_KEY_B:
            state.settings.brdf = state.settings.brdf == Brdf::BlinnPhong ? Brdf::CookTorrance : Brdf::BlinnPhong;
            break;
        case GLFW_KEY_V:
            state.settings.variant = nextOf(variantsFor(state.settings.mode), state.settings.variant);
            break;
        case GLFW_KEY_F:
            scene.camera = frameBounds(scene.camera, state.boundsLo, state.boundsHi, aspect,
                                       scene.camera.eye - scene.camera.target);
            break;
        case GLFW_KEY_R:
            scene.camera = state.initialCamera;
            break;
        case GLFW_KEY_LEFT:
        case GLFW_KEY_RIGHT:
            state.lightAngle += key == GLFW_KEY_LEFT ? -0.1f : 0.1f;
            placeLight(state, scene);
            break;
        case GLFW_KEY_UP:
        case GLFW_KEY_DOWN:
            state.initialLight.y += key == GLFW_KEY_UP ? 0.25f : -0.25f;
            placeLight(state, scene);
            break;
        case GLFW_KEY_L:
            state.animateLight = !state.animateLight;
            break;
        case GLFW_KEY_S:
            toggleSplit(state);
            break;
        case GLFW_KEY_U:
            state.showUi = !state.showUi;
            break;
        case GLFW_KEY_LEFT_BRACKET:
        case GLFW_KEY_RIGHT_BRACKET:
            state.split.at = std::clamp(state.split.at + (key == GLFW_KEY_LEFT_BRACKET ? -kDividerStep : kDividerStep),
                                        0.0f, 1.0f);
            break;
        case GLFW_KEY_P:
        case GLFW_KEY_F12:
            state.screenshot = true;
            break;
        case GLFW_KEY_F5:
            state.reload = true;
            break;
        case GLFW_KEY_F1:
        case GLFW_KEY_H:
            std::fputs(viewerKeyMap(), stdout);
            std::fflush(stdout);
            break;
        case GLFW_KEY_ESCAPE:
        case GLFW_KEY_Q:
            state.quit = true;
            break;
        default:
            break;
        }
    }
    bool holdingDivider = dragDivider(input, state);
    if (!holdingDivider && (input.dragX != 0 || input.dragY != 0))
        orbit(scene.camera, -float(input.dragX) * kRadiansPerPixel, -float(input.dragY) * kRadiansPerPixel);
    if (input.panX != 0 || input.panY != 0) pan(scene.camera, -float(input.panX) * 0.002f, float(input.panY) * 0.002f);
    if (input.scroll != 0) zoom(scene.camera, std::pow(0.9f, float(input.scroll)));
}

void advanceLight(ViewerState& state, render::Scene& scene, float dt) {
    if (!state.animateLight) return;
    state.lightAngle += kLightSpeed * dt;
    placeLight(state, scene);
}

std::string viewerTitle(const std::string& sceneName, const ViewerState& state, double msPerFrame) {
    char text[256];
    std::snprintf(text, sizeof text, "wrinkle — %s | %s | %s | variant %s | %.2f ms/frame", sceneName.c_str(),
                  state.settings.mode.c_str(), render::brdfName(state.settings.brdf).c_str(),
                  state.settings.variant.c_str(), msPerFrame);
    std::string title = text;
    if (state.split.on()) title += " | split: " + state.split.value;
    return title;
}

} // namespace wrinkle::viewer
