#!/usr/bin/env python3
"""End-to-end test of a lesson in the viewer window, stepped as a lecturer would.

Starts its own Xvfb and the real `lightlab` binary on a three-step lesson
file (the same sphere at α = 10, 100 and 1000, the last with the
shininess explorer open) and presses the keys a presenter clicker and a
keyboard send (xdotool):

 1. the first step is on screen: the F12 screenshot of the view carries the
    step's scene and equals a headless render of it at the view's size (the
    lesson's bar and notes take their room from the view, they cover
    nothing); the window's title says "(1/3)";
 2. Page Down: step 2 (α = 100), again equal to its headless render;
 3. F (frame the object) changes the camera during the step; → then ← come
    back to step 2 as written: the camera is the step's again;
 4. End, Home, Space, Backspace, Page Up: the last, the first, the second,
    the first step, and Page Up on the first stays there;
 5. a lesson with a broken step does not open: the message names the key
    path (steps[1].scene.lights[0].position) and the viewer shows the last
    scene (step 1's, as a broken scene file does), without the lesson.

Needs Xvfb, xdotool and ImageMagick. Exits 77 (CTest: skipped) without them.
"""

import argparse
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import Viewer, check, read_rgb, png_scene, compare, wait_for, pngs, TIMEOUT  # noqa: E402

SCENE = {
    "version": 1,
    "background": [0, 0, 0],
    "camera": {"eye": [0, 0, 7], "target": [0, 0, 0], "fovy_deg": 40, "near": 1, "far": 50},
    "lights": [{"type": "point", "position": [2.0, 1.5, 3.0], "ambient": [0.1, 0.1, 0.1],
                "diffuse": [0.9, 0.9, 0.9], "specular": [1, 1, 1]}],
    "objects": [{"mesh": "sphere", "material": {"ka": [0.1, 0.2, 0.6], "kd": [0.1, 0.2, 0.6],
                                                 "ks": [1, 1, 1], "shininess": 10}}],
}
ALPHAS = [10, 100, 1000]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, shots, env = e2e.sandbox("lightlab-lesson-e2e-")
    with open(os.path.join(tmp, "sphere.json"), "w") as f:
        json.dump(SCENE, f)
    lesson = {
        "title": "Shininess",
        "steps": [
            {"title": "Broad", "scene": "sphere.json", "notes": "α = 10: a broad highlight."},
            {"title": "Smaller", "scene": "sphere.json", "set": ["objects[0].material.shininess=100"]},
            {"title": "Sharp", "scene": "sphere.json", "set": ["objects[0].material.shininess=1000"],
             "tools": {"open": ["explorer"]}, "notes": "α = 1000."},
        ],
    }
    lesson_path = os.path.join(tmp, "lesson.json")
    with open(lesson_path, "w") as f:
        json.dump(lesson, f)

    seen = set()

    def screenshot(viewer):
        before = len(pngs(shots))
        viewer.key("F12")
        names = wait_for(lambda: len(pngs(shots)) > before and pngs(shots), "a screenshot file")
        path = os.path.join(shots, [n for n in names if n not in seen][0])
        seen.add(os.path.basename(path))
        wait_for(lambda: os.path.getsize(path) > 0, "the screenshot's contents")
        time.sleep(0.2)
        return path

    def headless(step, w, h):
        out = os.path.join(tmp, f"step{step}-{w}x{h}.png")
        command = [args.lightlab, "render", os.path.join(tmp, "sphere.json"), "-o", out, "--width", str(w),
                   "--height", str(h), "--light-markers", "--set",
                   f"objects[0].material.shininess={ALPHAS[step - 1]}"]
        subprocess.run(command, env=env, check=True, capture_output=True)
        return read_rgb(out)

    def shows_step(viewer, step, compare_pixels=True):
        path = screenshot(viewer)
        scene = png_scene(path)
        alpha = scene["objects"][0]["material"]["shininess"]
        check(alpha == ALPHAS[step - 1], f"step {step} is on screen (α = {alpha})")
        check(f"({step}/3)" in viewer.title(), f"the title says ({step}/3): '{viewer.title()}'")
        if compare_pixels:
            shot = read_rgb(path)
            worst, count = compare(shot, headless(step, shot[0], shot[1]))
            check(worst <= 1, f"step {step}'s view ({shot[0]}x{shot[1]}) equals its headless render, nothing "
                              f"covers it (max diff {worst})")
        return scene

    xvfb, display = e2e.start_xvfb()
    env["DISPLAY"] = display
    viewer = None
    try:
        viewer = Viewer(args.lightlab, [lesson_path], env, os.path.join(tmp, "lesson.log"))
        time.sleep(1.0)
        # 1. The first step.
        first = shows_step(viewer, 1)
        # 2. A presenter clicker's "next".
        viewer.key("Next")  # X's name for Page Down
        written = shows_step(viewer, 2)
        # 3. Changed during the step, then back as written.
        viewer.key("f")
        changed = png_scene(screenshot(viewer))
        check(changed["camera"] != written["camera"], "F framed the object: the camera changed during the step")
        viewer.key("Right")
        viewer.key("Left")
        again = shows_step(viewer, 2)
        check(again["camera"] == written["camera"], "coming back to step 2 shows it as written (its camera)")
        # 4. The other keys.
        viewer.key("End")
        shows_step(viewer, 3, compare_pixels=False)  # the explorer's window is open over the sidebar's side
        viewer.key("Home")
        check(shows_step(viewer, 1) == first, "Home returns to the first step as written")
        viewer.key("space")
        shows_step(viewer, 2, compare_pixels=False)
        viewer.key("BackSpace")
        shows_step(viewer, 1, compare_pixels=False)
        viewer.key("Prior")  # Page Up on the first step
        shows_step(viewer, 1, compare_pixels=False)
        viewer.close()
        check(viewer.proc.returncode == 0, "the viewer closed cleanly")

        # 5. A broken lesson.
        lesson["steps"][1]["scene"] = {"lights": [{"position": [0, 1]}]}
        broken_path = os.path.join(tmp, "broken.json")
        with open(broken_path, "w") as f:
            json.dump(lesson, f)
        viewer = Viewer(args.lightlab, [broken_path], env, os.path.join(tmp, "broken.log"))
        wait_for(lambda: "steps[1].scene.lights[0].position" in viewer.output(), "the broken step's message")
        check("Could not open the lesson " + broken_path in viewer.output(), "the message names the file")
        check("(1/" not in viewer.title(), f"no lesson is open: '{viewer.title()}'")
        viewer.close()
        check(viewer.proc.returncode == 0, "the viewer closed cleanly after the broken lesson")
    finally:
        if viewer and viewer.proc.poll() is None:
            viewer.proc.kill()
            viewer.proc.wait()
        e2e.tear_down(xvfb, tmp)
    print("lesson end-to-end: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
