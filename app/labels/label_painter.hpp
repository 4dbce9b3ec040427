#pragma once

// Paints view labels (labels/view_labels.hpp) into an image on the CPU, as
// the viewer draws them over the view: DejaVu Sans at the label height on a
// translucent dark box. Screenshots and `lightlab render --labels` use it,
// so an exported image carries the same text as the screen. The glyphs come
// from Debian's stb_truetype (libstb); no GL.

#include "image/png_file.hpp"
#include "labels/view_labels.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// The font the viewer and the painter use (Debian's fonts-dejavu-core).
const std::filesystem::path& labelFontPath();

/// The face for the characters DejaVu Sans lacks, a translation's words in
/// Chinese (Noto Sans CJK SC in Debian's fonts-noto-cjk: the file and the
/// face's index in it), as the viewer's atlas merges them.
struct LabelFallbackFont {
  std::filesystem::path file;
  int index = 0;
};
const LabelFallbackFont& labelFallbackFont();

/// The split view's divider: a vertical line `lineWidth` pixels wide centred
/// on column `x`, in `colour` (0xAABBGGRR) blended over the image, as the
/// viewer draws it between the two halves.
void paintDivider(RgbaImage& image, float x, float lineWidth, unsigned int colour);

class LabelPainter {
 public:
  /// Reads the font; nullopt with `error` naming the file when it cannot.
  static std::optional<LabelPainter> load(const std::filesystem::path& font, std::string* error);

  /// Adds a face for the characters the font lacks (labelFallbackFont()):
  /// each character is drawn from the first face that has it. False, with
  /// `error` naming the file, when it cannot be read; the labels then keep
  /// the first face alone. (A label with characters no face has loads
  /// labelFallbackFont() by itself, once; this says when it cannot.)
  bool addFallback(const std::filesystem::path& font, int index, std::string* error);

  /// True when a character of `text` is in none of the faces.
  bool lacksGlyphs(std::string_view text) const;

  /// Width in pixels of `text` at `height` (the line height).
  float width(std::string_view text, float height) const;

  /// Draws each label's box and text over `image`; labels are kept inside
  /// the image as the viewer keeps them inside the view.
  void paint(RgbaImage& image, std::span<const ViewLabel> labels, float height) const;

 private:
  struct Font;
  // Face `index` of a font file (a .ttc holds several), or nullptr and `error`.
  static std::shared_ptr<Font> readFace(const std::filesystem::path& font, int index, const char* package,
                                        std::string* error);
  explicit LabelPainter(std::shared_ptr<const Font> font) : m_fonts{std::move(font)} {}
  // labelFallbackFont() added the first time a text needs it (Chinese captions).
  void fallBackFor(std::string_view text) const;
  mutable std::vector<std::shared_ptr<const Font>> m_fonts;  ///< the font, then its fallbacks
  mutable bool m_fallbackTried = false;
};

}  // namespace lightlab
