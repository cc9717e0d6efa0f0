#include "render/material_cache.h"

#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "core/half_float.h"
#include "gpu/check.h"
#include "gpu/pipeline.h"

namespace wrinkle::render {

namespace {
constexpr uint32_t kSetsPerPool = 128;
constexpr uint32_t kBindings = 6; // shaders/lib/material.glsl and lib/gltf_material.glsl
} // namespace

MaterialCache::MaterialCache(const gpu::Context& context) : context_(context) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = 0; b < kBindings; ++b)
        bindings.push_back({b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
    layout_ = gpu::createDescriptorSetLayout(context, bindings);
    white_ = std::make_shared<Image8>(1, 1, 4, 255);
    auto flat = std::make_shared<Image8>(1, 1, 4, 255);
    flat->at(0, 0, 0) = 128; // encodes (0, 0, 1) as round((n + 1) * 127.5)
    flat->at(0, 0, 1) = 128;
    flatNormal_ = flat;
    zeroHeight_ = std::make_shared<ImageF>(1, 1, 1, 0.0f);
}

const gpu::Texture& MaterialCache::texture(const void* key, Kind kind, const MaterialMaps& maps,
                                           gpu::UploadBatch& uploads) {
    auto it = textures_.find({key, kind, maps.clampToEdge});
    if (it != textures_.end()) return it->second;
    gpu::TextureDesc desc;
    desc.addressMode = maps.clampToEdge ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE : VK_SAMPLER_ADDRESS_MODE_REPEAT;
    gpu::Texture texture;
    if (kind == Kind::Height) {
        const auto* image = static_cast<const ImageF*>(key);
        desc.width = uint32_t(image->width);
        desc.height = uint32_t(image->height);
        desc.format = gpu::heightTextureFormat(context_);
        desc.mipRule = MipRule::Linear;
        // One channel of heights, converted to the device's float format.
        std::size_t count = std::size_t(image->width) * image->height;
        if (desc.format == VK_FORMAT_R32_SFLOAT) {
            std::vector<float> texels(count);
            for (std::size_t i = 0; i < count; ++i) texels[i] = image->pixels[i * image->channels];
            desc.bytesPerTexel = 4;
            texture = gpu::Texture(context_, desc, texels.data(), uploads);
        } else {
            std::vector<uint16_t> texels(count);
            for (std::size_t i = 0; i < count; ++i) texels[i] = floatToHalf(image->pixels[i * image->channels]);
            desc.bytesPerTexel = 2;
            texture = gpu::Texture(context_, desc, texels.data(), uploads);
        }
    } else {
        const auto* image = static_cast<const Image8*>(key);
        if (image->channels != 4) throw Error("material textures must be RGBA8 (got " +
                                              std::to_string(image->channels) + " channels)");
        desc.width = uint32_t(image->width);
        desc.height = uint32_t(image->height);
        bool colour = kind == Kind::BaseColor || kind == Kind::NormalAsSrgb;
        desc.format = colour ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
        // The srgb-normalmap variant treats the normal map as colour all the way, its mips included.
        desc.mipRule = colour                             ? MipRule::Colour
                       : kind == Kind::Normal             ? MipRule::NormalKeepLength
                       : kind == Kind::NormalRenormalised ? MipRule::NormalRenormalised
                                                          : MipRule::Linear;
        texture = gpu::Texture(context_, desc, image->pixels.data(), uploads);
    }
    return textures_.emplace(std::make_tuple(key, kind, maps.clampToEdge), std::move(texture)).first->second;
}

VkDescriptorSet MaterialCache::allocateSet() {
    if (setsLeftInPool_ == 0) {
        VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSetsPerPool * kBindings};
        VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        info.maxSets = kSetsPerPool;
        info.poolSizeCount = 1;
        info.pPoolSizes = &size;
        VkDescriptorPool pool = VK_NULL_HANDLE;
        WRINKLE_VK(vkCreateDescriptorPool(context_.device(), &info, nullptr, &pool));
        VkDevice device = context_.device();
        pools_.emplace_back(pool, [device](VkDescriptorPool p) { vkDestroyDescriptorPool(device, p, nullptr); });
        setsLeftInPool_ = kSetsPerPool;
    }
    VkDescriptorSetLayout layout = layout_.get();
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pools_.back().get();
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    WRINKLE_VK(vkAllocateDescriptorSets(context_.device(), &alloc, &set));
    --setsLeftInPool_;
    return set;
}

MaterialCache::SetKey MaterialCache::setKey(const MaterialMaps& maps, NormalMapTexture normalTexture) const {
    const Image8* base = maps.baseColor ? maps.baseColor.get() : white_.get();
    const Image8* normal = maps.normal ? maps.normal.get() : flatNormal_.get();
    const ImageF* height = maps.height ? maps.height.get() : zeroHeight_.get();
    // White stands in for each glTF map: the factors alone (metallic, roughness, occlusion 1, emissive).
    auto orWhite = [&](const std::shared_ptr<const Image8>& image) { return image ? image.get() : white_.get(); };
    return {base, normal, height, orWhite(maps.metallicRoughness), orWhite(maps.occlusion), orWhite(maps.emissive),
            int(normalTexture), maps.clampToEdge};
}

std::array<VkDescriptorImageInfo, 2> MaterialCache::preparedImages(const MaterialMaps& maps, NormalMapTexture normalTexture) const {
    auto it = images_.find(setKey(maps, normalTexture));
    if (it == images_.end()) throw std::logic_error("preparedImages of a material prepare() did not make");
    return it->second;
}

VkDescriptorSet MaterialCache::preparedSet(const MaterialMaps& maps, NormalMapTexture normalTexture) const {
    auto it = sets_.find(setKey(maps, normalTexture));
    return it == sets_.end() ? VK_NULL_HANDLE : it->second;
}

void MaterialCache::prepare(const MaterialMaps& maps, NormalMapTexture normalTexture, gpu::UploadBatch& uploads) {
    SetKey key = setKey(maps, normalTexture);
    if (sets_.count(key) != 0) return;
    const void* base = std::get<0>(key);
    const void* normal = std::get<1>(key);
    const void* height = std::get<2>(key);
    for (const auto& owner :
         {std::shared_ptr<const void>(maps.baseColor), std::shared_ptr<const void>(maps.normal),
          std::shared_ptr<const void>(maps.height), std::shared_ptr<const void>(maps.metallicRoughness),
          std::shared_ptr<const void>(maps.occlusion), std::shared_ptr<const void>(maps.emissive)})
        if (owner) owners_.push_back(owner);

    const gpu::Texture* textures[kBindings] = {
        &texture(base, Kind::BaseColor, maps, uploads),
        &texture(normal, normalKind(normalTexture), maps, uploads),
        &texture(height, Kind::Height, maps, uploads),
        &texture(std::get<3>(key), Kind::Data, maps, uploads),      // metallic-roughness: UNORM
        &texture(std::get<4>(key), Kind::Data, maps, uploads),      // occlusion: UNORM
        &texture(std::get<5>(key), Kind::BaseColor, maps, uploads)}; // colour: sRGB
    VkDescriptorSet set = allocateSet();
    VkDescriptorImageInfo infos[kBindings];
    VkWriteDescriptorSet writes[kBindings];
    for (uint32_t b = 0; b < kBindings; ++b) {
        infos[b] = {textures[b]->sampler(), textures[b]->view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[b].dstSet = set;
        writes[b].dstBinding = b;
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[b].pImageInfo = &infos[b];
    }
    vkUpdateDescriptorSets(context_.device(), kBindings, writes, 0, nullptr);
    sets_.emplace(key, set);
    images_.emplace(key, std::array<VkDescriptorImageInfo, 2>{infos[0], infos[1]});
}

} // namespace wrinkle::render
