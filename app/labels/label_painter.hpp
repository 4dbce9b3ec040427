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

namespace lightlab {

/// The font the viewer and the painter use (Debian's fonts-dejavu-core).
const std::filesystem::path& labelFontPath();

/// The split view's divider: a vertical line `lineWidth` pixels wide centred
/// on column `x`, in `colour` (0xAABBGGRR) blended over the image, as the
/// viewer draws it between the two halves.
void paintDivider(RgbaImage& image, float x, float lineWidth, unsigned int colour);

class LabelPainter {
 public:
  /// Reads the font; nullopt with `error` naming the file when it cannot.
  static std::optional<LabelPainter> load(const std::filesystem::path& font, std::string* error);

  /// Width in pixels of `text` at `height` (the line height).
  float width(std::string_view text, float height) const;

  /// Draws each label's box and text over `image`; labels are kept inside
  /// the image as the viewer keeps them inside the view.
  void paint(RgbaImage& image, std::span<const ViewLabel> labels, float height) const;

 private:
  struct Font;
  explicit LabelPainter(std::shared_ptr<const Font> font) : m_font(std::move(font)) {}
  std::shared_ptr<const Font> m_font;
};

}  // namespace lightlab
