#pragma once

// Where the keyboard is: in the panels (Dear ImGui's keyboard navigation
// moves through them with the arrow keys, Space presses) or in the 3D view
// (the arrow keys move the selected light, Ctrl+arrows orbit). A click on a
// panel gives it the keyboard, a click in the view takes it back, and F6
// switches between them for a keyboard alone.

namespace lightlab::keyboard_focus {

/// A panel has the keyboard (a Dear ImGui window is focused and navigable).
/// Read at once, between frames too: after toView() it is false before the
/// next frame begins.
bool inPanels();

/// The keyboard back to the view, as a click in it does: the page calls it
/// when the browser's focus comes to the canvas by the keyboard (Escape or
/// Tab out of the panels' elements), so the arrows then move the light
/// rather than the ring in a window that opened meanwhile.
void toView();

/// F6, as in a browser or an office program: the keyboard from the view to
/// the first of `windows` that is shown (by title: the sidebar, a
/// challenge's or an exercise's column), with the focus ring on its first
/// control; from there to the menu bar (Enter or ↓ opens a menu, the arrows
/// move, Enter chooses); from there back to the view. Between frames or in one.
void toggle(const char* const* windows, int count);

}  // namespace lightlab::keyboard_focus
