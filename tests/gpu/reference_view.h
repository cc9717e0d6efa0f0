// The CPU oracle's view of a render::Scene: its camera, its one light and the first object's material.
#pragma once

#include "core/reference_renderer.h"
#include "render/scene.h"

namespace wrinkle::test {

inline ReferenceView referenceViewOf(const render::Scene& scene, Brdf brdf, int size) {
    ReferenceView view;
    view.camera = scene.camera;
    view.width = size;
    view.height = size;
    view.light.position = scene.light.position;
    view.light.radiance = scene.light.color * scene.light.intensity;
    view.light.ambient = scene.ambient;
    view.material = scene.objects[0].material;
    view.brdf = brdf;
    return view;
}

} // namespace wrinkle::test
