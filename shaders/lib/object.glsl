// The per-object uniform block and the material parameters it carries.
#ifndef WRINKLE_OBJECT_GLSL
#define WRINKLE_OBJECT_GLSL

#include "uniforms.h"
#include "brdf.glsl"

SurfaceParams objectSurface() {
    return SurfaceParams(object.baseColor.rgb, object.surface.x, object.surface.y, object.surface.z,
                         object.surface.w, 0.0);
}

vec3 shadeObject(vec3 N, vec3 L, vec3 V) {
    return shade(N, L, V, objectSurface(), object.lightRadiance.rgb, object.ambient.rgb);
}

#endif
