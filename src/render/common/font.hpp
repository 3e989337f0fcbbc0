// The built-in glyph atlas (DejaVu Sans rasterised once by src/render/tools/make_font_atlas.cpp):
// metrics for text layout, and the decoded 8-bit coverage image for the GL back end's texture.
#pragma once

#include <cstdint>
#include <vector>

namespace occnav::render_detail {

struct FontAtlasData {
  int pixel_size;    // em size the atlas was rasterised at, px
  int width;         // atlas size, px
  int height;
  int ascender;      // px at pixel_size
  int descender;     // positive, px at pixel_size
  int line_height;   // px at pixel_size
};

struct GlyphInfo {
  unsigned codepoint;
  int x, y, w, h;              // rectangle in the atlas, px
  int bearing_x, bearing_y;    // pen to the bitmap's left and top edge, px
  int advance;                 // pen advance, 26.6 fixed point px
};

extern const FontAtlasData kFontAtlas;
extern const GlyphInfo kGlyphs[];
extern const int kGlyphCount;
extern const unsigned char kAtlasRle[];
extern const int kAtlasRleSize;

// The glyph for `codepoint`, or '?' when the atlas lacks it.
const GlyphInfo& glyph(unsigned codepoint);
// The atlas as width·height coverage bytes, top row first (decoded once, thread-safe).
const std::vector<std::uint8_t>& atlas_pixels();
// Decodes one UTF-8 code point at `s[i]` and advances `i` (invalid bytes give U+FFFD).
unsigned next_codepoint(const char* s, std::size_t n, std::size_t& i);

}  // namespace occnav::render_detail
