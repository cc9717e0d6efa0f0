// A picture of the report (--sheet FILE): the worst cases one row each, expected | actual | diff | FLIP map,
// labelled, on one PNG — for a README, a pull-request comment or a chat message, where a page cannot go.
#pragma once

#include <filesystem>

#include "check/results.h"

namespace wrinkle::check {

// The `rows` worst cases that kept their images (RunOptions::keepImages), each picture fitted into a
// `cell`-pixel square. Throws wrinkle::Error when no case has images.
Image8 reportSheet(const RunSummary& run, int rows = 6, int cell = 160);

} // namespace wrinkle::check
