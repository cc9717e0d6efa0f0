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
#include "render/modes.h"
#include "render/scene.h"

namespace wrinkle::render {

// How the normal map is made into a texture: as data (UNORM, mips keeping the averaged normal's length), as colour
// (the srgb-normalmap variant: the mistake of treating data as colour) or with every mip renormalised (the
// renormalised-mips variant: the usual mistake that hides the normals' spread from Toksvig's specular AA).
enum class NormalMapTexture { Data, AsSrgb, RenormalisedMips };
// The one a draw with `variant` (null: none) binds.
inline NormalMapTexture normalMapTexture(const VariantInfo* variant) {
    if (variant != nullptr && variant->normalMapAsSrgb) return NormalMapTexture::AsSrgb;
    if (variant != nullptr && variant->renormalisedNormalMips) return NormalMapTexture::RenormalisedMips;
    return NormalMapTexture::Data;
}

class MaterialCache {
  public:
    explicit MaterialCache(const gpu::Context& context);

    VkDescriptorSetLayout layout() const { return layout_.get(); }
    // Makes the textures (their uploads recorded into `uploads`, which the caller submits before drawing)
    // and the descriptor set of `maps`, its normal map made as `normal` says.
    void prepare(const MaterialMaps& maps, NormalMapTexture normal, gpu::UploadBatch& uploads);
    // The set prepare() made for `maps`, or VK_NULL_HANDLE when it was not prepared.
    VkDescriptorSet preparedSet(const MaterialMaps& maps, NormalMapTexture normal) const;
    // The base-colour and normal-map textures prepare() made for `maps` (the ray tracers bind them in a set
    // of their own); throws std::logic_error when it was not prepared.
    std::array<VkDescriptorImageInfo, 2> preparedImages(const MaterialMaps& maps, NormalMapTexture normal) const;

  private:
    // What a texture holds, so its format and mip rule: colour (base colour, emissive: sRGB, Colour), a normal map
    // (UNORM, NormalKeepLength), the normal map as colour (the srgb-normalmap variant), the normal map with its mips
    // renormalised (UNORM, NormalRenormalised: the renormalised-mips variant), other data
    // (metallic-roughness, occlusion: UNORM, Linear), heights (float, Linear).
    enum class Kind { BaseColor, Normal, NormalAsSrgb, NormalRenormalised, Data, Height };
    // base, normal, height, metallic-roughness, occlusion, emissive; NormalMapTexture; clamp to edge
    using SetKey = std::tuple<const void*, const void*, const void*, const void*, const void*, const void*, int, bool>;
    SetKey setKey(const MaterialMaps& maps, NormalMapTexture normal) const;
    const gpu::Texture& texture(const void* key, Kind kind, const MaterialMaps& maps, gpu::UploadBatch& uploads);
    static Kind normalKind(NormalMapTexture normal) {
        return normal == NormalMapTexture::AsSrgb             ? Kind::NormalAsSrgb
               : normal == NormalMapTexture::RenormalisedMips ? Kind::NormalRenormalised
                                                              : Kind::Normal;
    }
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
