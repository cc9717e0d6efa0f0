// Beyond the lecture: the exact surface the parallax modes approximate (Kaneko 2001, McGuire & McGuire 2005,
// Tatarchuk 2006). The CPU oracle ray-marches the displaced height field P + s·(h(u,v) − 1)·N — the polygon
// is its top (white), black lies s below — on a quad and on a sphere, with a fine step and bisection to the
// crossing, and shadows each hit with a second march toward the light.
#pragma once

#include <functional>

#include <glm/glm.hpp>

#include "core/image.h"
#include "core/reference_renderer.h"

namespace wrinkle {

struct DisplacedHeight {
    HeightFn height;                              // h(uv) in [0, 1], white = high
    std::function<glm::vec2(glm::vec2)> gradient; // (dh/du, dh/dv), for the exact normal
    float scale = 0.05f;                          // s: model units from white down to black
};

struct DisplacedOptions {
    // March step: at most this far in uv along the surface per step (the quad's side or the sphere's
    // half circumference per uv), and at most scale / depthSteps in depth; then bisection to the crossing.
    float uvStep = 1.0f / 4096.0f;
    int depthSteps = 64;
    int bisections = 30;
    bool shadows = true; // hard shadows: the hit's light visibility from a march toward the light
    // Empty: shade with the displaced surface's exact normal. Otherwise the tangent-space normal of a map at
    // the hit's uv, in the frame of the undisplaced surface there: the hit is exact, the shading normal is the
    // map's (for surfaces where no normal map matches the displacement exactly, e.g. a sphere's uv).
    TangentNormalFn shadingNormal;
};

struct DisplacedImage {
    ImageF colour;     // linear RGBA, alpha = coverage (renderReferenceQuad's conventions)
    ImageF visibility; // 1 channel: 1 lit, 0 shadowed, -1 no hit
};

// The quad of `quad` (its size and model; its tangentNormal is ignored) displaced by `height`.
DisplacedImage renderDisplacedQuad(const ReferenceView& view, const TexturedQuad& quad, const DisplacedHeight& height,
                                   const DisplacedOptions& options = {});
// makeUvSphere's parametrisation (u = longitude / 2pi from +Z toward +X, v = colatitude / pi from +Y).
DisplacedImage renderDisplacedSphere(const ReferenceView& view, const AnalyticSphere& sphere,
                                     const DisplacedHeight& height, const DisplacedOptions& options = {});

} // namespace wrinkle
