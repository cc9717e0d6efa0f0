// The triangle pass of buildTangentFrames (tangent_frames.h): every triangle's unit dP/du, weighted by the
// corner angle, added to each corner's vertex in the sum of that corner's handedness. Internal to core.
#pragma once

#include "core/mesh.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace wrinkle {

// Per vertex and handedness: xyz, the angle-weighted sum of the unit T of its corners; w, how many corners
// (so a vertex "received" a handedness iff w > 0, whatever the sum came to). 16 bytes, one SIMD add.
using CornerSum = glm::vec4;

// A zero-filled array from calloc: fresh pages come zeroed from the kernel, so a million sums cost no
// memset and are touched once, by the pass that adds into them (std::vector wrote them twice).
template <typename T>
class ZeroedArray {
    static_assert(std::is_trivially_copyable_v<T>, "zero bytes must be a valid T");

  public:
    ZeroedArray() = default;
    explicit ZeroedArray(std::size_t n) : data_(static_cast<T*>(std::calloc(n, sizeof(T)))), size_(n) {
        if (data_ == nullptr && n != 0) throw std::bad_alloc();
    }
    ZeroedArray(ZeroedArray&& other) noexcept { swap(other); }
    ZeroedArray& operator=(ZeroedArray&& other) noexcept {
        ZeroedArray(std::move(other)).swap(*this);
        return *this;
    }
    ZeroedArray(const ZeroedArray&) = delete;
    ZeroedArray& operator=(const ZeroedArray&) = delete;
    ~ZeroedArray() { std::free(data_); }

    T* data() { return data_; }
    const T* data() const { return data_; }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }
    friend bool operator==(const ZeroedArray& a, const ZeroedArray& b) { // the same bytes
        return a.size_ == b.size_ &&
               (a.size_ == 0 || std::memcmp(a.data_, b.data_, a.size_ * sizeof(T)) == 0);
    }

  private:
    void swap(ZeroedArray& other) noexcept {
        std::swap(data_, other.data_);
        std::swap(size_, other.size_);
    }
    T* data_ = nullptr;
    std::size_t size_ = 0;
};

struct CornerSums {
    ZeroedArray<CornerSum> rightHanded;    // per vertex, w = +1 corners
    ZeroedArray<CornerSum> leftHanded;     // per vertex, w = -1 corners; empty until the first one
    ZeroedArray<std::uint8_t> leftCorners; // per triangle: bit k set when corner k has w = -1
    std::size_t degenerateTriangles = 0;
};

// How many triangles at a time: Eight with AVX2 where the CPU has it (else 4), Four the path every other
// CPU takes. Both give the same bits.
enum class CornerLanes { Eight, Four };

// Handedness per corner: w = sign(dot(cross(N, T), bitangent)), bitangent = -dP/dv, or +dP/dv when
// vGrowsUp. Reads the mesh only; throws Error on an index out of range.
CornerSums accumulateCorners(const Mesh& mesh, bool vGrowsUp, CornerLanes lanes = CornerLanes::Eight);

} // namespace wrinkle
