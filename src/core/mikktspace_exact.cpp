// MikkTSpace's rules vertex by vertex (mikktspace_exact.h). A fan holds one welded vertex's corners in
// triangle order; its edges are paired as the reference pairs triangle edges (greedily, in triangle order,
// so non-manifold edges pair as they do there), groups grow across paired edges, and each group's frame is
// the reference's EvalTspace: every member's unit tangent projected into the plane of N, weighted by the
// corner angle between the projected edges.
#include "core/mikktspace_exact.h"

#include "core/mikktspace_triangle.h"
#include "core/tangent_frames.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

namespace wrinkle::mikk {
namespace {

// The reference's cos(180 deg) as it computes it, (float)cos((180 * (float)pi) / 180): exactly -1. Two
// members of a group join each other's subgroup when both their cosines are above it.
constexpr float kThresholdCos = -1.0f;

struct FanCorner {
    std::uint32_t corner;           // 3 * triangle + k
    std::uint32_t next, prev;       // welded vertices after and before the fan's in this corner's triangle
    std::int32_t out = -1, in = -1; // fan index of the corner across the edge to `next` / from `prev`
    std::int32_t group = -1;
    bool good = true; // the triangle is not degenerate
};

struct Fan {
    std::uint32_t vertex = 0; // welded representative
    std::vector<FanCorner> corners;
    std::vector<bool> groupPreserving; // per group: orientation preserving (w = +1)
};

Fan fanOf(const ExactInput& in, std::size_t list) {
    Fan fan;
    fan.vertex = in.fans.vertices[list];
    const std::uint32_t* indices = in.mesh.indices.data();
    for (std::uint32_t c : in.fans.of(list)) {
        const std::uint32_t base = c - c % 3;
        FanCorner corner;
        corner.corner = c;
        corner.next = in.weld.of(indices[base + (c + 1) % 3]);
        corner.prev = in.weld.of(indices[base + (c + 2) % 3]);
        corner.good = (in.triangleFlags[c / 3] & kDegenerate) == 0;
        fan.corners.push_back(corner);
    }
    return fan;
}

// The reference pairs the edges of good triangles sorted by (vertex pair, triangle): each edge with the
// first later one of the opposite direction still free. At one vertex: corner a's edge to `next` pairs
// with a later corner's edge from `prev == next`, and the other way round.
void pairEdges(Fan& fan) {
    std::vector<FanCorner>& c = fan.corners;
    const std::size_t k = c.size();
    if (k <= 64) {
        for (std::size_t a = 0; a < k; ++a) {
            if (!c[a].good) continue;
            for (std::size_t b = a + 1; b < k && c[a].out < 0; ++b)
                if (c[b].good && c[b].in < 0 && c[b].prev == c[a].next) c[a].out = int(b), c[b].in = int(a);
            for (std::size_t b = a + 1; b < k && c[a].in < 0; ++b)
                if (c[b].good && c[b].out < 0 && c[b].next == c[a].prev) c[a].in = int(b), c[b].out = int(a);
        }
        return;
    }
    struct Edge {
        std::uint32_t other; // the vertex at the edge's far end
        std::uint32_t corner;
        bool outgoing;
    };
    std::vector<Edge> edges;
    for (std::size_t a = 0; a < k; ++a)
        if (c[a].good) edges.push_back({c[a].next, std::uint32_t(a), true}), edges.push_back({c[a].prev, std::uint32_t(a), false});
    std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
        return x.other != y.other ? x.other < y.other : x.corner < y.corner;
    });
    auto slot = [&](const Edge& e) -> std::int32_t& { return e.outgoing ? c[e.corner].out : c[e.corner].in; };
    for (std::size_t first = 0; first < edges.size();) {
        std::size_t end = first;
        while (end < edges.size() && edges[end].other == edges[first].other)
            ++end;
        // The first later free edge of the other direction, found by one forward cursor per direction:
        // the edges before it are paired or not later, so the greedy stays linear where thousands of
        // triangles share one edge.
        std::size_t cursor[2] = {first, first};
        for (std::size_t i = first; i < end; ++i) {
            if (slot(edges[i]) >= 0) continue;
            std::size_t& j = cursor[edges[i].outgoing ? 0 : 1]; // the other direction's cursor
            j = std::max(j, i + 1);
            while (j < end && (edges[j].outgoing == edges[i].outgoing || slot(edges[j]) >= 0))
                ++j;
            if (j == end) continue;
            slot(edges[i]) = std::int32_t(edges[j].corner), slot(edges[j]) = std::int32_t(edges[i].corner);
        }
        first = end;
    }
}

// Build4RuleGroups / AssignRecur: a group grows from its seed across paired edges into every triangle of
// its orientation; a "group with anything" triangle no group has touched yet takes the orientation of the
// first one that reaches it.
class Grouping {
  public:
    Grouping(std::span<std::uint8_t> flags, bool anyGroupWithAny) : flags_(flags) {
        if (anyGroupWithAny) touched_.assign(flags.size(), 0);
    }

    void grow(Fan& fan, std::size_t seed) {
        const auto group = std::int32_t(fan.groupPreserving.size());
        const bool preserving = (flags_[fan.corners[seed].corner / 3] & kOrientPreserving) != 0;
        fan.groupPreserving.push_back(preserving);
        stack_.assign(1, std::int32_t(seed));
        while (!stack_.empty()) {
            FanCorner& c = fan.corners[std::size_t(stack_.back())];
            stack_.pop_back();
            if (c.group >= 0) continue;
            const std::uint32_t triangle = c.corner / 3;
            std::uint8_t& flags = flags_[triangle];
            if ((flags & kGroupWithAny) != 0 && touched_[triangle] == 0)
                flags = std::uint8_t((flags & ~kOrientPreserving) | (preserving ? kOrientPreserving : 0));
            if (((flags & kOrientPreserving) != 0) != preserving) continue;
            c.group = group;
            if (!touched_.empty()) touched_[triangle] = 1;
            if (c.out >= 0) stack_.push_back(c.out);
            if (c.in >= 0) stack_.push_back(c.in);
        }
    }

    bool seeds(const FanCorner& c) const {
        return c.good && c.group < 0 && (flags_[c.corner / 3] & kGroupWithAny) == 0;
    }

  private:
    std::span<std::uint8_t> flags_;
    std::vector<std::uint8_t> touched_; // per triangle: a corner belongs to a group (for group-with-any ones)
    std::vector<std::int32_t> stack_;
};

// One member of a group: its projected unit derivatives and its corner angle, each as the reference has them.
struct Member {
    std::size_t fanIndex;
    glm::vec3 tangent, bitangent; // in the plane of N, unit unless nothing was left
    float angle;
    bool groupWithAny;
};

Member memberOf(const ExactInput& in, const Fan& fan, std::size_t j, glm::vec3 n) {
    const std::uint32_t c = fan.corners[j].corner, base = c - c % 3;
    glm::vec3 p[3];
    glm::vec2 t[3];
    for (std::uint32_t i = 0; i < 3; ++i) {
        const Vertex& v = in.mesh.vertices[in.mesh.indices[base + i]];
        p[i] = v.position, t[i] = fedUv(v.uv, in.vGrowsUp);
    }
    const TriangleDerivativesMikk d = triangleDerivativesMikk(p, t);
    Member m{j, inPlaneUnit(d.tangent, n), inPlaneUnit(d.bitangent, n), 0.0f,
             (in.triangleFlags[c / 3] & kGroupWithAny) != 0};
    const std::uint32_t k = c % 3;
    const glm::vec3 toPrev = inPlaneUnit(p[(k + 2) % 3] - p[k], n), toNext = inPlaneUnit(p[(k + 1) % 3] - p[k], n);
    const float cosine = std::clamp(dotInOrder(toPrev, toNext), -1.0f, 1.0f);
    m.angle = float(std::acos(double(cosine))); // the reference's double acos
    return m;
}

// The members a member's subgroup leaves out: those whose projected tangent or bitangent has a float
// cosine of -1 or less with its own (the reference's test; group-with-any members never leave). Small
// groups compare every pair, as the reference does; in a large one (a cone apex shared by thousands of
// triangles) the pairing is quadratic, so candidates come from the members sorted by direction in the
// plane: a float cosine of -1 needs the two within 6e-4 rad of opposite, so those within 2e-3 are checked
// with the reference's test and the others cannot fail it.
std::vector<std::vector<std::uint32_t>> exclusions(const std::vector<Member>& members, glm::vec3 n) {
    const std::size_t m = members.size();
    std::vector<std::vector<std::uint32_t>> out(m);
    auto leaves = [&](std::size_t f, std::size_t t) {
        const Member &a = members[f], &b = members[t];
        return !(a.groupWithAny || b.groupWithAny || f == t ||
                 (dotInOrder(a.tangent, b.tangent) > kThresholdCos && dotInOrder(a.bitangent, b.bitangent) > kThresholdCos));
    };
    if (m <= 256) {
        for (std::size_t f = 0; f < m; ++f)
            for (std::size_t t = 0; t < m; ++t)
                if (leaves(f, t)) out[f].push_back(std::uint32_t(t));
        return out;
    }
    const glm::dvec3 axis = glm::normalize(glm::dvec3(n)), e1 = glm::dvec3(anyPerpendicular(glm::vec3(axis))),
                     e2 = glm::cross(axis, e1);
    constexpr double kPi = 3.14159265358979323846, kWindow = 2e-3;
    for (int which = 0; which < 2; ++which) {
        std::vector<std::pair<double, std::uint32_t>> byAngle;
        for (std::size_t i = 0; i < m; ++i) {
            const glm::dvec3 v(which == 0 ? members[i].tangent : members[i].bitangent);
            if (members[i].groupWithAny || glm::length(v) < 0.5) continue; // its cosines stay far above -1
            byAngle.emplace_back(std::atan2(glm::dot(v, e2), glm::dot(v, e1)), std::uint32_t(i));
        }
        std::sort(byAngle.begin(), byAngle.end());
        for (const auto& [angle, f] : byAngle) {
            const double opposite = angle > 0.0 ? angle - kPi : angle + kPi;
            for (double centre : {opposite - 2 * kPi, opposite, opposite + 2 * kPi}) {
                auto it = std::lower_bound(byAngle.begin(), byAngle.end(), std::make_pair(centre - kWindow, 0u));
                for (; it != byAngle.end() && it->first <= centre + kWindow; ++it)
                    if (leaves(f, it->second)) out[f].push_back(it->second);
            }
        }
    }
    for (auto& e : out) { // a pair may have come up for both vectors
        std::sort(e.begin(), e.end());
        e.erase(std::unique(e.begin(), e.end()), e.end());
    }
    return out;
}

// EvalTspace over the members not excluded, in triangle order: the angle-weighted sum of unit tangents,
// normalised unless it came to nothing.
glm::vec3 sumOfMembers(const std::vector<Member>& members, const std::vector<std::uint32_t>& excluded) {
    glm::vec3 sum(0.0f);
    auto next = excluded.begin();
    for (std::size_t i = 0; i < members.size(); ++i) {
        if (next != excluded.end() && *next == i) {
            ++next;
            continue;
        }
        if (!members[i].groupWithAny) sum = sum + scaled(members[i].angle, members[i].tangent);
    }
    return anyNotZero(sum) ? normalisedInOrder(sum) : sum;
}

// GenerateTSpaces for one group: member f's subgroup is every member but its exclusions; each distinct
// subgroup gets its own frame, summed in the reference's order (where the members nearly cancel, as around
// a disc, the reference's own float rounding decides the direction, so only its order reproduces it).
// Past 2e7 additions (a group of thousands of exactly opposite pairs) each further subgroup is the whole
// group's sum less its exclusions, in double: time linear in the group, the frame as exact as the
// reference's rounding lets it be.
void frameGroup(const std::vector<Member>& members, glm::vec3 n, bool preserving, std::vector<glm::vec4>& frames) {
    const std::vector<std::vector<std::uint32_t>> leaveOut = exclusions(members, n);
    const float w = preserving ? 1.0f : -1.0f;
    std::map<std::vector<std::uint32_t>, glm::vec4> subgroups; // exclusions -> frame
    glm::dvec3 total(0.0);
    for (const Member& member : members)
        if (!member.groupWithAny) total += double(member.angle) * glm::dvec3(member.tangent);
    for (std::size_t f = 0; f < members.size(); ++f) {
        auto same = subgroups.find(leaveOut[f]);
        if (same == subgroups.end()) {
            glm::vec3 frame;
            if (double(subgroups.size()) * double(members.size()) < 2e7) {
                frame = sumOfMembers(members, leaveOut[f]);
            } else {
                glm::dvec3 sum = total;
                for (std::uint32_t t : leaveOut[f])
                    if (!members[t].groupWithAny) sum -= double(members[t].angle) * glm::dvec3(members[t].tangent);
                frame = glm::length(sum) > 0.0 ? glm::vec3(glm::normalize(sum)) : glm::vec3(0.0f);
            }
            same = subgroups.emplace(leaveOut[f], glm::vec4(frame, w)).first;
        }
        frames[members[f].fanIndex] = same->second;
    }
}

// Every corner's frame, then one vertex per (input vertex, frame): the first frame an input vertex meets
// stays on it, each further one goes to a copy.
void frameFan(const ExactInput& in, const Fan& fan, ExactFrames& out) {
    const std::size_t k = fan.corners.size();
    std::vector<glm::vec4> frames(k, kUnreachedFrame);
    const glm::vec3 n = in.mesh.vertices[fan.vertex].normal;
    std::vector<Member> members;
    for (std::size_t g = 0; g < fan.groupPreserving.size(); ++g) {
        members.clear();
        for (std::size_t j = 0; j < k; ++j)
            if (fan.corners[j].group == std::int32_t(g)) members.push_back(memberOf(in, fan, j, n));
        frameGroup(members, n, fan.groupPreserving[g], frames);
    }
    // DegenEpilogue: a degenerate triangle's corner copies the first good corner of its vertex.
    const auto firstGood = std::find_if(fan.corners.begin(), fan.corners.end(), [](const FanCorner& c) { return c.good; });
    for (std::size_t j = 0; j < k; ++j) {
        const FanCorner& source = fan.corners[j].good || firstGood == fan.corners.end() ? fan.corners[j] : *firstGood;
        frames[j] = frames[std::size_t(&source - fan.corners.data())];
        out.unreachedCorners += source.group < 0 ? 1 : 0;
    }
    // (input vertex, the frame's bits) -> the vertex that carries it; the inputs that have one already.
    std::map<std::pair<std::uint32_t, std::array<std::uint32_t, 4>>, std::uint32_t> placed;
    std::set<std::uint32_t> seenInputs;
    for (std::size_t j = 0; j < k; ++j) {
        const std::uint32_t corner = fan.corners[j].corner, input = in.mesh.indices[corner];
        std::array<std::uint32_t, 4> bits;
        std::memcpy(bits.data(), &frames[j], sizeof bits);
        auto [same, isNew] = placed.emplace(std::make_pair(input, bits), input);
        if (isNew) {
            const bool first = seenInputs.insert(input).second;
            std::uint32_t vertex = input;
            if (first) {
                in.mesh.vertices[input].tangent = frames[j];
            } else {
                vertex = std::uint32_t(in.mesh.vertices.size() + out.copies.size());
                out.copies.push_back(in.mesh.vertices[input]);
                out.copies.back().tangent = frames[j];
                out.copySource.push_back(input);
            }
            out.zeroTangents += !anyNotZero(glm::vec3(frames[j]));
            same->second = vertex;
        }
        if (same->second != input) out.rewrites.emplace_back(corner, same->second);
    }
}

bool touchesGroupWithAny(const Fan& fan, std::span<const std::uint8_t> flags) {
    return std::any_of(fan.corners.begin(), fan.corners.end(),
                       [&](const FanCorner& c) { return c.good && (flags[c.corner / 3] & kGroupWithAny) != 0; });
}

} // namespace

void frameExactly(const ExactInput& in, ExactFrames& out) {
    std::vector<Fan> withAny; // framed last, together, in the reference's global seed order
    Grouping local(in.triangleFlags, false);
    for (std::size_t list = 0; list < in.fans.vertices.size(); ++list) {
        Fan fan = fanOf(in, list);
        pairEdges(fan);
        if (touchesGroupWithAny(fan, in.triangleFlags)) {
            withAny.push_back(std::move(fan));
            continue;
        }
        for (std::size_t j = 0; j < fan.corners.size(); ++j)
            if (local.seeds(fan.corners[j])) local.grow(fan, j);
        frameFan(in, fan, out);
    }
    if (withAny.empty()) return;
    // Seeds in corner order across all these fans, as the reference walks its triangles.
    struct Seed {
        std::uint32_t corner, fan, index;
    };
    std::vector<Seed> seeds;
    for (std::size_t f = 0; f < withAny.size(); ++f)
        for (std::size_t j = 0; j < withAny[f].corners.size(); ++j)
            seeds.push_back({withAny[f].corners[j].corner, std::uint32_t(f), std::uint32_t(j)});
    std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.corner < b.corner; });
    Grouping global(in.triangleFlags, true);
    for (const Seed& s : seeds)
        if (global.seeds(withAny[s.fan].corners[s.index])) global.grow(withAny[s.fan], s.index);
    for (const Fan& fan : withAny)
        frameFan(in, fan, out);
}

} // namespace wrinkle::mikk
