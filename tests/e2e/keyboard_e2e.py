#!/usr/bin/env python3
"""The desktop viewer with the keyboard alone (issue 23: the desktop is
keyboard-complete too). The real `lightlab` under Xvfb, from a fresh start
on its default scene, driven by key presses only (xdotool key):

 1. F6 gives the keyboard to the panels, the focus ring on the Material
    panel's heading; ↓ six times reaches α's exact field, Enter edits it,
    Ctrl+A, 100, Enter: α is 100;
 2. ↓ four times more reaches the Lighting model's Phong, → and Space choose
    Blinn-Phong;
 3. F6 twice (the menu bar, then the view), ←, ←, ↑ move light 1 left and
    up (WCAG 2.5.7: without dragging its marker);
 4. F12: the screenshot's scene says α 100, Blinn-Phong and the moved light,
    and its pixels are core's CPU reference of that scene (interior pixels
    within 3/255, as tests/gl);
 5. F6 three times reaches the menu bar: → → to Scenes, ↓ opens it, ↓ eight
    times past the built-in scenes to the lesson, Space opens it; Page Down
    twice (a clicker's keys) is step 3 of the window's title.

The path of presses follows the panels' layout: a panel that moves its
controls changes it, and the test says which step did not arrive.
Exits 77 (CTest: skipped) when Xvfb, xdotool or ImageMagick are missing.
"""

import argparse
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import check, fail  # noqa: E402

TOLERANCE = 3  # per channel, out of 255, as tests/gl and the web tests


def reference_agrees(reference_tool, shot, scene_path, tmp):
    """The screenshot against the CPU reference of its scene: interior
    pixels (the reference's mask) within TOLERANCE; returns (worst, compared)."""
    w, h, pixels = e2e.read_rgb(shot)
    prefix = os.path.join(tmp, "reference")
    subprocess.run([reference_tool, scene_path, str(w), str(h), prefix], check=True, capture_output=True)
    rw, rh, ref = e2e.read_rgb(prefix + "-reference.png")
    mw, mh, mask = e2e.read_rgb(prefix + "-mask.png")
    if (rw, rh) != (w, h) or (mw, mh) != (w, h):
        fail(f"the reference is {rw}x{rh}, the screenshot {w}x{h}")
    worst, compared = 0, 0
    for i in range(0, w * h * 3, 3):
        if mask[i] < 128:
            continue
        compared += 1
        worst = max(worst, abs(pixels[i] - ref[i]), abs(pixels[i + 1] - ref[i + 1]), abs(pixels[i + 2] - ref[i + 2]))
    return worst, compared, w * h


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    parser.add_argument("--reference", required=True, help="tests/web's lightlab_cpu_reference_render")
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, shots, env = e2e.sandbox("lightlab-keyboard-e2e-")
    xvfb, display = e2e.start_xvfb()
    env["DISPLAY"] = display
    viewer = None
    try:
        viewer = e2e.Viewer(args.lightlab, [], env, os.path.join(tmp, "viewer.log"))
        time.sleep(1.0)
        seen = set()

        def screenshot(what):
            viewer.key("F12")
            name = e2e.wait_for(lambda: next((n for n in e2e.pngs(shots) if n not in seen), None), what)
            seen.add(name)
            path = os.path.join(shots, name)
            e2e.wait_for(lambda: os.path.getsize(path) > 0, "the screenshot's contents")
            time.sleep(0.3)
            return path, e2e.png_scene(path)

        _, start = screenshot("the first screenshot")
        check(start["objects"][0]["material"]["shininess"] == 32, "a fresh start: α 32")
        start_light = start["lights"][0]["position"]

        # 1. α's exact field.
        viewer.key("F6")
        for _ in range(6):
            viewer.key("Down", pause=0.25)
        viewer.key("Return")
        viewer.key("ctrl+a", pause=0.2)
        viewer.xdo("type", "--delay", "60", "100", pause=0.3)
        viewer.key("Return")
        _, scene = screenshot("the screenshot after α")
        check(scene["objects"][0]["material"]["shininess"] == 100,
              f"F6, ↓×6, Enter, 100, Enter set α to 100 (α is {scene['objects'][0]['material']['shininess']})")

        # 2. Blinn-Phong.
        for _ in range(4):
            viewer.key("Down", pause=0.25)
        viewer.key("Right", pause=0.25)
        viewer.key("space")
        _, scene = screenshot("the screenshot after the model")
        model = scene.get("lighting", {}).get("model")
        check(model == "blinn-phong", f"↓×4, →, Space chose Blinn-Phong (the model is {model})")

        # 3. The view has the keyboard: the arrows move light 1.
        viewer.key("F6")  # the menu bar
        viewer.key("F6")  # the view
        for key in ("Left", "Left", "Up"):
            viewer.key(key, pause=0.25)
        shot, scene = screenshot("the screenshot after the light")
        light = scene["lights"][0]["position"]
        check(light[0] < start_light[0] - 0.1 and light[1] > start_light[1] + 0.1,
              f"←, ←, ↑ moved light 1 left and up: {start_light} -> {light}")
        check(scene["objects"][0]["material"]["shininess"] == 100 and scene["lighting"]["model"] == "blinn-phong",
              "the light's keys left α and the model alone")

        # 4. What is drawn is what the scene says.
        scene_path = os.path.join(tmp, "keyboard-scene.json")
        with open(scene_path, "w") as f:
            json.dump(scene, f)
        worst, compared, pixels = reference_agrees(args.reference, shot, scene_path, tmp)
        check(compared > pixels // 50, f"the sphere covers {compared} compared pixels")
        check(worst <= TOLERANCE, f"the view is the CPU reference of its scene (worst {worst}/255 over {compared} pixels)")

        # 5. The lesson, from the menu bar.
        viewer.key("F6")  # the panels
        viewer.key("F6")  # the menu bar: File
        viewer.key("Right", pause=0.25)
        viewer.key("Right", pause=0.25)  # Scenes
        viewer.key("Down")  # opens it, on its first scene
        for _ in range(8):
            viewer.key("Down", pause=0.25)
        viewer.key("space", pause=1.0)  # Dear ImGui's keyboard activates with Space (Enter edits text)
        e2e.wait_for(lambda: "(1/" in viewer.title(), "the lesson's step 1 in the title")
        viewer.key("Next")
        viewer.key("Next")
        e2e.wait_for(lambda: "(3/" in viewer.title(), "step 3 in the title")
        print(f"ok: Page Down twice stepped the lesson to step 3 ('{viewer.title()}')")
        viewer.close()
        check(viewer.proc.returncode == 0, f"the viewer exited cleanly ({viewer.proc.returncode})")
        return 0
    finally:
        if viewer:
            viewer.close()
        e2e.tear_down(xvfb, tmp)


if __name__ == "__main__":
    sys.exit(main())
