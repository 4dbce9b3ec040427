#!/usr/bin/env python3
"""End-to-end test of the Teach tools in the viewer window, driven as a user would.

Starts its own Xvfb and the real `lightlab` binary (the helpers come from
viewer_e2e.py beside it) and:

 1. vector probe: opens it by --script, screenshots the view (F12), clicks a
    point of the sphere with xdotool; the viewer's read-out of that pixel
    (printed on stdout) must equal the screenshot's pixel there within 1/255,
    and a second screenshot must show the probe's arrows at the point;
 2. split view: Phong | Blinn-Phong (matched e') by --script; the left half of
    the view must equal a headless Phong render, the right half a headless
    Blinn-Phong render with e'(α); dragging the divider with the mouse moves
    the boundary between them.

Needs Xvfb, xdotool and ImageMagick. Exits 77 (CTest: skipped) without them.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import Viewer, check, fail, read_rgb, wait_for, pngs, TIMEOUT  # noqa: E402


def matched_exponent(e):
    """The contract's e' = ln(1/2) / ln(cos(φ0/2)), φ0 = acos(2^(-1/e)), computed here independently."""
    phi0 = math.acos(2.0 ** (-1.0 / e))
    return math.log(0.5) / math.log(math.cos(phi0 / 2))


def pixel(image, x, y):
    w, _, p = image
    i = (y * w + x) * 3
    return p[i], p[i + 1], p[i + 2]


def compare_columns(a, b, x0, x1, rows=None):
    """(worst channel difference, pixels differing by more than 2) over columns [x0, x1) (of rows [y0, y1))."""
    return e2e.compare(a, b, columns=(x0, x1), rows=rows)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, shots, env = e2e.sandbox("lightlab-teach-e2e-")
    alpha = 40
    scene = {
        "version": 1,
        "background": [0, 0, 0],
        "camera": {"eye": [0, 0, 7], "target": [0, 0, 0], "fovy_deg": 40, "near": 1, "far": 50},
        "lights": [{"type": "point", "position": [2.0, 1.5, 3.0], "ambient": [0.1, 0.1, 0.1],
                    "diffuse": [0.9, 0.9, 0.9], "specular": [1, 1, 1]}],
        "objects": [{"mesh": "sphere", "material": {"ka": [0.1, 0.2, 0.6], "kd": [0.1, 0.2, 0.6],
                                                     "ks": [1, 1, 1], "shininess": alpha}}],
    }
    scene_path = os.path.join(tmp, "sphere.json")
    with open(scene_path, "w") as f:
        json.dump(scene, f)

    seen = set()

    def screenshot(viewer):
        before = len(pngs(shots))
        viewer.xdo("key", "F12")
        names = wait_for(lambda: len(pngs(shots)) > before and pngs(shots), "a screenshot file")
        path = os.path.join(shots, [n for n in names if n not in seen][0])
        seen.add(os.path.basename(path))
        wait_for(lambda: os.path.getsize(path) > 0, "the screenshot's contents")
        return read_rgb(path)

    def headless(name, vw, vh, *sets):
        out = os.path.join(tmp, name)
        command = [args.lightlab, "render", scene_path, "-o", out, "--width", str(vw), "--height", str(vh),
                   "--light-markers"]
        for s in sets:
            command += ["--set", s]
        subprocess.run(command, env=env, check=True, capture_output=True)
        return read_rgb(out)

    xvfb, display = e2e.start_xvfb()
    env["DISPLAY"] = display
    viewer = None
    try:
        # 1. The vector probe.
        script = os.path.join(tmp, "probe.txt")
        with open(script, "w") as f:
            f.write("frames 3\nteach probe on\nframes 3\n")
        viewer = Viewer(args.lightlab, [scene_path, "--script", script], env, os.path.join(tmp, "probe.log"))
        viewer.xdo("mousemove", str(viewer.x + viewer.w - 20), str(viewer.y + viewer.h - 20))
        time.sleep(0.5)
        plain = screenshot(viewer)
        vw, vh = plain[0], plain[1]
        view_x, view_y = viewer.x + viewer.w - vw, viewer.y + viewer.h - vh
        # A point on the left of the sphere, clear of the probe window (top right).
        cx, cy = e2e.project(scene["camera"], vw, vh, [-0.3, 0.35, 0.887])
        click = (int(cx), int(cy))
        check(0 < click[0] < vw and 0 < click[1] < vh, f"the probe point is in the view at {click}")
        viewer.xdo("mousemove", str(view_x + click[0]), str(view_y + click[1]))
        # Press and release in separate frames (a click within one frame is lost to ImGui 1.86's polling).
        viewer.xdo("mousedown", "1")
        time.sleep(0.2)
        viewer.xdo("mouseup", "1")
        line = wait_for(lambda: [l for l in viewer.lines() if l.startswith("probe: ")], "the probe's read-out")[-1]
        words = line.split()
        px, py = int(words[2]), int(words[3])
        rgb = tuple(int(v) for v in words[-3:])
        check(abs(px - click[0]) <= 1 and abs(py - click[1]) <= 1,
              f"the probe is at the clicked pixel ({px}, {py}) vs ({click[0]}, {click[1]})")
        drawn = pixel(plain, px, py)
        check(max(abs(a - b) for a, b in zip(rgb, drawn)) <= 1,
              f"the read-out's RGB {rgb} equals the pixel drawn there {drawn}")
        viewer.xdo("mousemove", str(viewer.x + viewer.w - 20), str(viewer.y + viewer.h - 20))
        time.sleep(0.3)
        arrows = screenshot(viewer)
        worst, count = compare_columns(plain, arrows, max(0, px - 120), min(vw, px + 120))
        check(count > 200, f"the probe's arrows are drawn around the point ({count} pixels changed)")
        yellow = sum(1 for y in range(max(0, py - 120), min(vh, py + 120)) for x in range(max(0, px - 120), min(vw, px + 120))
                     if (lambda p: p[0] > 220 and 190 < p[1] < 245 and p[2] < 90)(pixel(arrows, x, y)))
        check(yellow > 30, f"the normal n is drawn in its legend colour ({yellow} yellow pixels)")
        # The angles θ, φ, ψ are written in the view's bottom-left corner (in
        # the screenshot too); above them, far from the point, nothing changed.
        angles_top = vh - 50
        far = compare_columns(plain, arrows, 0, max(1, px - 200), rows=(0, angles_top))
        check(far[1] == 0, "nothing changed away from the probe")
        corner = compare_columns(plain, arrows, 0, min(vw, 300), rows=(angles_top, vh))
        check(corner[1] > 100, f"the angles are written in the bottom-left corner ({corner[1]} pixels)")
        viewer.close()
        check(viewer.proc.returncode == 0, "the viewer closed cleanly")

        # 2. The split view.
        script = os.path.join(tmp, "split.txt")
        with open(script, "w") as f:
            f.write("frames 3\nteach probe off\nteach split models\nteach divider 0.5\nframes 3\n")
        viewer = Viewer(args.lightlab, [scene_path, "--script", script], env, os.path.join(tmp, "split.log"))
        viewer.xdo("mousemove", str(viewer.x + viewer.w - 20), str(viewer.y + viewer.h - 20))
        time.sleep(0.5)
        split = screenshot(viewer)
        vw, vh = split[0], split[1]
        view_x, view_y = viewer.x + viewer.w - vw, viewer.y + viewer.h - vh
        phong = headless("phong.png", vw, vh)
        blinn = headless("blinn.png", vw, vh, "lighting.model=blinn-phong",
                         f"objects[0].material.shininess={matched_exponent(alpha):.6f}")
        half = round(0.5 * vw)
        # The captions ("Phong α = …", "Blinn-Phong e = …") sit in a band at
        # the top, either side of the divider, in the screenshot as on screen.
        captions = 50
        left_caption = compare_columns(split, phong, 0, half - 1, rows=(0, captions))[1]
        right_caption = compare_columns(split, blinn, half + 1, vw, rows=(0, captions))[1]
        check(left_caption > 100 and right_caption > 100,
              f"both sides are captioned ({left_caption} and {right_caption} pixels of text)")
        worst, count = compare_columns(split, phong, 0, half - 1, rows=(captions, vh))
        check(count <= vw * vh // 1000 and worst <= 8, f"left half is Phong (max diff {worst}, {count} pixels > 2)")
        worst, count = compare_columns(split, blinn, half + 1, vw, rows=(captions, vh))
        check(count <= vw * vh // 1000 and worst <= 8,
              f"right half is Blinn-Phong with e' = {matched_exponent(alpha):.3f} (max diff {worst}, {count} pixels)")
        differs = compare_columns(phong, blinn, 0, vw)[1]
        check(differs > 200, f"Phong and matched Blinn-Phong differ somewhere ({differs} pixels), so the halves tell")

        # Drag the divider from the middle to 75% of the view, past the highlight.
        sx, sy = view_x + half, view_y + vh // 2
        viewer.xdo("mousemove", str(sx), str(sy))
        viewer.xdo("mousedown", "1")
        target = round(0.75 * vw)
        for step in range(1, 11):
            viewer.xdo("mousemove", str(sx + (target - half) * step // 10), str(sy))
        viewer.xdo("mouseup", "1")
        viewer.xdo("mousemove", str(viewer.x + viewer.w - 20), str(viewer.y + viewer.h - 20))
        time.sleep(0.3)
        moved = screenshot(viewer)
        worst, count = compare_columns(moved, blinn, target + 3, vw, rows=(captions, vh))
        check(count <= vw * vh // 1000, f"after dragging the divider to x = {target}, Blinn-Phong starts there "
                                        f"({count} pixels differ)")
        worst, count = compare_columns(moved, phong, 0, target - 3, rows=(captions, vh))
        check(count <= vw * vh // 1000, "and Phong is left of it")
        check(compare_columns(moved, split, 0, vw)[1] > 50, "the dragged divider changed the image")
        viewer.close()
        check(viewer.proc.returncode == 0, "the viewer closed cleanly")
    finally:
        if viewer and viewer.proc.poll() is None:
            viewer.proc.kill()
            viewer.proc.wait()
        e2e.tear_down(xvfb, tmp)
    print("teach tools end-to-end: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
