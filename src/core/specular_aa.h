// Beyond the lecture: specular anti-aliasing of normal maps — Toksvig, "Mipmapping Normal Maps" (JGT 10(3), 2005)
// and Tokuyoshi & Kaplanyan, "Improved Geometric Specular Antialiasing" (I3D 2019). The CPU side of
// shaders/lib/specular_aa.glsl, the same formulas term for term: the spread of the normals a pixel covers as an
// alpha^2 (Beckmann/GGX slope variance) added to the material's, for both BRDFs.
#pragma once

namespace wrinkle {

// Toksvig: the alpha^2 the normals add, from the length of their (mip-filtered) average: 2 (1 - |n|) / |n|,
// |n| clamped to [1e-4, 1].
float toksvigSpread(float averagedNormalLength);
// Tokuyoshi & Kaplanyan 2019: from the summed squared screen-space derivatives of the unit normal,
// min(2 sigma^2 sum, kappa) with sigma^2 = 1 / (2 pi), kappa = 0.18.
float kaplanyanSpread(float summedSquaredDerivatives);
// The Blinn-Phong exponent widened by `spread` through alpha^2 = 2 / s: s / (1 + s spread / 2).
float widenedShininess(float shininess, float spread);
// The Cook-Torrance roughness (alpha = roughness^2) widened by `spread`: (min(roughness^4 + spread, 1))^(1/4).
float widenedRoughness(float roughness, float spread);

} // namespace wrinkle
