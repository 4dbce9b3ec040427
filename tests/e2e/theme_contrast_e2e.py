#!/usr/bin/env python3
"""Contrast of the panels, measured on screenshots (issue 23, WCAG 2.1 AA):
the real `lightlab` under Xvfb in each theme (View > Theme: dark, projector,
high-contrast) at 1280x720, at 1x and at presentation mode's x2 (200 % text,
1.4.4), an F12 screenshot with the panels each time; from the pixels alone:

 - text: every glyph in the menu bar and the sidebar (on the panel, in a
   field, on a header or a button) against the colour around it, at 4.5:1
   or more (1.4.3). A glyph is a small connected patch of pixels on none of
   the region's surfaces (colours two fonts wide and half a font tall); its
   colour is its pixel furthest from the surface around it (anti-aliased
   edges lie between the two), so a glyph no pixel of which is fully
   covered only reads lower;
 - control boundaries: where a field, a button or a header meets the panel
   (its left edge, away from rounded corners), the border or the fill
   against the panel, at 3:1 or more (1.4.11).

 - text on a filled shape: the digits of a slider's value where its grab
   passes under them (the α slider stands at 100, its grab under its value).
   A filled shape is measured as text when it holds a glyph's worth of
   pixels of the text's colour: those against the shape's own fill.
   widgets::legibleSlider* rings the digits with the field's colour, so
   they stand apart from the grab and are measured against the field.

Not measured: a disabled control's faded text (exempt from 1.4.3; the
scene has two lights so that Remove is enabled).

The measurement must be able to fail: each screenshot is also measured as a
washed-out projector shows it (every colour of the panels 75 % of the way to
the colour around it, doctored here from the real pixels), and that must
fall below both minimums. No theme made for the test ships in the program.

Exits 77 (CTest: skipped) when Xvfb, xdotool or ImageMagick are missing.
Set LIGHTLAB_E2E_KEEP=1 to keep the screenshots (THEME/Pictures/LightLab/).
"""

import argparse
import json
import os
import re
import subprocess
import sys
from array import array
from collections import Counter
from itertools import groupby

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import check, fail, pngs, start_xvfb  # noqa: E402

THEMES = ("dark", "projector", "high-contrast")
FONT_PX = 16  # app/ui/imgui_layer.cpp's kFontPixels (Xvfb's content scale is 1)
TEXT_MIN = 4.5
BOUNDARY_MIN = 3.0
WASH = 0.75  # the doctored screenshot: each colour this far towards the one around it


# --- WCAG 2.1 ---------------------------------------------------------------

def _linear(c):
    c /= 255.0
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


_LINEAR = [_linear(float(v)) for v in range(256)]
_LUMINANCE = {}


def luminance(p):
    """Relative luminance of a pixel packed as Image packs it."""
    value = _LUMINANCE.get(p)
    if value is None:
        value = 0.2126 * _LINEAR[p & 255] + 0.7152 * _LINEAR[(p >> 8) & 255] + 0.0722 * _LINEAR[(p >> 16) & 255]
        _LUMINANCE[p] = value
    return value


def ratio(a, b):
    la, lb = luminance(a), luminance(b)
    return (max(la, lb) + 0.05) / (min(la, lb) + 0.05)


# --- the image --------------------------------------------------------------

class Image:
    """The pixels as 32-bit integers, row by row: ImageMagick's RGBA bytes
    read as one unsigned int each, red in the low byte (only equality,
    luminance(), mix() and hexcolour() look inside)."""

    def __init__(self, width, height, pixels):
        self.w, self.h, self.p = width, height, pixels

    @staticmethod
    def read(path):
        ident = subprocess.run(["identify", "-format", "%w %h", path], capture_output=True, text=True, check=True)
        w, h = (int(v) for v in ident.stdout.split())
        raw = subprocess.run(["convert", path, "-depth", "8", "-alpha", "opaque", "rgba:-"], capture_output=True,
                             check=True).stdout
        if len(raw) != w * h * 4:
            fail(f"{path}: decoded {len(raw)} bytes for {w}x{h}")
        pixels = array("I")
        pixels.frombytes(raw)
        if sys.byteorder == "big":
            pixels.byteswap()
        return Image(w, h, pixels)

    def at(self, x, y):
        return self.p[y * self.w + x]


def mix(p, q, t):
    """p moved the fraction t of the way towards q (each channel)."""
    out = 0
    for shift in (0, 8, 16, 24):
        a, b = (p >> shift) & 255, (q >> shift) & 255
        out |= int(round(a + (b - a) * t)) << shift
    return out


def hexcolour(p):
    return f"#{p & 255:02x}{(p >> 8) & 255:02x}{(p >> 16) & 255:02x}"


class Region:
    """A rectangle of the image: [x0, x1) x [y0, y1)."""

    def __init__(self, x0, y0, x1, y1):
        self.x0, self.y0, self.x1, self.y1 = x0, y0, x1, y1


def layout(img):
    """The menu bar's height and the sidebar's right edge, found from the
    pixels: the view (the scene's background, as at the window's right edge
    half-way down) begins under the menu bar and right of the sidebar."""
    right = img.w - 3
    scene = img.at(right, img.h // 2)
    menu_h = next((y for y in range(1, img.h // 4) if img.at(right, y) == scene), None)
    if menu_h is None:
        fail("no menu bar found at the top of the screenshot")
    y = menu_h + 8
    sidebar_right = next((x + 1 for x in range(right, 0, -1) if img.at(x, y) != scene), None)
    if sidebar_right is None or sidebar_right > img.w * 0.7:
        fail(f"no sidebar found left of the view (row {y})")
    return menu_h, sidebar_right


# --- the measurement ---------------------------------------------------------

def surfaces(img, region, font):
    """The colours that text and controls sit on, most common first: the
    panel, then fields, headers, buttons. A surface is a colour two fonts
    wide and half a font tall somewhere; no glyph, slider grab, swatch or
    radio's dot is that wide, no border or band that tall."""
    wanted = 2 * font
    tall = max(2, font // 2)
    counts = Counter()
    long_runs = set()
    for y in range(region.y0, region.y1 - tall, 3):
        start = y * img.w + region.x0
        row = img.p[start:start + region.x1 - region.x0]
        counts.update(row)
        x = 0
        for p, run in groupby(row):
            n = len(list(run))
            # Half a font tall there too: a border's line (the colour of the text
            # in the high-contrast theme) or the α slider's bands are no surface.
            if n >= wanted and p not in long_runs:
                i = start + x + wanted - 1
                if all(img.p[i + k * img.w] == p for k in range(1, tall + 1)):
                    long_runs.add(p)
            x += n
    return [c for c, _ in counts.most_common() if c in long_runs]


def glyphs(img, region, font, solid, shapes=None):
    """(colour furthest from the surface around it, that surface, where) for
    each patch of pixels on none of the surfaces `solid` that has a glyph's
    size and shape. Patches are joined from each row's runs of such pixels
    (8-connected: a run touches the runs of the row above that overlap it or
    its two ends' diagonals). Patches that may be filled shapes (a grab and
    the digits joined to it, a swatch) go to `shapes`, as pixel rows."""
    w = img.w
    pixels = img.p
    on_surface = solid.__contains__
    parent = []  # union-find over runs

    def root(r):
        while parent[r] != r:
            parent[r] = parent[parent[r]]
            r = parent[r]
        return r

    runs = []  # (row start index, x0, x1, y)
    above = []
    for y in range(region.y0, region.y1):
        row = y * w
        mask = bytes(map(on_surface, pixels[row + region.x0:row + region.x1]))
        current = []
        j = 0  # the runs above, in x order, with the current run
        for m in re.finditer(rb"\x00+", mask):
            x0, x1 = region.x0 + m.start(), region.x0 + m.end()
            r = len(runs)
            runs.append((row, x0, x1, y))
            parent.append(r)
            while j < len(above) and runs[above[j]][2] < x0:
                j += 1
            k = j
            while k < len(above) and runs[above[k]][1] <= x1:  # overlapping or diagonal
                ra, rr = root(above[k]), root(r)
                if ra != rr:
                    parent[rr] = ra
                k += 1
            current.append(r)
        above = current
    patches = {}
    for r in range(len(runs)):
        patches.setdefault(root(r), []).append(runs[r])
    out = []
    for members in patches.values():
        bx0 = min(m[1] for m in members)
        bx1 = max(m[2] for m in members)
        by0 = members[0][3]
        by1 = members[-1][3] + 1
        bw, bh = bx1 - bx0, by1 - by0
        area = sum(m[2] - m[1] for m in members)
        if shapes is not None and bh <= 1.5 * font and bw <= 4 * font and area >= 0.25 * font * font:
            # Perhaps a filled shape with text over it: a grab joined to the digits on it.
            shapes.append(([(pixels[row + x0:row + x1], x0, y) for row, x0, x1, y in members], bx0, by0, bw, bh))
        if not (0.35 * font <= bh <= 1.25 * font and 0.25 * font <= bw <= 1.6 * font and area >= 0.04 * font * font):
            continue  # a border, a band, a dot, a tick mark
        if bw >= 0.45 * font and bh >= 0.45 * font and area >= 0.7 * bw * bh:
            continue  # a filled shape: a grab (text over it: text_on_shapes), a swatch, a radio's dot
        if bx0 <= region.x0 or by0 <= region.y0 or bx1 >= region.x1 or by1 >= region.y1:
            continue  # cut by the region's edge
        # What the patch is drawn on: the surface at its runs' ends.
        touching = Counter()
        for row, x0, x1, _ in members:
            touching[pixels[row + x0 - 1]] += 1
            touching[pixels[row + x1]] += 1
        (around, n), *others = touching.most_common()
        if around not in solid or (others and others[0][1] * 4 >= n):
            continue  # between two surfaces: the anti-aliased rim of a legend's box, a grab's edge
        patch = [pixels[row + x0:row + x1] for row, x0, x1, _ in members]
        darkest = min((min(part, key=luminance) for part in patch), key=luminance)
        lightest = max((max(part, key=luminance) for part in patch), key=luminance)
        colour = max(darkest, lightest, key=lambda p: ratio(p, around))
        out.append((colour, around, bx0, by0, bw, bh))
    return out


def text_on_shapes(texts, shapes, font):
    """Text drawn on a filled shape, as glyphs() reports it: a shape holding
    a glyph's worth of pixels of the text's colour (the commonest colour of
    the glyphs found) against the shape's fill, its commonest colour, which
    covers a quarter of a font's square or more (a grab does; no glyph's
    anti-aliased shades do). A
    glyph's fully covered pixels alone are counted, inside the shape's rim:
    a fifth of the smallest patch glyphs() takes for one."""
    if not texts:
        return []
    ink = Counter(t[0] for t in texts).most_common(1)[0][0]
    out = []
    for rows, x, y, w, h in shapes:
        fill, filled = Counter(p for part, _, _ in rows for p in part).most_common(1)[0]
        if filled < 0.25 * font * font:
            continue  # no fill: glyphs (a bold "B", a word), all anti-aliased edges
        # Inside the shape's rim: a swatch's border is drawn in the text's colour in the high-contrast theme.
        inked = sum(1 for part, x0, py in rows if y + 2 <= py < y + h - 2
                    for i, p in enumerate(part) if p == ink and x + 2 <= x0 + i < x + w - 2)
        if fill != ink and inked >= 0.008 * font * font:
            out.append((ink, fill, x, y, w, h))
    return out


def boundaries(img, region, panel, control_fills, font):
    """The contrast of each left edge where a control's fill meets the
    panel: the border pixels and the fill, the most contrasting of them."""
    w = img.w
    controls = set(control_fills)
    reach = max(2, int(0.3 * font))
    out = []
    for y in range(region.y0 + reach, region.y1 - reach, 2):  # an edge is many rows tall
        row = y * w
        on_panel = bytes(map(panel.__eq__, img.p[row + region.x0:row + region.x1 - 4 - reach]))
        for x in (region.x0 + m.start() for m in re.finditer(rb"\x01(?=\x00)", on_panel)):
            for d in range(1, 4):
                f = img.p[row + x + d]
                if f == panel:
                    break
                # The fill goes on to the right (not a glyph's stem or a border of
                # one of the fills' colours), and the edge is straight: the same
                # pixels a few rows up and down, not a rounded corner or a radio's
                # circle (whose thin anti-aliased rim the unit test's border colour
                # stands for).
                if f in controls and all(img.p[row + x + d + j] == f for j in range(reach)):
                    if all(img.p[row + k * w + x + j] == img.p[row + x + j]
                           for k in (-reach, reach) for j in range(d + 1)):
                        out.append((max(ratio(img.p[row + x + k], panel) for k in range(1, d + 1)), x, y, f))
                    break
    return out


class Measured:
    """The worst text and boundary ratios of a screenshot, and where."""

    def __init__(self, texts, edges, panel):
        self.texts = sorted(((ratio(t[0], t[1]),) + t for t in texts), key=lambda t: t[0])
        self.edges = sorted(edges)
        self.panel = panel
        self.text = self.texts[0][0]
        self.edge = self.edges[0][0]

    def worst(self, count=4):
        """The lowest few, for a failure's message."""
        lines = [f"  text {r:.2f}:1, {hexcolour(ink)} on {hexcolour(bg)}, a {w}x{h} glyph at ({x}, {y})"
                 for r, ink, bg, x, y, w, h in self.texts[:count]]
        lines += [f"  boundary {r:.2f}:1 where a {hexcolour(fill)} control meets the "
                  f"{hexcolour(self.panel)} panel at ({x}, {y})"
                  for r, x, y, fill in self.edges[:count]]
        return "\n".join(lines)


def measure(img, font):
    menu_h, sidebar_right = layout(img)
    scrollbar = int(1.2 * font)  # the sidebar's scrollbar and resize grip: not text, not a field
    menu = Region(0, 0, img.w, menu_h)
    side = Region(0, menu_h + 1, sidebar_right - scrollbar, img.h - scrollbar)
    side_fills = surfaces(img, side, font)
    shapes = []
    texts = glyphs(img, menu, font, set(surfaces(img, menu, font))) + glyphs(img, side, font, set(side_fills), shapes)
    texts += text_on_shapes(texts, shapes, font)
    edges = boundaries(img, side, side_fills[0], side_fills[1:], font)
    if len(texts) < 50 or len(edges) < 20:
        fail(f"found {len(texts)} glyphs and {len(edges)} control edges: too few to measure")
    return Measured(texts, edges, side_fills[0])


def washed_out(img):
    """The screenshot (at 1x) as a washed-out projector shows it: every pixel
    of the menu bar and sidebar moved WASH of the way to its region's panel
    colour."""
    menu_h, sidebar_right = layout(img)
    out = Image(img.w, img.h, array("I", img.p))
    for region in (Region(0, 0, img.w, menu_h), Region(0, menu_h + 1, sidebar_right, img.h)):
        panel = surfaces(img, region, FONT_PX)[0]
        washed = {}
        for y in range(region.y0, region.y1):
            row = y * img.w
            for i in range(row + region.x0, row + region.x1):
                p = img.p[i]
                q = washed.get(p)
                if q is None:
                    q = washed[p] = mix(p, panel, WASH)
                out.p[i] = q
    return out  # the view as it was: layout() still finds the panels


# --- the run -------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, _, env = e2e.sandbox("lightlab-theme-e2e-")
    # Two lights: light 1's Remove is enabled (a disabled control's faded text is exempt from 1.4.3).
    # A background no theme's panels use, so that the view is told from the panels.
    scene = {
        "version": 1,
        "background": [0.35, 0.2, 0.3],
        "camera": {"eye": [0, 0, 7], "target": [0, 0, 0], "fovy_deg": 40, "near": 1, "far": 50},
        "lights": [{"type": "point", "position": [2.0, 1.5, 1.5]}, {"type": "point", "position": [-3, 2, 2]}],
        "objects": [{"mesh": "sphere", "material": {"kd": [0.1, 0.2, 0.6], "shininess": 100}}],
    }
    scene_path = os.path.join(tmp, "scene.json")
    json.dump(scene, open(scene_path, "w"))
    script = "frames 3\nkey F12\nkey F9\nframes 5\nkey F12\nquit\n"

    xvfb, display = start_xvfb()
    failures = []
    runs = []
    try:
        # The three themes at once, each with its own home and config folder (the
        # machine's cores draw them; measuring is the test's own time).
        for name in THEMES:
            home = os.path.join(tmp, name)
            # The theme as View > Theme keeps it; presentation mode at x2, off at the start (F9 turns it on).
            settings = {"theme": name, "presentation": False, "presentation_scale": 2.0, "screenshot_with_panels": True}
            runs.append((name, home, *e2e.scripted_viewer(args.lightlab, home, settings, script,
                                                          dict(env, HOME=home, DISPLAY=display), [scene_path])))
        for name, home, proc, log_path in runs:
            e2e.finished(f"the {name} run", proc, log_path, timeout=60)
            config = os.path.join(home, "config", "lightlab")
            shots = os.path.join(home, "Pictures", "LightLab")
            taken = pngs(shots)
            check(len(taken) == 2, f"the {name} run took its two screenshots ({len(taken)})")
            saved = json.load(open(os.path.join(config, "viewer.json")))
            check(saved.get("theme") == name, f"viewer.json keeps the theme ({saved.get('theme')!r})")
            for shot, scale in zip(taken, (1, 2)):
                img = Image.read(os.path.join(shots, shot))
                check((img.w, img.h) == (1280, 720), f"{name} x{scale}: the screenshot is 1280x720 ({img.w}x{img.h})")
                m = measure(img, FONT_PX * scale)
                print(f"{name:13} x{scale}: text {m.text:5.2f}:1 (worst of {len(m.texts)} glyphs), "
                      f"control boundaries {m.edge:5.2f}:1 (worst of {len(m.edges)} edges)")
                if m.text < TEXT_MIN or m.edge < BOUNDARY_MIN:
                    failures.append(f"{name} x{scale}: under {TEXT_MIN}:1 for text or {BOUNDARY_MIN}:1 for "
                                    f"boundaries ({shot}):\n{m.worst()}")
                if scale == 1:  # the same measurement on the washed-out copy must fail
                    w = measure(washed_out(img), FONT_PX * scale)
                    check(w.text < TEXT_MIN and w.edge < BOUNDARY_MIN,
                          f"{name}: washed out, the measurement fails as it should "
                          f"(text {w.text:.2f}:1, boundaries {w.edge:.2f}:1)")
        if failures:
            fail("\n".join(failures))
        print("ok: text at 4.5:1 and control boundaries at 3:1 or more in every theme, at 1x and x2")
    finally:
        for _, _, proc, _ in runs:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        e2e.tear_down(xvfb, tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())
