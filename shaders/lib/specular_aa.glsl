// Beyond the lecture: specular anti-aliasing of normal maps — Toksvig, "Mipmapping Normal Maps" (JGT 10(3), 2005)
// and Tokuyoshi & Kaplanyan, "Improved Geometric Specular Antialiasing" (I3D 2019; after Kaplanyan, Hill, Patney &
// Lefohn 2016, "Filtering Distributions of Normals for Shading Antialiasing"). A distant normal-mapped pixel covers
// many normals; one sharp lobe around their mean sparkles. Both methods widen the lobe by the spread of those
// normals, as an alpha^2 (the Beckmann/GGX slope variance) added to the material's, one number for both BRDFs.
// The pipeline defines SPECULAR_AA_TOKSVIG or SPECULAR_AA_KAPLANYAN (render/modes.h SpecularAa); without either,
// nothing changes. src/core/specular_aa.h holds the same formulas for the CPU (checked there against the average
// of the sharp lobe over Gaussian-spread normals, worked out by quadrature).
#ifndef WRINKLE_SPECULAR_AA_GLSL
#define WRINKLE_SPECULAR_AA_GLSL

#include "brdf.glsl"

// Tokuyoshi & Kaplanyan 2019, Listing 1: the variance of the pixel's filter kernel (a Gaussian fitted to the
// pixel's box, 1 / (2 pi)) and the clamp on the alpha^2 it may add (theirs, 0.18).
const float WRINKLE_SPECULAR_AA_SIGMA2 = 0.15915494;
const float WRINKLE_SPECULAR_AA_KAPPA = 0.18;

// The alpha^2 the pixel's normals add. `filtered`: the decoded normal as the (mip-mapped, trilinear) sampler
// returned it, NOT renormalised; `N`: the unit shading normal the BRDF gets.
float specularAaSpread(vec3 filtered, vec3 N) {
#if defined(SPECULAR_AA_TOKSVIG)
    // Toksvig: normals spread with angular variance sigma^2 (per axis) average to a vector of length
    // 1 / (1 + sigma^2), so sigma^2 = (1 - |n|) / |n|; his Blinn-Phong s' = s / (1 + s sigma^2) is the lobe's
    // variance 1/s plus sigma^2. Beckmann's slopes have variance alpha^2 / 2 per axis, so the same spread adds
    // 2 sigma^2 to alpha^2 (and alpha^2 = 2/s gives Toksvig's s' back exactly: widenSpecularLobe).
    float len = clamp(length(filtered), 1e-4, 1.0); // an 8-bit flat texel decodes a hair over 1
    return 2.0 * (1.0 - len) / len;
#elif defined(SPECULAR_AA_KAPLANYAN)
    // Tokuyoshi & Kaplanyan 2019: the normal's screen-space derivatives, scaled by the kernel's variance, are
    // the projected-space variance of the normals inside the pixel's footprint; 2x that is alpha^2, clamped.
    vec3 dx = dFdx(N), dy = dFdy(N);
    return min(2.0 * WRINKLE_SPECULAR_AA_SIGMA2 * (dot(dx, dx) + dot(dy, dy)), WRINKLE_SPECULAR_AA_KAPPA);
#else
    return 0.0;
#endif
}

// The BRDF's lobe widened by s.normalSpread: GGX's alpha^2 = roughness^4 directly (capped at 1); Blinn-Phong
// through alpha^2 = 2 / s (Beckmann's equivalent exponent, Walter et al. 2007, for the sharp lobes that alias),
// so s' = 2 / (2/s + spread) = s / (1 + s spread / 2). The energy normalisation (s + 8) / (8 pi) follows s'.
void widenSpecularLobe(inout SurfaceParams s) {
#if defined(SPECULAR_AA_TOKSVIG) || defined(SPECULAR_AA_KAPLANYAN)
    float a2 = s.roughness * s.roughness * s.roughness * s.roughness;
    s.roughness = sqrt(sqrt(min(a2 + s.normalSpread, 1.0)));
    s.shininess = s.shininess / (1.0 + 0.5 * s.shininess * s.normalSpread);
    s.normalSpread = 0.0;
#endif
}

#endif
