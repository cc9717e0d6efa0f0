// `wrinkle tangents`: bakes MikkTSpace's tangent frames (core/mikktspace.h; per triangle the lecture's
// UVW^-1 x TriM) into a glTF file as TANGENT attributes (glTF 2.0 §3.7.2.1), so other viewers draw what
// wrinkle draws, and what the normal maps were baked for.
// The work is io/gltf/writer; this file is flags and the report line.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "request/args.h"
#include "app/commands.h"
#include "io/gltf/writer.h"

namespace wrinkle::app {
namespace {

constexpr const char* kHelp = R"(usage: wrinkle tangents IN.gltf|IN.glb OUT.gltf|OUT.glb [--force]

Rewrites every drawn primitive of a glTF 2.0 model with MikkTSpace's tangent frames, the ones normal
maps are baked against (Blender's convention: uv fed as (u, 1 - v), w kept): T = dP/du per triangle
(the lecture's UVW^-1 x TriM); per vertex, the triangles grouped by shared edges and uv orientation,
each one's unit T projected into the plane of N and weighted by its corner angle there; handedness
w = +-1 from the uv orientation, so that the bitangent w cross(N, T) follows -dP/dv, as glTF's
top-left uv origin asks. A vertex gets one frame per group, so vertices are split where
MikkTSpace gives several (mirrored uvs, fans of separate triangles, normals against the winding):
the output may have more vertices than the input; the report says how many.

Each drawn primitive is written as POSITION, NORMAL, TEXCOORD_0, TANGENT (vec4) and 32-bit indices,
as a triangle list (strips and fans converted; missing normals made flat). Attributes the rebuilt
vertices do not carry (COLOR_n, JOINTS_n, WEIGHTS_n, other TEXCOORD_n) and morph targets are dropped,
each with a warning. Materials, textures, nodes, cameras and animations are kept. The output stands
alone: all buffers become one, images move into it; .glb is binary, .gltf embeds its buffer as a data
URI. It is written to a temporary file beside OUT and renamed into place.

options:
  --force       replace OUT when it exists
  -h, --help    this text

OUT must differ from IN. Exit status: 0 done, 1 a model could not be read or written, 2 a usage mistake.
)";

} // namespace

int runTangents(const std::vector<std::string>& argv) {
    if (wantsHelp(argv)) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    Args args(argv, {"force", "help"}, {});
    if (args.positionals().size() != 2)
        throw UsageError("expects two paths, IN and OUT; got " + std::to_string(args.positionals().size()) +
                         " (see --help)");
    const std::filesystem::path input = args.positionals()[0], output = args.positionals()[1];
    std::error_code ec;
    if (!args.flag("force") && std::filesystem::exists(output, ec))
        throw UsageError(output.string() + " exists; pass --force to replace it");

    const io::TangentRewriteReport r = io::writeGltfWithTangents(input, output);
    for (const std::string& warning : r.warnings) std::printf("warning: %s\n", warning.c_str());
    std::printf("%s -> %s: %zu primitive(s) rewritten, vertices %zu -> %zu (%zu split where MikkTSpace gives a vertex "
                "several frames)%s\n",
                input.string().c_str(), output.string().c_str(), r.primitives, r.verticesBefore, r.verticesAfter,
                r.splitVertices,
                r.withoutUvs ? (", " + std::to_string(r.withoutUvs) + " without uvs written without TANGENT").c_str()
                             : "");
    return 0;
}

} // namespace wrinkle::app
