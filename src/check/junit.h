// JUnit XML of a `wrinkle check` run, the dialect GitHub, GitLab and Jenkins display: one <testsuite> per run,
// one <testcase> per case, <failure> with the metrics for a failed case, <error> for one that could not be
// judged. The files of several shards are read side by side by those tools (a glob), or concatenated.
#pragma once

#include <filesystem>

#include "check/results.h"

namespace wrinkle::check {

std::string junitXml(const RunSummary& run);
void writeJunit(const std::filesystem::path& file, const RunSummary& run); // atomically

std::string xmlEscaped(const std::string& text);

} // namespace wrinkle::check
