// A labelled grid of images in one picture: the contact sheet of `wrinkle render --all-modes`.
#pragma once

#include <string>
#include <vector>

#include "core/image.h"

namespace wrinkle::io {

struct LabelledImage {
    std::string label;
    Image8 image; // RGBA8, all of one size
};

// `columns` cells per row; each cell is the image with its label on a strip above it.
// Throws wrinkle::Error when the images differ in size or no font can draw the labels.
Image8 composeContactSheet(const std::vector<LabelledImage>& cells, int columns);

} // namespace wrinkle::io
