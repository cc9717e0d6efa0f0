// The viewer's frame loop: input and control commands change a *requested* state; the renderer prepares it
// (pipelines, textures, meshes) before any frame is acquired; only a state that prepared is drawn. A request
// that fails is reported and dropped, and the last state that drew goes on drawing — nothing a person types
// can leave a fence, semaphore or command buffer half-used.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "render/render_session.h"
#include "render/scene.h"
#include "viewer/animation_player.h"
#include "viewer/control_file.h"
#include "viewer/shader_watcher.h"
#include "viewer/frame_times.h"
#include "viewer/scene_loader.h"
#include "viewer/split_difference.h"
#include "viewer/ui_overlay.h"
#include "viewer/ui_panels.h"
#include "viewer/viewer_controls.h"
#include "viewer/viewer_window.h"

namespace wrinkle::viewer {

// Rebuilds the scene from the command line with scene flags replaced (`set OPTION VALUE`): flag name without
// "--" and value, in the order given. Throws wrinkle::Error (or a usage error) for a bad flag or file.
using SceneRebuilder = std::function<render::Scene(const std::vector<std::pair<std::string, std::string>>&)>;

constexpr VkSampleCountFlagBits kViewerSamples = VK_SAMPLE_COUNT_1_BIT; // the window draws single-sampled

struct ViewerOptions {
    render::Scene scene;
    render::DrawSettings settings;
    std::string sceneName;
    int frames = 0;   // 0: until the window closes
    float dt = 0.0f;  // fixed light-animation step per frame; 0: wall-clock time
    bool animateLight = false;
    VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
    std::optional<std::filesystem::path> control;
    std::optional<std::filesystem::path> exitScreenshot; // --screenshot: the last frame of a --frames run
    SceneRebuilder rebuild;
    bool ui = true;            // the on-screen panels (false: --no-ui; key U toggles them)
    bool screenshotUi = false; // --screenshot-ui: screenshots show the panels (and the split's divider)
    float uiScale = 0.0f;      // --ui-scale; 0: the screen's content scale
    std::vector<std::string> sceneChoices, textureChoices; // for the panels' buttons
};

class ViewerLoop {
  public:
    ViewerLoop(ViewerWindow& window, render::RenderSession& session, ViewerOptions options);
    ~ViewerLoop(); // waits for the device first: the timers, UI buffers and swapchain may be in use
    // Draws until the window closes, `quit`, or --frames; returns the exit status (1 on validation messages).
    int run();

  private:
    void handleControl();
    // The panels, built last in a frame so that they show what it draws; what they ask for is applied in
    // the next frame, as control lines and key presses, before the control file's.
    void buildUi();
    void filterForUi(FrameInput& input);
    void applyUiCommands();
    UiFacts uiFacts() const;
    void apply(const ControlCommand& command, const std::string& line);
    void setSceneFlag(const std::string& option, const std::string& value);
    bool prepareRequested(); // adopts the requested state when it prepares; else reports and reverts
    void prepareSides(const render::Scene& scene); // the left settings and, when split, the right's
    // The mode whose scene is built: a side that samples textures needs the textured scene.
    std::string sceneMode() const;
    void applySplit(const ControlCommand& command);
    void updateSplitDifference(bool now);
    // A mode that samples textures needs the scene `render --mode` would build for it (the default pattern
    // on procedural scenes): the scene is rebuilt when a request crosses between textured and untextured
    // modes, and by `set`. Throws what the rebuild or its prepare throws; false without a scene source.
    bool rebuildScene(const std::vector<std::pair<std::string, std::string>>& flags, bool keepView);
    void adoptScene(render::Scene scene, bool keepView); // prepares it and draws it from now on; throws
    // `open`: builds the scene with the file on a worker; the old scene draws until takeLoadedScene().
    void startOpen(const std::string& role, const std::string& path, const std::string& line);
    void takeLoadedScene();
    void reloadShadersIfAsked();
    void poseIfPlaying(float dt); // an animated scene's next pose, prepared before it is drawn
    bool drawOneFrame(VkExtent2D extent, float elapsed);
    gpu::Swapchain::Passes framePasses();
    void finishScreenshot(const Image8& shot);
    void frameDone();

    ViewerWindow& window_;
    render::RenderSession& session_;
    ViewerOptions options_;
    std::unique_ptr<gpu::Swapchain> swapchain_;
    ShaderWatcher watcher_;
    std::optional<ControlFile> control_;
    ViewerState state_;                  // what input asked for; settings may not have prepared yet
    AnimationPlayer player_;             // the scene's clips, when it has any
    render::DrawSettings good_;          // the last settings that prepared
    SplitView goodSplit_;                // the last split that prepared (its right side)
    SplitDifference difference_;
    SceneLoader loader_; // its worker touches only its own members and a copy of the rebuilder
    std::unique_ptr<UiOverlay> ui_;
    UiRequests uiRequests_; // what the last frame's panels asked for
    FrameTimes times_;
    std::vector<float> panel_; // the main panel: x, y, w, h in window units
    int windowWidth_ = 0;      // in window units (HiDPI: not pixels)
    std::vector<std::pair<std::string, std::string>> sceneFlags_; // `set` flags that built the scene
    bool sceneTextured_ = false; // built for a mode that samples textures
    int drawn_ = 0;
    int framesUntilDone_ = -1;
    std::string framesLine_;                              // the `frames N` line to answer when they are drawn
    std::optional<std::filesystem::path> screenshotPath_; // a `screenshot PATH` not taken yet
    std::string screenshotLine_;
    double smoothedMs_ = 0.0;
};

// Prints a line "wrinkle view: TEXT" to stdout at once (the tests and scripts read it as it comes).
void say(const std::string& text);
// The last line said that began "cannot" (what went wrong, for the overlay); empty when none.
const std::string& lastProblem();

} // namespace wrinkle::viewer
