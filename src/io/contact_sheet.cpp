#include "io/contact_sheet.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "io/image_backend.h"

namespace wrinkle::io {

namespace {
// Debian's fonts-dejavu-core; OIIO's own search (OPENIMAGEIO_FONTS, system folders) is the fallback.
std::string labelFont() {
    const char* candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                "/usr/share/fonts/TTF/DejaVuSans.ttf"};
    for (const char* path : candidates)
        if (std::filesystem::exists(path)) return path;
    return "DejaVuSans";
}
} // namespace

Image8 composeContactSheet(const std::vector<LabelledImage>& cells, int columns) {
    if (cells.empty()) throw Error("contact sheet: no images");
    const int w = cells[0].image.width, h = cells[0].image.height;
    for (const auto& cell : cells)
        if (cell.image.width != w || cell.image.height != h || cell.image.channels != 4)
            throw Error("contact sheet: every image must be RGBA and " + std::to_string(w) + "x" + std::to_string(h));
    columns = std::max(1, std::min(columns, int(cells.size())));
    const int rows = (int(cells.size()) + columns - 1) / columns;
    const int fontSize = std::clamp(w / 16, 11, 20);
    const int strip = fontSize + 8;
    const int cellH = h + strip;

    Image8 out(columns * w, rows * cellH, 4);
    const std::uint8_t background[4] = {23, 23, 26, 255};
    for (std::size_t p = 0; p < out.pixels.size(); p += 4) std::memcpy(&out.pixels[p], background, 4);
    const std::size_t cellRow = std::size_t(w) * 4;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        int cx = int(i) % columns * w, cy = int(i) / columns * cellH + strip;
        for (int y = 0; y < h; ++y)
            std::memcpy(&out.at(cx, cy + y), &cells[i].image.pixels[std::size_t(y) * cellRow], cellRow);
    }
    ImageBackend& text = imageBackend();
    const std::string font = labelFont();
    const float textColor[4] = {0.92f, 0.92f, 0.92f, 1.0f};
    for (std::size_t i = 0; i < cells.size(); ++i) {
        int cx = int(i) % columns * w, cy = int(i) / columns * cellH;
        int labelSize = fontSize; // long labels shrink to fit their cell rather than run into the next
        while (labelSize > 7 && text.textWidth(cells[i].label, labelSize, font) > w - 10) --labelSize;
        text.drawText(out, cx + 6, cy + strip - 6, cells[i].label, labelSize, font, textColor);
    }
    return out;
}

} // namespace wrinkle::io
