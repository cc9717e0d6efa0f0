// Accessors (glTF 2.0 §3.6.2 "Accessors", §3.6.2.3 sparse, §3.11 normalised integers): every byte range is
// checked against its buffer view and buffer before it is read, in 64-bit arithmetic that cannot wrap.
#include <cmath>
#include <cstring>

#include "io/gltf/document.h"

namespace wrinkle::io::gltf {

std::size_t componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

std::size_t AccessorData::elementSize() const { return std::size_t(components) * componentSize(componentType); }

namespace {

int componentCount(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

// The bytes of `count` elements of `elementSize` at `offset` into buffer view `viewIndex`, `stride` apart
// (0: tightly packed), as a pointer into the buffer once every byte is known to be inside it.
const std::uint8_t* viewBytes(const Source& source, const tinygltf::Model& model, int viewIndex,
                              std::uint64_t offset, std::uint64_t count, std::uint64_t elementSize,
                              std::uint64_t& stride, const std::string& what) {
    if (viewIndex < 0 || std::size_t(viewIndex) >= model.bufferViews.size())
        source.fail(what + ": buffer view " + std::to_string(viewIndex) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(viewIndex)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        source.fail(what + ": buffer view " + std::to_string(viewIndex) + " names buffer " +
                    std::to_string(view.buffer) + ", which does not exist");
    auto missing = source.unavailableBuffers.find(view.buffer);
    if (missing != source.unavailableBuffers.end())
        source.fail(what + ": buffer view " + std::to_string(viewIndex) + " reads buffer " +
                    std::to_string(view.buffer) + ", which " + missing->second);
    const std::vector<unsigned char>& data = model.buffers[std::size_t(view.buffer)].data;
    const std::uint64_t viewOffset = view.byteOffset, viewLength = view.byteLength;
    if (viewOffset > data.size() || viewLength > data.size() - viewOffset)
        source.fail(what + ": buffer view " + std::to_string(viewIndex) + " (" + std::to_string(viewLength) +
                    " bytes at " + std::to_string(viewOffset) + ") reaches past the end of buffer " +
                    std::to_string(view.buffer) + " (" + std::to_string(data.size()) + " bytes)");
    stride = view.byteStride == 0 ? elementSize : std::uint64_t(view.byteStride);
    if (stride < elementSize)
        source.fail(what + ": byteStride " + std::to_string(stride) + " is smaller than one element (" +
                    std::to_string(elementSize) + " bytes)");
    if (count > 1 && stride > viewLength)
        source.fail(what + ": byteStride " + std::to_string(stride) + " is longer than buffer view " +
                    std::to_string(viewIndex) + " (" + std::to_string(viewLength) + " bytes)");
    // count <= maxAccessorElements and stride <= viewLength <= buffer size: the product cannot wrap.
    const std::uint64_t needed = count == 0 ? 0 : offset + stride * (count - 1) + elementSize;
    if (offset > viewLength || needed > viewLength)
        source.fail(what + ": " + std::to_string(count) + " elements of " + std::to_string(elementSize) +
                    " bytes from offset " + std::to_string(offset) + " need " + std::to_string(needed) +
                    " bytes; buffer view " + std::to_string(viewIndex) + " has " + std::to_string(viewLength));
    return data.data() + viewOffset + offset;
}

void copyStrided(const std::uint8_t* from, std::uint64_t stride, std::size_t count, std::size_t elementSize,
                 std::uint8_t* to) {
    for (std::size_t i = 0; i < count; ++i) std::memcpy(to + i * elementSize, from + i * stride, elementSize);
}

std::uint32_t readIndexValue(const std::uint8_t* p, int componentType) {
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

bool isIndexType(int componentType) {
    return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

void applySparse(const Source& source, const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                 AccessorData& data, const std::string& what) {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 1 || std::size_t(sparse.count) > data.count)
        source.fail(what + ": sparse count " + std::to_string(sparse.count) + " is not in [1, " +
                    std::to_string(data.count) + "]");
    const std::size_t n = std::size_t(sparse.count);
    if (!isIndexType(sparse.indices.componentType))
        source.fail(what + ": sparse indices must be unsigned byte, short or int");
    const std::size_t indexSize = componentSize(sparse.indices.componentType);
    std::uint64_t stride = 0;
    const std::uint8_t* indices = viewBytes(source, model, sparse.indices.bufferView,
                                            std::uint64_t(sparse.indices.byteOffset), n, indexSize, stride,
                                            what + " (sparse indices)");
    const std::uint8_t* values = viewBytes(source, model, sparse.values.bufferView,
                                           std::uint64_t(sparse.values.byteOffset), n, data.elementSize(),
                                           stride, what + " (sparse values)");
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t target = readIndexValue(indices + i * indexSize, sparse.indices.componentType);
        if (target >= data.count)
            source.fail(what + ": sparse index " + std::to_string(target) + " is out of range (" +
                        std::to_string(data.count) + " elements)");
        std::memcpy(data.bytes.data() + std::size_t(target) * data.elementSize(), values + i * data.elementSize(),
                    data.elementSize());
    }
}

} // namespace

AccessorData readAccessor(const Source& source, const tinygltf::Model& model, int index,
                          const std::string& what) {
    std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
    if (index < 0 || std::size_t(index) >= model.accessors.size()) source.fail(name + " does not exist");
    const tinygltf::Accessor& accessor = model.accessors[std::size_t(index)];
    AccessorData data;
    data.componentType = accessor.componentType;
    data.components = componentCount(accessor.type);
    if (componentSize(data.componentType) == 0)
        source.fail(name + ": unknown component type " + std::to_string(accessor.componentType));
    if (data.components == 0) source.fail(name + ": unknown type " + std::to_string(accessor.type));
    // §3.11: only integer components can be normalised; a float marked normalised is read as a float.
    data.normalized = accessor.normalized && data.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
                      data.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (accessor.count > source.limits.maxAccessorElements)
        source.fail(name + ": " + std::to_string(accessor.count) + " elements, more than the " +
                    std::to_string(source.limits.maxAccessorElements) + " wrinkle reads");
    data.count = accessor.count;
    const std::size_t elementSize = data.elementSize();
    if (accessor.bufferView >= 0) {
        std::uint64_t stride = 0;
        const std::uint8_t* from = viewBytes(source, model, accessor.bufferView, std::uint64_t(accessor.byteOffset),
                                             data.count, elementSize, stride, name);
        data.bytes.resize(data.count * elementSize);
        copyStrided(from, stride, data.count, elementSize, data.bytes.data());
    } else {
        // §3.6.2.1: "When bufferView is undefined, the accessor MUST be initialized with zeros"; sparse
        // values or an extension may then override them.
        data.bytes.assign(data.count * elementSize, 0);
    }
    if (accessor.sparse.isSparse) applySparse(source, model, accessor, data, name);
    return data;
}

std::vector<float> accessorFloats(const Source& source, const AccessorData& data, const std::string& what) {
    const std::size_t n = data.count * std::size_t(data.components);
    std::vector<float> out(n);
    const std::uint8_t* p = data.bytes.data();
    auto decode = [&](auto sample, float scale, float floor) {
        for (std::size_t i = 0; i < n; ++i) {
            decltype(sample) v;
            std::memcpy(&v, p + i * sizeof(v), sizeof(v));
            out[i] = data.normalized ? std::fmax(float(v) * scale, floor) : float(v);
        }
    };
    switch (data.componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: decode(std::int8_t{}, 1.0f / 127.0f, -1.0f); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: decode(std::uint8_t{}, 1.0f / 255.0f, 0.0f); break;
    case TINYGLTF_COMPONENT_TYPE_SHORT: decode(std::int16_t{}, 1.0f / 32767.0f, -1.0f); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: decode(std::uint16_t{}, 1.0f / 65535.0f, 0.0f); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: decode(std::uint32_t{}, 1.0f, 0.0f); break;
    default:
        std::memcpy(out.data(), p, n * sizeof(float));
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(out[i]))
                source.fail(what + ": element " + std::to_string(i / std::size_t(data.components)) +
                            " is NaN or infinite");
    }
    return out;
}

std::vector<std::uint32_t> accessorIndices(const Source& source, const AccessorData& data,
                                           std::size_t vertexCount, const std::string& what) {
    if (data.components != 1 || !isIndexType(data.componentType))
        source.fail(what + ": indices must be unsigned byte, short or int scalars");
    const std::size_t size = componentSize(data.componentType);
    // §3.7.2.1: the largest value of the type is primitive restart, which glTF forbids.
    const std::uint32_t restart = size == 1 ? 0xFFu : size == 2 ? 0xFFFFu : 0xFFFFFFFFu;
    std::vector<std::uint32_t> out(data.count);
    for (std::size_t i = 0; i < data.count; ++i) {
        std::uint32_t v = readIndexValue(data.bytes.data() + i * size, data.componentType);
        if (v == restart)
            source.fail(what + ": index " + std::to_string(i) + " is the primitive-restart value " +
                        std::to_string(v) + ", which glTF forbids");
        if (v >= vertexCount)
            source.fail(what + ": index " + std::to_string(i) + " is " + std::to_string(v) +
                        ", out of range (" + std::to_string(vertexCount) + " vertices)");
        out[i] = v;
    }
    return out;
}

} // namespace wrinkle::io::gltf
