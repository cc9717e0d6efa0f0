// Procedural meshes (procedural.h): every one is a grid over a parametrised surface, with the uv grid laid
// out so that dP/du points along +u in the image and v grows downward (glTF), hence tangent w = +1.
#include "core/procedural.h"

#include "core/error.h"
#include "core/tangent_frames.h"

#include <cmath>
#include <string>

namespace wrinkle {
namespace {

constexpr float kTwoPi = 6.28318530717959f;
constexpr float kPi = 3.14159265358979f;

struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
};

void requireAtLeast(int value, int minimum, const char* what) {
    if (value < minimum)
        throw Error(std::string(what) + " must be at least " + std::to_string(minimum) + ", got " +
                    std::to_string(value));
}

// Appends the vertices (i, j), i in [0, columns], j in [firstRow, lastRow], of a grid `rows` quads tall,
// row by row; `surface` maps the grid parameter (i / columns, j / rows) to a point. Returns the first index.
template <typename Surface>
std::uint32_t appendGridVertices(Mesh& mesh, int columns, int rows, int firstRow, int lastRow,
                                 Surface surface) {
    auto first = std::uint32_t(mesh.vertices.size());
    for (int j = firstRow; j <= lastRow; ++j) {
        for (int i = 0; i <= columns; ++i) {
            SurfacePoint p = surface(glm::vec2(float(i) / float(columns), float(j) / float(rows)));
            mesh.vertices.push_back(Vertex{p.position, p.normal, p.uv, glm::vec4(0.0f)});
        }
    }
    return first;
}

// Two triangles per quad of a vertex grid `columns + 1` wide. Corner a = (i, j) is the quad's top-left in
// the image (u right, v down), and (a, below a, right of a) is counter-clockwise seen from the front.
void appendGridQuads(Mesh& mesh, std::uint32_t first, int columns, int quadRows) {
    auto stride = std::uint32_t(columns + 1);
    for (int j = 0; j < quadRows; ++j) {
        for (int i = 0; i < columns; ++i) {
            std::uint32_t a = first + std::uint32_t(j) * stride + std::uint32_t(i);
            std::uint32_t b = a + 1;
            std::uint32_t c = a + stride;
            std::uint32_t d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
    }
}

template <typename Surface>
void appendGrid(Mesh& mesh, int columns, int rows, Surface surface) {
    appendGridQuads(mesh, appendGridVertices(mesh, columns, rows, 0, rows, surface), columns, rows);
}

Mesh finished(Mesh mesh) {
    mesh.hasUvs = true;
    mesh.hasTangents = false;
    buildTangentFrames(mesh);
    return mesh;
}

SurfacePoint planePoint(glm::vec2 g, float size) {
    return {{(g.x - 0.5f) * size, (0.5f - g.y) * size, 0.0f}, {0.0f, 0.0f, 1.0f}, g};
}

} // namespace

Mesh makeUvSphere(int segments, int rings, float radius) {
    requireAtLeast(segments, 3, "sphere segments");
    requireAtLeast(rings, 2, "sphere rings");
    auto spherePoint = [radius](glm::vec2 uv) {
        float phi = kTwoPi * uv.x;
        float theta = kPi * uv.y;
        glm::vec3 n{std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
        return SurfacePoint{radius * n, n, uv};
    };
    Mesh mesh;
    // Rings 1 .. rings-1 form a grid; each pole gets one vertex per segment, at the segment's middle u, so
    // that no triangle degenerates to a line and every pole corner has a usable uv.
    std::uint32_t body = appendGridVertices(mesh, segments, rings, 1, rings - 1, spherePoint);
    appendGridQuads(mesh, body, segments, rings - 2);
    auto stride = std::uint32_t(segments + 1);
    std::uint32_t lastRow = body + std::uint32_t(rings - 2) * stride;
    for (int pole = 0; pole < 2; ++pole) {
        auto first = std::uint32_t(mesh.vertices.size());
        for (int i = 0; i < segments; ++i) {
            glm::vec2 uv{(float(i) + 0.5f) / float(segments), float(pole)};
            SurfacePoint p = spherePoint(uv);
            p.normal = {0.0f, pole == 0 ? 1.0f : -1.0f, 0.0f}; // sin(pi) is not exactly 0 in float
            p.position = radius * p.normal;
            mesh.vertices.push_back(Vertex{p.position, p.normal, p.uv, glm::vec4(0.0f)});
            auto top = std::uint32_t(i);
            if (pole == 0)
                mesh.indices.insert(mesh.indices.end(), {first + top, body + top, body + top + 1});
            else
                mesh.indices.insert(mesh.indices.end(), {lastRow + top, first + top, lastRow + top + 1});
        }
    }
    return finished(std::move(mesh));
}

Mesh makeTorus(int majorSegments, int minorSegments, float majorRadius, float minorRadius) {
    requireAtLeast(majorSegments, 3, "torus major segments");
    requireAtLeast(minorSegments, 3, "torus minor segments");
    if (!(minorRadius > 0.0f && majorRadius > minorRadius))
        throw Error("torus needs major radius > minor radius > 0");
    Mesh mesh;
    // v = 0 on top of the tube and grows over the outside downward, like the sphere's colatitude.
    appendGrid(mesh, majorSegments, minorSegments, [&](glm::vec2 uv) {
        float phi = kTwoPi * uv.x;
        float psi = kTwoPi * uv.y;
        glm::vec3 radial{std::sin(phi), 0.0f, std::cos(phi)};
        glm::vec3 n = std::sin(psi) * radial + glm::vec3(0.0f, std::cos(psi), 0.0f);
        return SurfacePoint{majorRadius * radial + minorRadius * n, n, uv};
    });
    return finished(std::move(mesh));
}

Mesh makePlane(int divisions, float size) {
    requireAtLeast(divisions, 1, "plane divisions");
    Mesh mesh;
    appendGrid(mesh, divisions, divisions, [size](glm::vec2 g) { return planePoint(g, size); });
    return finished(std::move(mesh));
}

Mesh makeCube(float halfSize) {
    struct Face {
        glm::vec3 normal, right, up; // right = +u, up = the image's top; cross(normal, right) == up
    };
    const Face faces[6] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    };
    Mesh mesh;
    for (const Face& f : faces) {
        appendGrid(mesh, 1, 1, [&](glm::vec2 uv) {
            glm::vec3 p =
                halfSize * (f.normal + (2.0f * uv.x - 1.0f) * f.right + (1.0f - 2.0f * uv.y) * f.up);
            return SurfacePoint{p, f.normal, uv};
        });
    }
    return finished(std::move(mesh));
}

Mesh makeMirroredStrip(int divisions, float size) {
    requireAtLeast(divisions, 2, "mirrored strip divisions");
    if (divisions % 2 != 0)
        throw Error("mirrored strip divisions must be even (the mirror seam is a grid column)");
    Mesh mesh;
    appendGrid(mesh, divisions, divisions, [size](glm::vec2 g) {
        SurfacePoint p = planePoint(g, size);
        p.uv.x = 1.0f - std::abs(2.0f * g.x - 1.0f); // 0 -> 1 at the centre column -> 0
        return p;
    });
    return finished(std::move(mesh));
}

} // namespace wrinkle
