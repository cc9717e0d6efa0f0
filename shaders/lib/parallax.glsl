// Beyond the lecture: parallax mapping in tangent space, on the lecture's tangent-space L and V — parallax
// mapping (Kaneko et al. 2001) with offset limiting (Welsh 2004), steep parallax mapping (McGuire & McGuire
// 2005) and parallax occlusion mapping (Tatarchuk 2006: linear search, secant refinement, steps from the view
// angle, soft self-shadowing toward the light). The height map is the bump mode's: white = high; the polygon
// is the displaced surface's top, so a texel of height h lies (1 - h) x the height scale below it — the
// surface the CPU oracle ray-marches (core/displaced_surface.h).
#ifndef WRINKLE_PARALLAX_GLSL
#define WRINKLE_PARALLAX_GLSL

#include "uniforms.h"
#include "material.glsl"

// How a tangent-plane move (scene units along T and along B, B toward the image top = -v) becomes a uv move,
// and the height scale, at this fragment.
struct ParallaxSpace {
    vec2 uvPerUnit;   // (1 / |dP/du|, 1 / |dP/dv|) of this triangle
    float heightScale; // scene units from white (the polygon) down to black
    float heightLod;   // one mip level for every height read of the fragment (see parallaxSpace)
};

// dP/du and dP/dv of the triangle from screen-space derivatives (the lecture's UVW^-1 x TriM, solved per
// fragment): P and uv are both affine over a triangle, so this is exact there. The vertex frame keeps only
// unit T and B, so the uv scale has to come from here.
ParallaxSpace parallaxSpace(vec3 position, vec2 uv) {
    ParallaxSpace s;
    vec2 dUvDx = dFdx(uv), dUvDy = dFdy(uv);
    vec3 dPdx = dFdx(position), dPdy = dFdy(position);
    float det = dUvDx.x * dUvDy.y - dUvDy.x * dUvDx.y;
    vec3 dPdu = (dPdx * dUvDy.y - dPdy * dUvDx.y) / det;
    vec3 dPdv = (dPdy * dUvDx.x - dPdx * dUvDy.x) / det;
    float lu = length(dPdu), lv = length(dPdv);
    bool usable = abs(det) > 1e-20 && lu > 1e-12 && lv > 1e-12; // a degenerate uv triangle: no parallax
    s.uvPerUnit = usable ? vec2(1.0 / lu, 1.0 / lv) : vec2(0.0);
    // parallax.x > 0: the height in scene units (--height-scale). Otherwise the bump mode's own height:
    // `maps.y` texel widths (--height-strength) of the height map along u.
    vec2 size = vec2(textureSize(heightMap, 0));
    float texelWidth = lu / size.x;
    s.heightScale = object.parallax.x > 0.0 ? object.parallax.x : (usable ? object.maps.y * texelWidth : 0.0);
    // The level of the footprint's geometric-mean width, fixed per fragment: with textureGrad inside the
    // loops (the fragment's own derivatives, or isotropic ones) llvmpipe's reads disagreed with each other,
    // and the shadow march found the field off the hit (isolated, fully shadowed pixels).
    s.heightLod = max(0.5 * log2(length(dUvDx * size) * length(dUvDy * size)), 0.0);
    return s;
}

// Depth below the polygon in [0, 1] (1 = the height map's black), at the fragment's level.
float parallaxDepth(vec2 uv, ParallaxSpace s) { return 1.0 - textureLod(heightMap, uv, s.heightLod).r; }

// The uv move of a ray going one full height-scale deep along -V (V unit, tangent space, V.z > 0). Its reach
// is capped at 10 full depths (V.z >= 0.1, 84 degrees): toward the silhouette uv ran into the hundreds, and
// llvmpipe's sampling of such coordinates took minutes per frame.
vec2 fullDepthOffset(vec3 V, ParallaxSpace s) {
    return s.heightScale * vec2(-V.x, V.y) / max(V.z, 0.1) * s.uvPerUnit; // +B is -v
}

// Tatarchuk's step count: more steps as the view turns from the normal; a named wrong way fixes it low.
int parallaxSteps(vec3 V) {
#ifdef VARIANT_FIXED_LOW_STEPS
    return 4;
#else
    return int(mix(object.parallax.z, object.parallax.y, clamp(V.z, 0.0, 1.0)) + 0.5);
#endif
}

// Kaneko 2001, one height read: uv + (1 - h(uv)) x offset. Welsh 2004 limits the offset to the view
// vector's tangent part (no 1 / V.z), so it cannot run away at grazing angles; the variant removes that.
vec2 parallaxOffset(vec2 uv, vec3 V, ParallaxSpace s) {
#ifdef VARIANT_NO_OFFSET_LIMIT
    vec2 offset = fullDepthOffset(V, s);
#else
    vec2 offset = s.heightScale * vec2(-V.x, V.y) * s.uvPerUnit;
#endif
    return uv + parallaxDepth(uv, s) * offset;
}

// Linear search along the view ray in `steps` layers of depth; returns (uv, depth) of the first layer below
// the height field, and in `previous` the layer before it (McGuire's steep parallax stops here).
vec3 linearSearch(vec2 uv, vec3 V, ParallaxSpace s, int steps, out vec3 previous) {
    vec2 offset = fullDepthOffset(V, s);
    float layer = 1.0 / float(max(steps, 1));
    previous = vec3(uv, 0.0);
    vec3 current = vec3(uv, 0.0);
    float surface = parallaxDepth(uv, s);
    for (int i = 0; i < steps && current.z < surface; ++i) {
        previous = current;
        current.z += layer;
        current.xy = uv + current.z * offset;
        surface = parallaxDepth(current.xy, s);
    }
    return current;
}

vec2 steepParallax(vec2 uv, vec3 V, ParallaxSpace s) {
    vec3 previous;
    return linearSearch(uv, V, s, parallaxSteps(V), previous).xy;
}

// Tatarchuk's refinement: the ray and the height field are lines between the last two layers; their
// crossing is the hit. Returns (uv, depth).
vec3 parallaxOcclusion(vec2 uv, vec3 V, ParallaxSpace s) {
    vec3 previous;
    vec3 current = linearSearch(uv, V, s, parallaxSteps(V), previous);
    float after = parallaxDepth(current.xy, s) - current.z;   // <= 0: the field is above the ray
    float before = parallaxDepth(previous.xy, s) - previous.z; // > 0: the ray was above the field
    float denominator = before - after;
    float t = denominator > 1e-6 ? before / denominator : 1.0;
    return mix(previous, current, clamp(t, 0.0, 1.0));
}

// Soft self-shadow (Tatarchuk 2006): march from the hit toward the light; wherever the height field stands
// above that ray, the deepest penetration (faded with distance along the ray) darkens the light.
// 1 = lit, 0 = shadowed. A light below the polygon's plane is behind the whole height field.
float parallaxShadow(vec3 hit, vec3 L, ParallaxSpace s) {
#ifdef VARIANT_NO_SELF_SHADOW
    return 1.0;
#else
    if (L.z <= 0.0) return 0.0;
    // Start on the height field itself: the refined hit lies between two layers, a little off the field, and
    // a start inside it would shadow the surface by its own error (acne).
    hit.z = parallaxDepth(hit.xy, s);
    if (hit.z <= 0.0) return 1.0; // on the top plane: nothing stands above it
    int steps = max(parallaxSteps(L), 4);
    vec2 upOffset = fullDepthOffset(vec3(-L.xy, L.z), s); // uv move per full depth climbed toward L
    float penetration = 0.0;
    for (int i = 1; i <= steps; ++i) {
        float f = float(i) / float(steps);
        float rayDepth = hit.z * (1.0 - f);
        vec2 at = hit.xy + (hit.z - rayDepth) * upOffset;
        penetration = max(penetration, (rayDepth - parallaxDepth(at, s)) * (1.0 - 0.5 * f));
    }
    // Penetration in units of the full height: under 1 % is the filtered heights' own noise (acne), 4 % or
    // more is full shadow.
    return 1.0 - clamp((penetration - 0.01) / 0.03, 0.0, 1.0);
#endif
}

#endif
