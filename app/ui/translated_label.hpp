#pragma once

namespace lightlab {

/// A Dear ImGui label in the current language whose ID stays the English's:
/// "Añadir luz###Add light" (ImGui shows what comes before "##" and makes
/// the ID from "###" on). So a control keeps its state, its undo step and
/// its element on the page when the language changes, and in every
/// language it is the same control. `english` may carry an ImGui ID of its
/// own ("Position##light3": the catalog's translation keeps the "##light3").
///
/// `english` is a string literal (the extractor reads it there); the text
/// returned is valid until the language changes. For text that is not a
/// label (widgets::text, tooltips) use i18n::tr, which adds no ID.
const char* trLabel(const char* english);

}  // namespace lightlab
