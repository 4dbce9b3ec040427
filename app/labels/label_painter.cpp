#include "labels/label_painter.hpp"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

namespace lightlab {

struct LabelPainter::Font {
  std::vector<unsigned char> data;  // stbtt_fontinfo points into it
  stbtt_fontinfo info{};
};

namespace {

// UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<char32_t> codePoints(std::string_view s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int length = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    if (length == 0 || i + static_cast<std::size_t>(length) > s.size()) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t c = length == 1 ? b : b & (0x7F >> length);
    for (int k = 1; k < length; ++k) {
      c = (c << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
    }
    out.push_back(c);
    i += static_cast<std::size_t>(length);
  }
  return out;
}

// A label colour (0xAABBGGRR) as RGB 0…255 and an opacity in [0, 1].
struct Colour {
  float rgb[3];
  float opacity;
};
Colour unpack(unsigned int c) {
  return {{static_cast<float>(c & 0xFFu), static_cast<float>((c >> 8) & 0xFFu), static_cast<float>((c >> 16) & 0xFFu)},
          static_cast<float>((c >> 24) & 0xFFu) / 255.0f};
}

// A character's glyph: in the first face that has it (else the first face's
// "missing" glyph), with its face's scale: the line height is the first
// face's, and a fallback is drawn at the first face's em size (as the
// viewer's atlas merges it), not at its own taller line.
struct Glyph {
  const stbtt_fontinfo* info;
  int index;
  float scale;
};
template <typename Fonts>
Glyph glyphFor(const Fonts& fonts, char32_t cp, float height) {
  const stbtt_fontinfo* first = &fonts.front()->info;
  const float scale = stbtt_ScaleForPixelHeight(first, height);
  for (const auto& f : fonts) {
    if (const int index = stbtt_FindGlyphIndex(&f->info, static_cast<int>(cp)); index != 0) {
      if (&f->info == first) {
        return {first, index, scale};
      }
      const float em = scale / stbtt_ScaleForMappingEmToPixels(first, 1.0f);
      return {&f->info, index, stbtt_ScaleForMappingEmToPixels(&f->info, em)};
    }
  }
  return {first, 0, scale};
}

// Walks the pen along `cps` at the line height, kerning included (within a
// face): calls glyph(Glyph, penX) for each, penX from 0; returns the total advance.
template <typename Fonts, typename GlyphFn>
float layOut(const Fonts& fonts, const std::vector<char32_t>& cps, float height, GlyphFn glyph) {
  float pen = 0.0f;
  for (std::size_t i = 0; i < cps.size(); ++i) {
    const Glyph g = glyphFor(fonts, cps[i], height);
    glyph(g, pen);
    int advance = 0, bearing = 0;
    stbtt_GetGlyphHMetrics(g.info, g.index, &advance, &bearing);
    pen += static_cast<float>(advance) * g.scale;
    if (i + 1 < cps.size()) {
      const Glyph next = glyphFor(fonts, cps[i + 1], height);
      if (next.info == g.info) {
        pen += static_cast<float>(stbtt_GetGlyphKernAdvance(g.info, g.index, next.index)) * g.scale;
      }
    }
  }
  return pen;
}

// Blends `colour` (RGB 0…255) over pixel (x, y) with opacity a in [0, 1].
void blend(RgbaImage& image, int x, int y, const float colour[3], float a) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || a <= 0.0f) {
    return;
  }
  std::uint8_t* p =
      &image
           .pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) *
                   4];
  for (int c = 0; c < 3; ++c) {
    const float v = colour[c] * a + static_cast<float>(p[c]) * (1.0f - a);
    p[c] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  }
  p[3] = 255;
}

// Coverage of pixel (x, y) by a rectangle with rounded corners, by the
// distance of the pixel centre from the nearest corner circle.
float roundedRectCoverage(float x0, float y0, float x1, float y1, float px, float py) {
  const float cx = std::clamp(px, x0 + kLabelRounding, x1 - kLabelRounding);
  const float cy = std::clamp(py, y0 + kLabelRounding, y1 - kLabelRounding);
  const float d = std::hypot(px - cx, py - cy) - kLabelRounding;
  return std::clamp(0.5f - d, 0.0f, 1.0f);
}

}  // namespace

void paintDivider(RgbaImage& image, float x, float lineWidth, unsigned int colour) {
  const Colour c = unpack(colour);
  const float x0 = x - 0.5f * lineWidth, x1 = x + 0.5f * lineWidth;
  for (int px = static_cast<int>(std::floor(x0)); px < static_cast<int>(std::ceil(x1)); ++px) {
    // The share of the pixel column the line covers.
    const float cover =
        std::clamp(std::min(x1, static_cast<float>(px + 1)) - std::max(x0, static_cast<float>(px)), 0.0f, 1.0f);
    for (int py = 0; py < image.height; ++py) {
      blend(image, px, py, c.rgb, cover * c.opacity);
    }
  }
}

const std::filesystem::path& labelFontPath() {
  static const std::filesystem::path path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  return path;
}

const LabelFallbackFont& labelFallbackFont() {
  static const LabelFallbackFont font{"/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc", 2};  // SC
  return font;
}

std::shared_ptr<LabelPainter::Font> LabelPainter::readFace(const std::filesystem::path& font, int index,
                                                           const char* package, std::string* error) {
  std::ifstream in(font, std::ios::binary);
  if (!in) {
    *error = font.string() + ": cannot open the label font (Debian package " + package + ")";
    return nullptr;
  }
  auto f = std::make_shared<LabelPainter::Font>();
  f->data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const int offset = f->data.size() > 12 ? stbtt_GetFontOffsetForIndex(f->data.data(), index) : -1;
  if (offset < 0 || stbtt_InitFont(&f->info, f->data.data(), offset) == 0) {
    *error = font.string() + ": not a TrueType font" +
             (index > 0 ? " (or one without a face " + std::to_string(index) + ")" : std::string());
    return nullptr;
  }
  return f;
}

std::optional<LabelPainter> LabelPainter::load(const std::filesystem::path& font, std::string* error) {
  auto f = readFace(font, 0, "fonts-dejavu-core", error);
  if (!f) {
    return std::nullopt;
  }
  return LabelPainter(std::move(f));
}

bool LabelPainter::addFallback(const std::filesystem::path& font, int index, std::string* error) {
  auto f = readFace(font, index, "fonts-noto-cjk", error);
  if (!f) {
    return false;
  }
  m_fonts.push_back(std::move(f));
  m_fallbackTried = true;
  return true;
}

bool LabelPainter::lacksGlyphs(std::string_view text) const {
  for (const char32_t cp : codePoints(text)) {
    if (cp >= 0x20 && glyphFor(m_fonts, cp, 10.0f).index == 0) {
      return true;
    }
  }
  return false;
}

void LabelPainter::fallBackFor(std::string_view text) const {
  if (m_fallbackTried || !lacksGlyphs(text)) {
    return;
  }
  m_fallbackTried = true;
  std::string ignored;  // without the face, the characters are drawn as the font's "missing" box
  if (auto f = readFace(labelFallbackFont().file, labelFallbackFont().index, "fonts-noto-cjk", &ignored)) {
    m_fonts.push_back(std::move(f));
  }
}

float LabelPainter::width(std::string_view text, float height) const {
  fallBackFor(text);
  return layOut(m_fonts, codePoints(text), height, [](const Glyph&, float) {});
}

void LabelPainter::paint(RgbaImage& image, std::span<const ViewLabel> labels, float labelHeight) const {
  const stbtt_fontinfo& info = m_fonts.front()->info;
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  const glm::vec2 size(static_cast<float>(image.width), static_cast<float>(image.height));
  std::vector<unsigned char> glyph;
  for (const ViewLabel& label : labels) {
    fallBackFor(label.text);
    const std::vector<char32_t> cps = codePoints(label.text);
    const float fullWidth = layOut(m_fonts, cps, labelHeight, [](const Glyph&, float) {});
    const LabelPlacement placed = placeLabel(label, fullWidth, labelHeight, size);
    // Shrunk to its room, the label is laid out again at its own height.
    const float height = placed.height;
    const float scale = stbtt_ScaleForPixelHeight(&info, height);
    const float textWidth = layOut(m_fonts, cps, height, [](const Glyph&, float) {});
    const glm::vec2 at = placed.topLeft;

    const float black[3] = {0.0f, 0.0f, 0.0f};
    const float bx0 = at.x - kLabelPadX, by0 = at.y - kLabelPadY;
    const float bx1 = at.x + textWidth + kLabelPadX, by1 = at.y + height + kLabelPadY;
    for (int py = static_cast<int>(std::floor(by0)); py < static_cast<int>(std::ceil(by1)); ++py) {
      for (int px = static_cast<int>(std::floor(bx0)); px < static_cast<int>(std::ceil(bx1)); ++px) {
        const float a =
            roundedRectCoverage(bx0, by0, bx1, by1, static_cast<float>(px) + 0.5f, static_cast<float>(py) + 0.5f);
        blend(image, px, py, black, static_cast<float>(kLabelBoxAlpha) / 255.0f * a);
      }
    }

    const Colour colour = unpack(label.colour);
    const float baseline = at.y + static_cast<float>(ascent) * scale;
    layOut(m_fonts, cps, height, [&](const Glyph& g, float penX) {
      const float pen = at.x + penX;
      const float fx = pen - std::floor(pen);
      const float fy = baseline - std::floor(baseline);
      int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      stbtt_GetGlyphBitmapBoxSubpixel(g.info, g.index, g.scale, g.scale, fx, fy, &x0, &y0, &x1, &y1);
      const int gw = x1 - x0, gh = y1 - y0;
      if (gw <= 0 || gh <= 0) {
        return;  // a space
      }
      glyph.assign(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh), 0);
      stbtt_MakeGlyphBitmapSubpixel(g.info, glyph.data(), gw, gh, gw, g.scale, g.scale, fx, fy, g.index);
      const int ox = static_cast<int>(std::floor(pen)) + x0;
      const int oy = static_cast<int>(std::floor(baseline)) + y0;
      for (int gy = 0; gy < gh; ++gy) {
        for (int gx = 0; gx < gw; ++gx) {
          const float coverage =
              static_cast<float>(
                  glyph[static_cast<std::size_t>(gy) * static_cast<std::size_t>(gw) + static_cast<std::size_t>(gx)]) /
              255.0f;
          blend(image, ox + gx, oy + gy, colour.rgb, coverage * colour.opacity);
        }
      }
    });
  }
}

}  // namespace lightlab
