// The HTML report of a `wrinkle check` run (--report DIR): DIR/index.html, one section per case, worst first
// (errors, failures, then the rest by how close they came to their tolerance), each with expected | actual |
// diff heat map | FLIP error map and its metrics beside the tolerances; the pictures are files in
// DIR/images/, linked, so the page stays small and opens from a CI artifact.
#pragma once

#include <filesystem>
#include <vector>

#include "check/results.h"

namespace wrinkle::check {

// Cases in the report's order: the worst first.
std::vector<const CaseResult*> worstFirst(const std::vector<CaseResult>& cases);

// Writes the pictures of every case that kept them (RunOptions::keepImages), then the page; each file through a
// temporary file and a rename.
void writeHtmlReport(const std::filesystem::path& dir, const RunSummary& run);

} // namespace wrinkle::check
