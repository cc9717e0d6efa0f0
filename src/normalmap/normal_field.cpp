// Slide "Normal Mapping", read backwards: texels → vectors → slopes (see normal_field.h).
#include "normalmap/normal_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "core/error.h"
#include "core/srgb.h"

namespace wrinkle::normalmap {
namespace {

float undoTransfer(float v, Transfer transfer) {
    switch (transfer) {
    case Transfer::UndoSrgbEncode: return srgbDecode(v);
    case Transfer::UndoSrgbDecode: return srgbEncode(v);
    case Transfer::Linear: break;
    }
    return v;
}

template <typename T>
void checkShape(const Image<T>& image) {
    if (image.width < 1 || image.height < 1)
        throw Error("normal map is empty (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
    if (image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
        throw Error("normal map's pixel buffer does not match its shape");
    if (image.channels < 2)
        throw Error("a normal map needs two or three channels (x, y[, z]); this image has " +
                    std::to_string(image.channels) + " (a height map? try `wrinkle height2normal`)");
}

// `component(value)` turns one stored value into a signed component; two-channel maps rebuild z.
template <typename T, typename Component>
NormalField decodeWith(const Image<T>& image, int bits, Component component) {
    checkShape(image);
    NormalField field;
    field.width = image.width;
    field.height = image.height;
    field.bits = bits;
    field.n.resize(std::size_t(image.width) * std::size_t(image.height));
    const std::size_t stride = std::size_t(image.channels);
    for (std::size_t i = 0; i < field.n.size(); ++i) {
        const T* texel = image.pixels.data() + i * stride;
        glm::vec3 v(component(texel[0]), component(texel[1]), 0.0f);
        v.z = image.channels >= 3 ? component(texel[2]) : std::sqrt(std::max(0.0f, 1.0f - v.x * v.x - v.y * v.y));
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
            if (field.nonFinite++ == 0) {
                field.firstNonFiniteX = int(i % std::size_t(image.width));
                field.firstNonFiniteY = int(i / std::size_t(image.width));
            }
            v = glm::vec3(0.0f, 0.0f, 1.0f);
        }
        field.n[i] = v;
    }
    return field;
}

template <typename T>
NormalField decodeIntegers(const Image<T>& image, Transfer transfer, ZeroCode zero) {
    constexpr int kMax = std::numeric_limits<T>::max();
    std::vector<float> table(std::size_t(kMax) + 1); // every code decoded once
    for (int c = 0; c <= kMax; ++c) table[std::size_t(c)] = undoTransfer(float(c) / float(kMax), transfer) * 2.0f - 1.0f;
    if (zero == ZeroCode::AsZero && transfer == Transfer::Linear) table[std::size_t(kMax / 2 + 1)] = 0.0f;
    return decodeWith(image, int(sizeof(T)) * 8, [&](T c) { return table[c]; });
}

glm::vec3 unitUpperHemisphere(glm::vec3 n) {
    n.z = std::max(n.z, 0.0f);
    const float length = glm::length(n);
    return length > 1e-12f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

template <typename T, typename Encode>
Image<T> encodeWith(const NormalField& field, GreenAxis from, GreenAxis to, Encode encode) {
    Image<T> out(field.width, field.height, 3);
    const float greenSign = from == to ? 1.0f : -1.0f;
    for (std::size_t i = 0; i < field.n.size(); ++i) {
        glm::vec3 n = unitUpperHemisphere(field.n[i]);
        n.y *= greenSign;
        for (int c = 0; c < 3; ++c) out.pixels[3 * i + std::size_t(c)] = encode(n[c]);
    }
    return out;
}

} // namespace

NormalField decodeNormals(const Image8& image, Transfer transfer, ZeroCode zero) {
    return decodeIntegers(image, transfer, zero);
}
NormalField decodeNormals(const Image16& image, Transfer transfer, ZeroCode zero) {
    return decodeIntegers(image, transfer, zero);
}

NormalField decodeNormals(const ImageF& image, Transfer transfer, FloatLayout layout) {
    return decodeWith(image, 32, [&](float v) {
        if (layout == FloatLayout::Signed && transfer == Transfer::Linear) return v;
        const float unorm = layout == FloatLayout::Signed ? v * 0.5f + 0.5f : v;
        // the sRGB curves clamp to [0, 1]: keep non-finite values visible to the check above
        const float undone = std::isfinite(unorm) ? undoTransfer(unorm, transfer) : unorm;
        return undone * 2.0f - 1.0f;
    });
}

SlopeField slopesOf(const NormalField& field, GreenAxis green) {
    SlopeField s;
    s.width = field.width;
    s.height = field.height;
    s.p.resize(field.n.size());
    s.q.resize(field.n.size());
    const float greenToRows = green == GreenAxis::YUp ? 1.0f : -1.0f; // +Y up means −r
    for (std::size_t i = 0; i < field.n.size(); ++i) {
        const glm::vec3 n = field.n[i];
        float z = n.z;
        if (!(z >= kMinSlopeZ)) {
            z = kMinSlopeZ;
            ++s.capped;
        }
        s.p[i] = -n.x / z;
        s.q[i] = greenToRows * n.y / z;
    }
    return s;
}

Image8 encodeNormals8(const NormalField& field, GreenAxis from, GreenAxis to) {
    return encodeWith<std::uint8_t>(field, from, to, encodeNormal8);
}
Image16 encodeNormals16(const NormalField& field, GreenAxis from, GreenAxis to) {
    return encodeWith<std::uint16_t>(field, from, to, encodeNormal16);
}
ImageF encodeNormalsFloat(const NormalField& field, GreenAxis from, GreenAxis to) {
    return encodeWith<float>(field, from, to, [](float n) { return n; });
}

} // namespace wrinkle::normalmap
