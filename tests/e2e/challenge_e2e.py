#!/usr/bin/env python3
"""End-to-end test of a challenge in the viewer window, solved as a student would.

Starts its own Xvfb and the real `lightlab` binary on builtin:challenge-shininess
(find α; the hidden value is 90) with LIGHTLAB_CHALLENGE_LOG, where the viewer
appends each score it measures ("share mean best matched"), and:

 1. at the start (α = 32) the score is below 100 % and not matched, the view's
    two halves (Target | Yours) differ, and nothing in the panel is green;
 2. Ctrl+click on the α slider (found on screen by its grab's colour), type
    70, Enter: the score rises but is still below 100 %, not matched (α = 89
    or 91 would be: they differ from 90 by less than 3/255 at every pixel);
 3. the same with 90: the score is 100 % with a mean difference of 0, matched;
    the halves are the same image, and "Matched!" is shown in green;
 4. Reveal, then Set these values on the light-position challenge: matched
    too (the button sets the hidden values).

Needs Xvfb, xdotool and ImageMagick. Exits 77 (CTest: skipped) without them.
"""

import argparse
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import Viewer, check, read_rgb, wait_for  # noqa: E402

# The dark theme's colours (app/ui/theme.cpp, darkColours and darkThemeColours):
GRAB = (89, 158, 250)       # SliderGrab (0.35, 0.62, 0.98)
BUTTON = (43, 79, 122)      # a Button (0.26, 0.59, 0.98, 0.40) over the window's background
BAR = (56, 107, 184)        # the score's ProgressBar (PlotHistogram, 0.22, 0.42, 0.72)
GREEN = (89, 230, 102)      # Matched! in the panel (successText) and the caption, (0.35, 0.9, 0.4)


class Shot:
    """The window as it was: width, height and its RGB pixels."""

    def __init__(self, viewer, tmp, name):
        path = os.path.join(tmp, name + ".png")
        subprocess.run(["import", "-window", viewer.wid, path], env=viewer.env, check=True)
        self.w, self.h, self.raw = read_rgb(path)

    def at(self, x, y):
        i = (y * self.w + x) * 3
        return self.raw[i], self.raw[i + 1], self.raw[i + 2]

    def find(self, colour, x0, y0, x1, y1, tolerance=12, step=1):
        return [(x, y) for y in range(y0, min(y1, self.h), step) for x in range(x0, min(x1, self.w), step)
                if near(self.at(x, y), colour, tolerance)]


def near(p, colour, tolerance=12):
    return all(abs(p[i] - colour[i]) <= tolerance for i in range(3))


def rows_of(hits):
    return sorted({y for _, y in hits})


def bands(ys):
    """Runs of consecutive rows: [(first, last), ...]."""
    out = []
    for y in ys:
        if out and y == out[-1][1] + 1:
            out[-1] = (out[-1][0], y)
        else:
            out.append((y, y))
    return out


def halves_difference(shot, panel_w):
    """The largest difference between the view's halves (Target | Yours), at
    the same place in each: the halves have one width, the right one ending
    at the window's edge, and the divider (a light grey line) between them.
    The captions at the top are left out, and a pixel or two of rounding in
    where the right half starts is allowed for."""
    y = shot.h * 2 // 3
    divider = [x for x in range(panel_w // 2, shot.w)
               if all(near(shot.at(x, yy), (200, 200, 200), 40) for yy in (y, y + 20))]
    check(divider, "the divider between Target and Yours is on screen")
    mid = divider[0]
    half = shot.w - mid

    def differ(offset):
        worst = 0
        for yy in range(shot.h // 4, shot.h * 3 // 4, 3):
            for dx in range(8, half - 8, 3):
                a, b = shot.at(mid - half + dx, yy), shot.at(mid + offset + dx, yy)
                worst = max(worst, max(abs(a[i] - b[i]) for i in range(3)))
        return worst

    return min(differ(o) for o in (-2, -1, 0, 1, 2))


def scores(log):
    if not os.path.exists(log):
        return []
    with open(log) as f:
        return [tuple(float(v) for v in line.split()) for line in f if line.strip()]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, _, env = e2e.sandbox("lightlab-challenge-e2e-")
    xvfb, display = e2e.start_xvfb()
    env["DISPLAY"] = display
    log = os.path.join(tmp, "scores.log")
    env["LIGHTLAB_CHALLENGE_LOG"] = log
    viewer = None
    try:
        viewer = Viewer(args.lightlab, ["builtin:challenge-shininess"], env, os.path.join(tmp, "viewer.log"))
        first = wait_for(lambda: scores(log), "the first score")[-1]
        time.sleep(0.5)  # the layout settles; the score is measured again at the view's final size
        start = scores(log)[-1]
        check(start[0] < 1.0 and start[3] == 0, f"from the start (α = 32) not matched: {100 * start[0]:.2f} %")
        check(start[1] > 0.0, f"the mean difference is above 0 ({start[1]:.3f})")
        del first

        shot = Shot(viewer, tmp, "start")
        panel_w = shot.w // 3
        hits = shot.find(GRAB, 0, 0, panel_w, shot.h // 2)
        check(hits, "the α slider's grab is on screen in the challenge panel")
        gy = sum(y for _, y in hits) // len(hits)
        check(not shot.find(GREEN, 0, 0, shot.w, shot.h, step=2), "nothing is green before the match")
        differ = halves_difference(shot, panel_w)
        check(differ > 20, f"the halves differ before the match (largest difference {differ})")

        def click(x, y):
            viewer.xdo("mousemove", str(viewer.x + x), str(viewer.y + y))
            # Press and release in separate frames (a click within one frame is lost to ImGui 1.86's polling).
            viewer.xdo("mousedown", "1", pause=0.2)
            viewer.xdo("mouseup", "1", pause=0.3)

        def away():
            viewer.xdo("mousemove", str(viewer.x + viewer.w - 20), str(viewer.y + viewer.h - 20), pause=0.5)

        def type_alpha(text):
            before = len(scores(log))
            viewer.xdo("mousemove", str(viewer.x + 40), str(viewer.y + gy))
            viewer.xdo("keydown", "ctrl")
            viewer.xdo("mousedown", "1", pause=0.2)
            viewer.xdo("mouseup", "1", pause=0.2)
            viewer.xdo("keyup", "ctrl")
            viewer.xdo("key", "ctrl+a")
            viewer.xdo("type", text)
            viewer.xdo("key", "Return", pause=0.5)
            away()
            wait_for(lambda: len(scores(log)) > before, f"a score after typing α = {text}")
            time.sleep(0.3)
            return scores(log)[-1]

        close = type_alpha("70")
        check(close[0] < 1.0 and close[3] == 0,
              f"α = 70: not matched, {100 * close[0]:.2f} % within 3/255, mean {close[1]:.3f}")
        check(close[1] < start[1], f"but closer than the start (mean {close[1]:.3f} < {start[1]:.3f})")

        hit = type_alpha("90")
        check(hit[0] == 1.0 and hit[1] == 0.0 and hit[3] == 1, "α = 90 (the hidden value): 100 %, mean 0, matched")

        shot = Shot(viewer, tmp, "matched")
        green = shot.find(GREEN, 0, 0, shot.w, shot.h, step=1)
        check(len(green) > 30, f"Matched! is shown in green ({len(green)} pixels)")
        check(any(x < panel_w for x, _ in green) and any(x > panel_w for x, _ in green),
              "in the panel and in the caption over Yours")
        diff = halves_difference(shot, panel_w)
        check(diff <= 3, f"the two halves are the same image once matched (largest difference {diff})")
        viewer.close()

        # Reveal, then Set these values, on the light's position.
        os.remove(log)
        viewer = Viewer(args.lightlab, ["builtin:challenge-light-position"], env, os.path.join(tmp, "viewer2.log"))
        wait_for(lambda: scores(log), "the light challenge's first score")
        time.sleep(0.5)
        check(scores(log)[-1][3] == 0, "the light challenge starts unmatched")
        shot = Shot(viewer, tmp, "light")
        bar = rows_of(shot.find(BAR, 0, 0, panel_w, shot.h))
        check(bar, "the score's bar is on screen")
        buttons = bands(rows_of(shot.find(BUTTON, 0, bar[-1] + 1, panel_w, shot.h, tolerance=6)))
        check(buttons, "Reveal is under the score")
        reveal = (buttons[0][0] + buttons[0][1]) // 2
        click(20, reveal)
        away()
        shot = Shot(viewer, tmp, "revealed")
        buttons = bands(rows_of(shot.find(BUTTON, 0, reveal + 8, panel_w, shot.h, tolerance=6)))
        check(buttons, "Reveal shows the hidden values and a Set these values button under them")
        n = len(scores(log))
        click(20, (buttons[-1][0] + buttons[-1][1]) // 2)
        away()
        wait_for(lambda: len(scores(log)) > n, "a score after Set these values")
        time.sleep(0.3)
        last = scores(log)[-1]
        check(last[0] == 1.0 and last[3] == 1, "Set these values: the hidden position, 100 %, matched")
    finally:
        if viewer:
            viewer.close()
        e2e.tear_down(xvfb, tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())
