#!/usr/bin/env python3
"""Translations that do not fit (issue 24), measured, not eyeballed: the
real `lightlab` under Xvfb at 1280x720, in English, Spanish, German,
Simplified Chinese and the pseudo-locale (every message 40 % longer,
accented), at 1x and in presentation mode (x2). In each, the script command
`check-layout` (ui/layout_check) reads what Dear ImGui drew: every control's
rectangle against the part of the screen its window shows, a label inside a
frame of its own width against that width, and each character against the
font's glyphs ('?' is what ImGui draws for a missing one). On screen for
each: the sidebar and menu bar of the default scene; Help > Shortcuts; the
File > Export as WebGL page window with its starter list; and the Teach
windows (the shininess explorer, the vector probe, Show code) over the view.

Every check must find no problem, and must have seen controls (a check of
an empty screen would pass). That the measurement can fail is
tests/viewer/layout_check_test.cpp's: each rule seen to pass and to fail.

Exits 77 (CTest: skipped) without Xvfb, xdotool or ImageMagick. Set
LIGHTLAB_E2E_KEEP=1 to keep the reports (LANG/*.txt).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import check  # noqa: E402

LANGUAGES = ("en", "es", "de", "zh_CN", "pseudo")
# What is on screen at each check, and the script lines that put it there.
SCREENS = (
    ("main", ""),
    ("help", "key F1\nframes 3\n"),
    ("export", "key F1\nframes 2\nkey Ctrl+E\nframes 3\nkey Up\nkey space\nframes 3\n"),
    ("teach", "key Escape\nframes 2\nteach explorer on\nteach probe on\nteach code on\nframes 4\n"),
)
MIN_CONTROLS = 40  # the default scene's sidebar and menu bar alone have more


def script_for(folder):
    lines = ["frames 5"]
    for scale in ("1x", "2x"):
        for name, setup in SCREENS:
            lines.append(setup.rstrip("\n"))
            lines.append(f"check-layout {os.path.join(folder, f'{name}-{scale}.txt')}")
        if scale == "1x":
            # Back to the bare view, then presentation mode (F9) for the same screens.
            lines.append("teach explorer off\nteach probe off\nteach code off\nframes 2\nkey F9\nframes 5")
    lines.append("quit")
    return "\n".join(line for line in lines if line) + "\n"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, _, env = e2e.sandbox("lightlab-translations-layout-e2e-")
    xvfb, display = e2e.start_xvfb()
    runs = []
    try:
        for language in LANGUAGES:
            folder = os.path.join(tmp, language)
            settings = {"window_width": 1280, "window_height": 720, "language": language,
                        "presentation": False, "presentation_scale": 2.0}
            # Two at a time: the machine's cores draw them.
            if len(runs) >= 2:
                runs[-2][1].wait(timeout=120)
            runs.append((language, *e2e.scripted_viewer(args.lightlab, folder, settings, script_for(folder),
                                                        dict(env, DISPLAY=display))))
        failures = []
        for language, proc, log_path in runs:
            said = e2e.finished(language, proc, log_path)
            check("no font has the characters" not in said, f"{language}: a font for every character")
            for scale in ("1x", "2x"):
                for name, _ in SCREENS:
                    report = os.path.join(tmp, language, f"{name}-{scale}.txt")
                    check(os.path.exists(report), f"{language} {name} {scale}: checked")
                    lines = open(report, encoding="utf-8").read().splitlines()
                    controls = int(lines[0].split()[1])
                    check(controls >= MIN_CONTROLS, f"{language} {name} {scale}: {controls} controls measured")
                    failures += [f"{language} {name} {scale}: {p}" for p in lines[1:]]
        for f in failures:
            print("FAIL: " + f, file=sys.stderr)
        check(not failures, f"no text out of its place in {len(LANGUAGES)} languages x {len(SCREENS)} screens "
                            f"x 2 sizes ({len(failures)} problems)")
        return 0
    finally:
        for _, proc, _ in runs:
            if proc.poll() is None:
                proc.kill()
        e2e.tear_down(xvfb, tmp)


if __name__ == "__main__":
    sys.exit(main())
