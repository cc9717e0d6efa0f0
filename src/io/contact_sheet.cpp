#include "io/contact_sheet.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"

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

    OIIO::ImageSpec spec(columns * w, rows * cellH, 4, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf sheet(spec);
    const float background[4] = {0.09f, 0.09f, 0.10f, 1.0f};
    OIIO::ImageBufAlgo::fill(sheet, background);
    const std::string font = labelFont();
    const float textColor[4] = {0.92f, 0.92f, 0.92f, 1.0f};
    for (std::size_t i = 0; i < cells.size(); ++i) {
        int cx = int(i) % columns * w, cy = int(i) / columns * cellH;
        OIIO::ImageSpec cellSpec(w, h, 4, OIIO::TypeDesc::UINT8);
        OIIO::ImageBuf cell(cellSpec, const_cast<uint8_t*>(cells[i].image.pixels.data()));
        OIIO::ImageBufAlgo::paste(sheet, cx, cy + strip, 0, 0, cell);
        int labelSize = fontSize; // long labels shrink to fit their cell rather than run into the next
        while (labelSize > 7 && OIIO::ImageBufAlgo::text_size(cells[i].label, labelSize, font).width() > w - 10)
            --labelSize;
        if (!OIIO::ImageBufAlgo::render_text(sheet, cx + 6, cy + strip - 6, cells[i].label, labelSize, font,
                                             textColor))
            throw Error("contact sheet: cannot draw labels (" + sheet.geterror() +
                        "); install fonts-dejavu-core");
    }
    Image8 out(spec.width, spec.height, 4);
    sheet.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, out.pixels.data());
    return out;
}

} // namespace wrinkle::io
