// The GPU side of materials: one texture per CPU image (uploaded once, mipmapped), and one descriptor set
// (set 1: base colour, normal map, height map, metallic-roughness, occlusion, emissive) per combination the
// scene draws.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/texture.h"
#include "render/scene.h"

namespace wrinkle::render {

class MaterialCache {
  public:
    explicit MaterialCache(const gpu::Context& context);

    VkDescriptorSetLayout layout() const { return layout_.get(); }
    // Makes the textures (their uploads recorded into `uploads`, which the caller submits before drawing)
    // and the descriptor set of `maps`. `normalAsSrgb` is the srgb-normalmap variant: the normal map's
    // bytes sampled through an _SRGB format, the mistake of treating data as colour.
    void prepare(const MaterialMaps& maps, bool normalAsSrgb, gpu::UploadBatch& uploads);
    // The set prepare() made for `maps`, or VK_NULL_HANDLE when it was not prepared.
    VkDescriptorSet preparedSet(const MaterialMaps& maps, bool normalAsSrgb) const;
    // The base-colour and normal-map textures prepare() made for `maps` (the ray tracers bind them in a set
    // of their own); throws std::logic_error when it was not prepared.
    std::array<VkDescriptorImageInfo, 2> preparedImages(const MaterialMaps& maps, bool normalAsSrgb) const;

  private:
    // What a texture holds, so its format and mip rule: colour (base colour, emissive: sRGB, Colour), a normal map
    // (UNORM, NormalKeepLength), the normal map as colour (the srgb-normalmap variant), other data
    // (metallic-roughness, occlusion: UNORM, Linear), heights (float, Linear).
    enum class Kind { BaseColor, Normal, NormalAsSrgb, Data, Height };
    // base, normal, height, metallic-roughness, occlusion, emissive; normal as sRGB; clamp to edge
    using SetKey = std::tuple<const void*, const void*, const void*, const void*, const void*, const void*, bool, bool>;
    SetKey setKey(const MaterialMaps& maps, bool normalAsSrgb) const;
    const gpu::Texture& texture(const void* key, Kind kind, const MaterialMaps& maps, gpu::UploadBatch& uploads);
    VkDescriptorSet allocateSet();

    const gpu::Context& context_;
    gpu::Handle<VkDescriptorSetLayout> layout_;
    std::vector<gpu::Handle<VkDescriptorPool>> pools_;
    uint32_t setsLeftInPool_ = 0;
    // Keeps the CPU images alive while their GPU copies are in use, so a key is never reused.
    std::vector<std::shared_ptr<const void>> owners_;
    std::map<std::tuple<const void*, Kind, bool>, gpu::Texture> textures_;
    std::map<SetKey, VkDescriptorSet> sets_;
    std::map<SetKey, std::array<VkDescriptorImageInfo, 2>> images_;
    std::shared_ptr<const Image8> white_, flatNormal_;
    std::shared_ptr<const ImageF> zeroHeight_;
};

} // namespace wrinkle::render
