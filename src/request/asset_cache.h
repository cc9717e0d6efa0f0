// What a process that draws many requests keeps between them (`wrinkle check`): meshes, decoded textures and
// loaded glTF scenes, each by what made it (a file path, or a procedural scene's name and tessellation).
// Handing out the same object again also lets the renderer reuse its GPU copy, which it keys by address.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace wrinkle::request {

class AssetCache {
  public:
    // The object `key` names, made by `make` the first time it is asked for.
    template <typename T>
    std::shared_ptr<const T> get(const std::string& key, const std::function<std::shared_ptr<const T>()>& make) {
        auto it = entries_.find(key);
        if (it != entries_.end()) {
            ++hits_;
            return std::static_pointer_cast<const T>(it->second);
        }
        std::shared_ptr<const T> made = make();
        entries_.emplace(key, made);
        ++misses_;
        return made;
    }
    int hits() const { return hits_; }
    int misses() const { return misses_; }

  private:
    std::map<std::string, std::shared_ptr<const void>> entries_;
    int hits_ = 0, misses_ = 0;
};

} // namespace wrinkle::request
