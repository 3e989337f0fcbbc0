// An RGBA8 image in memory and its PNG form. Rows are stored top row first (the usual image
// order, not OpenGL's), four bytes a pixel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace occnav {

// A colour with 8-bit channels; a = 255 is opaque.
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  constexpr bool operator==(const Rgba&) const = default;
};

struct Image {
  int width = 0;                     // px
  int height = 0;                    // px
  std::vector<std::uint8_t> rgba;    // width·height·4 bytes, row-major, top row first

  Rgba at(int x, int y) const {
    const std::uint8_t* p = rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    return {p[0], p[1], p[2], p[3]};
  }
};

// Writes `image` as an 8-bit RGB PNG (alpha dropped: snapshots are opaque). `compression` is the
// zlib level 0–9; the default 1 is ~4× faster than libpng's default for ~15% larger files.
// Throws InputError when the file cannot be written.
void write_png(const std::string& path, const Image& image, int compression = 1);
// Reads a PNG (any bit depth or colour type) into RGBA8. Throws InputError when the file is not
// a readable PNG.
Image read_png(const std::string& path);

}  // namespace occnav
