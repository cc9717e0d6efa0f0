// --lights: punctual lights (KHR_lights_punctual's types and units) written on the command line, and the same
// syntax written back, so that a file's lights can be given by hand or replaced.
#pragma once

#include <string>
#include <vector>

#include "core/punctual_light.h"

namespace wrinkle::request {

// "TYPE key=value ...; TYPE ..." with TYPE point, spot or directional and keys pos=X,Y,Z (world),
// dir=X,Y,Z (where the light shines, world), color=R,G,B (linear), intensity=I (cd; lux for directional),
// range=R (0: infinite), inner=RAD, outer=RAD (spot cone half-angles). Throws UsageError naming the bad part.
std::vector<PunctualLight> parseLightList(const std::string& text);

// The syntax parseLightList reads, every number with 9 significant digits (float round trip is exact).
std::string formatLightList(const std::vector<PunctualLight>& lights);

} // namespace wrinkle::request
