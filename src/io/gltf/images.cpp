// A glTF model's images (glTF 2.0 §3.8.1: PNG or JPEG, in a buffer view or a file), decoded into RGBA8
// textures: the ones the draws read, on every core at once, each within the limits before its pixels are
// allocated and all together within the total-pixel limit.
#include <algorithm>
#include <atomic>
#include <thread>

#include "io/gltf/convert.h"
#include "io/jpeg_codec.h"
#include "io/png_codec.h"

namespace wrinkle::io::gltf {
namespace {

// The pixel count an encoded image's header claims (0 when it cannot tell: the decode will say why).
long long claimedPixels(const std::vector<unsigned char>& bytes) {
    if (png::hasPngSignature(bytes.data(), bytes.size()) && bytes.size() >= 24) {
        auto be32 = [&](std::size_t at) {
            return (long long)bytes[at] << 24 | (long long)bytes[at + 1] << 16 | (long long)bytes[at + 2] << 8 |
                   (long long)bytes[at + 3];
        };
        return be32(16) * be32(20); // IHDR's width and height follow the signature and the chunk's length/type
    }
    ImageLimits unlimited{1 << 30, 1LL << 62, 4};
    jpeg::Header header;
    std::string ignored;
    if (jpeg::readHeader(bytes.data(), bytes.size(), unlimited, header, ignored))
        return (long long)header.width * header.height;
    return 0;
}

} // namespace

Image8 decodeImage(const Source& source, const tinygltf::Model& model, int imageIndex) {
    std::string what = "image " + std::to_string(imageIndex);
    if (imageIndex < 0 || std::size_t(imageIndex) >= model.images.size()) source.fail(what + " does not exist");
    const tinygltf::Image& image = model.images[std::size_t(imageIndex)];
    const std::vector<unsigned char>& bytes = image.image;
    if (!image.uri.empty()) what += " (" + image.uri + ")";
    if (bytes.empty()) source.fail(what + ": no data (file missing or unreadable)");
    // glTF core allows PNG and JPEG; telling them apart by content also catches a wrong mimeType.
    const bool png = png::hasPngSignature(bytes.data(), bytes.size());
    if (!png && !jpeg::hasSignature(bytes.data(), bytes.size())) source.fail(what + ": neither PNG nor JPEG data");

    const ImageLimits& limits = source.limits.image;
    Image8 decoded;
    std::string error;
    if (!png) {
        if (!jpeg::decode(bytes.data(), bytes.size(), limits, decoded, error, true)) source.fail(what + ": " + error);
        return decoded; // already RGBA
    }
    png::Decoded d;
    if (!png::decode(bytes.data(), bytes.size(), limits, d, error)) source.fail(what + ": " + error);
    decoded = png::toImage<std::uint8_t>(std::move(d));
    if (decoded.channels > 4) source.fail(what + ": " + std::to_string(decoded.channels) + " channels; 1-4 are read");
    if (decoded.channels == 4) return decoded;
    Image8 rgba(decoded.width, decoded.height, 4, 255);
    const bool gray = decoded.channels < 3;
    for (std::size_t p = 0, n = std::size_t(decoded.width) * std::size_t(decoded.height); p < n; ++p) {
        const std::uint8_t* from = &decoded.pixels[p * std::size_t(decoded.channels)];
        std::uint8_t* to = &rgba.pixels[p * 4];
        for (int c = 0; c < 3; ++c) to[c] = from[gray ? 0 : c];
        if (decoded.channels == 2) to[3] = from[1];
    }
    return rgba;
}

void ImageCache::decodeAhead(const std::vector<int>& images) {
    std::vector<int> chosen;
    long long pixels = pixels_;
    for (int image : images) {
        if (images_.count(image) || failed_.count(image)) continue;
        pixels += claimedPixels(model_.images[std::size_t(image)].image);
        if (pixels > source_.limits.maxTotalTexturePixels) break; // get() reports the limit, in order
        chosen.push_back(image);
    }
    std::vector<std::shared_ptr<const Image8>> decoded(chosen.size());
    std::vector<std::exception_ptr> errors(chosen.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next++; i < chosen.size(); i = next++) {
            try {
                decoded[i] = std::make_shared<const Image8>(decodeImage(source_, model_, chosen[i]));
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    const std::size_t threads = std::min<std::size_t>(chosen.size(), std::max(1u, std::thread::hardware_concurrency()));
    {
        std::vector<std::jthread> helpers;
        for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
        work();
    }
    for (std::size_t i = 0; i < chosen.size(); ++i) {
        if (errors[i]) failed_.emplace(chosen[i], errors[i]);
        else ahead_.emplace(chosen[i], std::move(decoded[i]));
    }
}

std::shared_ptr<const Image8> ImageCache::get(int image) {
    auto it = images_.find(image);
    if (it != images_.end()) return it->second;
    if (auto failed = failed_.find(image); failed != failed_.end()) std::rethrow_exception(failed->second);
    std::shared_ptr<const Image8> decoded;
    if (auto ahead = ahead_.find(image); ahead != ahead_.end()) {
        decoded = std::move(ahead->second);
        ahead_.erase(ahead);
    } else {
        decoded = std::make_shared<const Image8>(decodeImage(source_, model_, image));
    }
    pixels_ += (long long)decoded->width * decoded->height;
    if (pixels_ > source_.limits.maxTotalTexturePixels)
        source_.fail("the textures drawn hold more than " + std::to_string(source_.limits.maxTotalTexturePixels) +
                     " pixels together");
    images_.emplace(image, decoded);
    return decoded;
}

} // namespace wrinkle::io::gltf
