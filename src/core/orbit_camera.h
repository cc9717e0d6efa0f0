// Orbit, pan and zoom of a Camera around its target: what the viewer's mouse does. The camera itself is
// the state, so an untouched orbit camera is exactly the camera it was given (the viewer's first frame
// matches `wrinkle render` with the same flags).
#pragma once

#include <glm/glm.hpp>

#include "core/camera.h"

namespace wrinkle {

// Rotates the eye around the target: `yaw` about the up axis, `pitch` about the camera's right axis
// (radians), keeping the eye off the poles.
void orbit(Camera& camera, float yaw, float pitch);
// Moves eye and target together, in view-plane units scaled by the distance (dx right, dy up).
void pan(Camera& camera, float dx, float dy);
// Multiplies the eye's distance to the target by `factor` (> 0), within [1e-3, 1e4].
void zoom(Camera& camera, float factor);
// Near and far planes that hold a sphere (centre, radius) seen from the camera's eye, near kept above
// 1/1000 of the distance so depth precision survives.
void fitClipPlanes(Camera& camera, glm::vec3 centre, float radius);
// A camera looking at the centre of the box [lo, hi] from `direction`, far enough that the bounding
// sphere fits the vertical and horizontal field of view.
Camera frameBounds(const Camera& like, glm::vec3 lo, glm::vec3 hi, float aspect,
                   glm::vec3 direction = {0.0f, 0.25f, 1.0f});

} // namespace wrinkle
