// Constants of the shading model, defined once for GLSL (#include "shading_constants.h") and C++.
// Plain #defines only: this file must stay valid in both languages.
#ifndef WRINKLE_SHADING_CONSTANTS_H
#define WRINKLE_SHADING_CONSTANTS_H

#define WRINKLE_PI 3.14159265358979323846
// Fresnel reflectance at normal incidence of a dielectric (Cook-Torrance, metallic = 0).
#define WRINKLE_DIELECTRIC_F0 0.04
// Guards the Cook-Torrance denominator 4 (N.L)(N.V) at grazing angles.
#define WRINKLE_CT_EPSILON 1e-4
// The background (clear) colour, linear RGB; images are sRGB-encoded on output.
#define WRINKLE_BACKGROUND_R 0.02
#define WRINKLE_BACKGROUND_G 0.022
#define WRINKLE_BACKGROUND_B 0.028

#endif
