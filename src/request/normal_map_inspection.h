// What `wrinkle inspect` finds in a normal map, as data: the evidence of src/normalmap, the convention the
// file or its name declares, the verdict, and the faults, each one line with the number behind it. Shared by
// `inspect` (which prints it) and `render --normal` (which warns when the convention disagrees).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/height_to_normal.h"
#include "io/image_io.h"
#include "normalmap/convention.h"
#include "normalmap/encoding_checks.h"
#include "normalmap/normal_field.h"
#include "normalmap/tiling.h"

namespace wrinkle::request {

struct DeclaredConvention {
    GreenAxis green = GreenAxis::YUp;
    std::string source; // "metadata wrinkle:convention" or "file name"
};

struct NormalMapInspection {
    std::filesystem::path path;
    io::ImageInfo info;
    bool normalMap = false; // false: the faults say why; no evidence beyond `encoding` was gathered
    std::optional<normalmap::EncodingReport> encoding;
    normalmap::NormalField field; // decoded as the encoding check found right
    normalmap::CurlEvidence curl;
    std::optional<normalmap::ReintegrationEvidence> reintegration;
    normalmap::TilingEvidence tiling;
    std::optional<GreenAxis> verdict; // the curl's, unless the reintegration disagrees
    std::vector<DeclaredConvention> declared;
    std::vector<std::string> faults; // one line each, with its numbers
};

// Reads and judges `path`. `expected`: a convention the caller requires (a fault when the verdict differs).
// `reintegrate`: run the second opinion (two integrations; ~0.4 s for 1024² on 2 cores). Throws wrinkle::Error
// when the file cannot be read or is smaller than 3x3.
NormalMapInspection inspectNormalMap(const std::filesystem::path& path, std::optional<GreenAxis> expected,
                                     bool reintegrate);

// Judges an 8-bit image already in memory (as `render --normal` holds it); `path` only names it.
NormalMapInspection inspectNormalMap(const Image8& image, const std::filesystem::path& path,
                                     std::optional<GreenAxis> expected, bool reintegrate);

// The convention a file name says, from tokens such as NormalGL, _dx, -OpenGL, DirectX (none: it says none).
std::optional<GreenAxis> conventionInName(const std::filesystem::path& path);

// For `render --normal FILE --normal-convention C`: the warning inspect's verdict gives when it disagrees with
// C (the curl first; the reintegration only when the curl disagrees, so an agreeing map costs one pass).
std::optional<std::string> conventionWarning(const Image8& image, const std::filesystem::path& path,
                                             GreenAxis declared);

std::string conventionName(GreenAxis green); // "OpenGL (y-up)" / "DirectX (y-down)"

} // namespace wrinkle::request
