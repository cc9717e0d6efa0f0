#include "check/report_sheet.h"

#include <algorithm>
#include <cstdio>

#include "check/html_report.h"
#include "core/error.h"
#include "io/contact_sheet.h"

namespace wrinkle::check {

namespace {
// `image` scaled by a whole factor (nearest: pixels stay pixels) or shrunk to fit, centred on black.
Image8 fitted(const Image8& image, int side) {
    Image8 out(side, side, 4, 0);
    for (std::size_t i = 3; i < out.pixels.size(); i += 4) out.pixels[i] = 255;
    double scale = std::min(double(side) / image.width, double(side) / image.height);
    if (scale >= 1.0) scale = std::floor(scale);
    int w = std::max(1, int(image.width * scale)), h = std::max(1, int(image.height * scale));
    int x0 = (side - w) / 2, y0 = (side - h) / 2;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int sx = std::min(image.width - 1, int(x / scale)), sy = std::min(image.height - 1, int(y / scale));
            for (int c = 0; c < 3; ++c) out.at(x0 + x, y0 + y, c) = image.at(sx, sy, image.channels >= 3 ? c : 0);
        }
    return out;
}

Image8 blank(int side) {
    Image8 out(side, side, 4, 40);
    for (std::size_t i = 3; i < out.pixels.size(); i += 4) out.pixels[i] = 255;
    return out;
}
} // namespace

Image8 reportSheet(const RunSummary& run, int rows, int cell) {
    std::vector<io::LabelledImage> cells;
    for (const CaseResult* c : worstFirst(run.cases)) {
        if (!c->images || int(cells.size()) >= rows * 4) continue;
        const CaseImages& images = *c->images;
        char flip[32] = "FLIP map";
        if (c->flip) std::snprintf(flip, sizeof flip, "FLIP %.4f", c->flip->mean);
        char mean[48] = "diff";
        if (c->metrics) std::snprintf(mean, sizeof mean, "diff: mean %.3f", c->metrics->meanAbs);
        cells.push_back({c->name, images.expected ? fitted(*images.expected, cell) : blank(cell)});
        cells.push_back({std::string("actual: ") + statusName(c->status), fitted(images.actual, cell)});
        cells.push_back({mean, images.diff ? fitted(*images.diff, cell) : blank(cell)});
        cells.push_back({flip, images.flipMap ? fitted(*images.flipMap, cell) : blank(cell)});
    }
    if (cells.empty()) throw Error("no case kept its images for the sheet");
    return io::composeContactSheet(cells, 4);
}

} // namespace wrinkle::check
