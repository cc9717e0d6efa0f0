// A move-only owner for one Vulkan handle and the function that destroys it (copies deleted).
#pragma once

#include <functional>
#include <utility>

namespace wrinkle::gpu {

template <typename T>
class Handle {
  public:
    Handle() = default;
    Handle(T handle, std::function<void(T)> destroy) : handle_(handle), destroy_(std::move(destroy)) {}
    ~Handle() { reset(); }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept
        : handle_(std::exchange(other.handle_, T{})), destroy_(std::move(other.destroy_)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            handle_ = std::exchange(other.handle_, T{});
            destroy_ = std::move(other.destroy_);
        }
        return *this;
    }

    T get() const { return handle_; }
    operator T() const { return handle_; } // NOLINT: handles pass straight into vk* calls
    explicit operator bool() const { return handle_ != T{}; }
    void reset() {
        if (handle_ != T{} && destroy_) destroy_(handle_);
        handle_ = T{};
    }

  private:
    T handle_{};
    std::function<void(T)> destroy_;
};

} // namespace wrinkle::gpu
