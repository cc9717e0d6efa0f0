// Playing an animated scene's clips in the viewer (the animation issue: play, pause, scrub, speed, next
// clip), by re-posing the scene's objects each frame through render::SceneAnimations — the file is not
// read again. The light and camera keys are untouched; a still scene makes every request a polite no-op.
#pragma once

#include <optional>
#include <string>

#include "render/scene.h"

namespace wrinkle::viewer {

class AnimationPlayer {
  public:
    // Takes the scene's clips (and the clip and time it was built at); none: nothing to play.
    void adopt(const render::Scene& scene);
    bool active() const { return animations_ && index_ >= 0; }

    // Keys: Space play/pause, N next clip, comma/period scrub -/+0.1 s, minus/equal half/double speed.
    // Returns whether the key was one of these.
    bool onKey(int key);
    // Control-file verbs: `animation N|NAME|off`, `time SECONDS`, `play`, `pause`, `speed FACTOR`.
    // Returns the reason when the request cannot be done.
    std::optional<std::string> command(const std::string& verb, const std::string& argument);

    // Advances the clock by `dt` seconds when playing (looping at the clip's end); true when the pose to
    // draw changed since the last posed().
    bool advance(float dt);
    void poseInto(render::Scene& scene);

    std::string status() const; // "Walk 0.42/0.71 s x1" for the title; empty when still

  private:
    std::shared_ptr<const render::SceneAnimations> animations_;
    int index_ = -1;
    float time_ = 0.0f, speed_ = 1.0f;
    bool playing_ = true, dirty_ = false;
};

} // namespace wrinkle::viewer
