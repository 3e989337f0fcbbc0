#include "font.hpp"

#include <algorithm>

namespace occnav::render_detail {

const GlyphInfo& glyph(unsigned codepoint) {
  // The table is sorted by code point except the few symbols appended at its end: ASCII is
  // indexed directly, the rest searched.
  if (codepoint >= 32 && codepoint < 127 && kGlyphs[codepoint - 32].codepoint == codepoint)
    return kGlyphs[codepoint - 32];
  for (int i = 0; i < kGlyphCount; ++i)
    if (kGlyphs[i].codepoint == codepoint) return kGlyphs[i];
  return kGlyphs['?' - 32];
}

const std::vector<std::uint8_t>& atlas_pixels() {
  static const std::vector<std::uint8_t> pixels = [] {
    std::vector<std::uint8_t> out;
    out.reserve(static_cast<std::size_t>(kFontAtlas.width) * kFontAtlas.height);
    for (int i = 0; i < kAtlasRleSize; ++i) {
      if (kAtlasRle[i] == 0) {
        out.insert(out.end(), kAtlasRle[i + 1], 0);
        ++i;
      } else {
        out.push_back(kAtlasRle[i]);
      }
    }
    out.resize(static_cast<std::size_t>(kFontAtlas.width) * kFontAtlas.height, 0);
    return out;
  }();
  return pixels;
}

unsigned next_codepoint(const char* s, std::size_t n, std::size_t& i) {
  const auto b0 = static_cast<unsigned char>(s[i++]);
  if (b0 < 0x80) return b0;
  int extra = 0;
  unsigned cp = 0;
  if ((b0 & 0xE0) == 0xC0) { extra = 1; cp = b0 & 0x1F; }
  else if ((b0 & 0xF0) == 0xE0) { extra = 2; cp = b0 & 0x0F; }
  else if ((b0 & 0xF8) == 0xF0) { extra = 3; cp = b0 & 0x07; }
  else return 0xFFFD;
  for (int k = 0; k < extra; ++k) {
    if (i >= n || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return cp;
}

}  // namespace occnav::render_detail
