// LDR-FLIP's filters and constants (Andersson et al. 2020, sections 3.1-3.3): the contrast-sensitivity
// kernels of the three opponent channels and the edge and point detectors, sized for a number of pixels per
// degree of visual angle. Internal to compare (flip.cpp).
#pragma once

#include <vector>

namespace wrinkle::compare::flip {

// The paper's constants: colour exponent qc, the colour remap's knee pc (a share of the largest
// difference) and its value there pt; the feature detectors' width w in degrees, and feature exponent qf.
inline constexpr float kQc = 0.7f, kPc = 0.4f, kPt = 0.95f, kW = 0.082f, kQf = 0.5f;

using Taps = std::vector<float>; // 2 * radius + 1 weights, the centre in the middle

struct Kernels {
    int spatialRadius = 0, featureRadius = 0;
    // Along one axis. Y and Cx are filtered by one Gaussian each along x, then along y; Cz's filter is a
    // sum of two 2-D Gaussians: each is run separably and the two results added.
    Taps achromatic, redGreen, blueYellow1, blueYellow2;
    Taps gauss, edge, point; // a Gaussian and its first and second derivatives, for normalised luminance
};

Kernels makeKernels(float pixelsPerDegree);

// The largest colour difference in the sRGB gamut (between green and blue), after the exponent qc.
float largestColourDifference();

} // namespace wrinkle::compare::flip
