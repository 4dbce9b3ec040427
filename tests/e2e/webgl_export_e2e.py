#!/usr/bin/env python3
"""End-to-end test of File ▸ Export as WebGL page… in the viewer window,
driven with the keyboard as a user would (the helpers come from
viewer_e2e.py beside it):

 1. on a scene file with a sphere and a glTF box beside it (models/Box.gltf,
    relative to the scene), F6 F6 to the menu bar, ↓ opens File, ↓×5 to
    Export as WebGL page…, Space: its window opens on Export…, Enter: the
    file dialog offers highlight.html beside the scene with its name field
    focused, Enter writes it; the page is byte for byte what `lightlab
    export-webgl highlight.json -o …` writes, and no temporary file is left
    beside it;
 1b. Ctrl+E, ↑ to "Assignment starter", Space, Enter (the first exercise,
    the built-in exercise-point-light), Enter: highlight-starter.html, byte
    for byte what `lightlab export-webgl highlight.json --starter
    builtin:exercise-point-light` writes (its cases' reference pixels drawn
    by the viewer, the CLI's drawn headless);
 2. Ctrl+E, a folder that does not exist, Enter: nothing is written anywhere
    and the viewer goes on (F12 still takes a screenshot);
 3. the viewer on a model over the page's 65 536 vertices: Ctrl+E, Enter,
    Enter, Replace over a page already there: the page is refused, the old file is
    untouched, and the viewer goes on.

Set LIGHTLAB_E2E_KEEP=1 to keep the temporary folder (the screenshots show
the notices). Needs Xvfb, xdotool and ImageMagick. Exits 77 (CTest:
skipped) without them.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import large_model_e2e  # noqa: E402
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import check, wait_for  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def goes_on(viewer, shots):
    """After a refusal the viewer goes on: F12 takes a screenshot (the kept
    ones show the notice), and Ctrl+Q closes it cleanly."""
    before = set(e2e.pngs(shots))
    viewer.key("F12")
    wait_for(lambda: set(e2e.pngs(shots)) - before, "a screenshot after the refusal")
    print("ok: the viewer went on (F12 took a screenshot)")
    viewer.close()
    check(viewer.proc.returncode == 0, f"the viewer exited cleanly ({viewer.proc.returncode})")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, shots, env = e2e.sandbox("lightlab-webgl-export-e2e-")
    config = os.path.join(tmp, "config", "lightlab")
    os.makedirs(config)
    # Screenshots with the panels: the kept ones show the notices.
    json.dump({"screenshot_with_panels": True}, open(os.path.join(config, "viewer.json"), "w"))
    os.makedirs(os.path.join(tmp, "models"))
    shutil.copy(os.path.join(ROOT, "tests/data/gltf-samples/Box.gltf"), os.path.join(tmp, "models/Box.gltf"))
    scene = {
        "version": 1,
        "background": [0.05, 0.05, 0.1],
        "camera": {"eye": [0, 1, 7], "target": [0, 0, 0], "fovy_deg": 40, "near": 1, "far": 50},
        "lighting": {"model": "blinn-phong", "shading": "fragment"},
        "lights": [{"type": "point", "position": [2.0, 1.5, 1.5], "attenuation": [1, 0.05, 0.01]},
                   {"type": "directional", "direction": [-1, 1, 1]}],
        "objects": [{"mesh": "sphere", "transforms": [{"translate": [-1, 0, 0]}],
                     "material": {"kd": [0.1, 0.2, 0.6], "shininess": 60}},
                    {"mesh": {"gltf": "models/Box.gltf"}, "transforms": [{"translate": [1.2, 0, 0]}]}],
    }
    scene_path = os.path.join(tmp, "highlight.json")
    json.dump(scene, open(scene_path, "w"))
    xvfb, display = e2e.start_xvfb()
    env["DISPLAY"] = display
    viewer = None
    try:
        viewer = e2e.Viewer(args.lightlab, [scene_path], env, os.path.join(tmp, "viewer.log"))
        time.sleep(1.0)

        # 1. From the menus.
        viewer.key("F6")  # the panels
        viewer.key("F6")  # the menu bar: File
        viewer.key("Down")  # opens File
        for _ in range(5):  # Open scene, Save scene, Screenshot, Export animation, Export as WebGL page
            viewer.key("Down", pause=0.25)
        viewer.key("space", pause=0.8)  # Dear ImGui's keyboard activates with Space
        viewer.key("Return", pause=0.8)  # Export… in the window of choices
        viewer.key("Return")  # the name field has the keyboard, holding highlight.html beside the scene
        page = os.path.join(tmp, "highlight.html")
        wait_for(lambda: os.path.exists(page), "highlight.html")
        cli = os.path.join(tmp, "cli", "highlight.html")
        os.makedirs(os.path.dirname(cli))
        subprocess.run([args.lightlab, "export-webgl", scene_path, "-o", cli], env=env, check=True,
                       capture_output=True)
        exported = open(page, "rb").read()
        check(exported == open(cli, "rb").read(),
              f"File > Export as WebGL page wrote the page lightlab export-webgl writes ({len(exported)} bytes)")
        check(b"models/Box.gltf" in exported and tmp.encode() not in exported,
              "the page names the model as the scene file does, and no folder of this machine")
        beside = sorted(n for n in os.listdir(tmp) if n.startswith("highlight"))
        check(beside == ["highlight.html", "highlight.json"], f"nothing else beside the page ({beside})")

        # 1b. The assignment starter, from the same window.
        viewer.key("ctrl+e", pause=0.8)
        viewer.key("Up", pause=0.3)  # from Export… to the check box
        viewer.key("space", pause=0.5)  # Assignment starter: the list of exercises appears
        viewer.key("Return", pause=1.0)  # Export…
        viewer.key("Return")  # highlight-starter.html
        starter = os.path.join(tmp, "highlight-starter.html")
        wait_for(lambda: os.path.exists(starter), "highlight-starter.html")
        cli_starter = os.path.join(tmp, "cli", "highlight-starter.html")
        subprocess.run([args.lightlab, "export-webgl", scene_path, "--starter", "builtin:exercise-point-light", "-o",
                        cli_starter], env=env, check=True, capture_output=True)
        written = open(starter, "rb").read()
        check(written == open(cli_starter, "rb").read(),
              f"the starter is the page export-webgl --starter writes ({len(written)} bytes)")
        check(b"builtin:exercise-point-light" in written and b"TODO" in written,
              "it names the exercise and leaves its function to do")

        # 2. A folder that does not exist.
        viewer.key("ctrl+e", pause=0.8)
        viewer.key("Return", pause=0.8)  # Export…
        viewer.key("ctrl+a", pause=0.2)
        missing = os.path.join(tmp, "no-such-folder", "page.html")
        viewer.xdo("type", "--delay", "20", missing, pause=0.3)
        viewer.key("Return", pause=1.0)
        check(not os.path.exists(os.path.dirname(missing)), "a page for a folder that does not exist: nothing made")
        goes_on(viewer, shots)

        # 3. A model over the page's limit, over a page already there.
        large_model_e2e.SEGMENTS, large_model_e2e.RINGS = 300, 250  # 301 × 251 = 75 551 vertices
        model = os.path.join(tmp, "big-sphere.glb")
        large_model_e2e.write_sphere_glb(model)
        old = os.path.join(tmp, "big-sphere.html")
        open(old, "w").write("the page that was there\n")
        viewer = e2e.Viewer(args.lightlab, [model], env, os.path.join(tmp, "viewer2.log"))
        time.sleep(2.0)
        viewer.key("ctrl+e", pause=0.8)
        viewer.key("Return", pause=0.8)  # Export…
        viewer.key("Return", pause=0.5)  # big-sphere.html beside the model: it exists
        viewer.key("Return", pause=2.0)  # Replace
        check(open(old).read() == "the page that was there\n", "a mesh over the limit: the old page is untouched")
        left = sorted(n for n in os.listdir(tmp) if n.startswith("big-sphere"))
        check(left == ["big-sphere.glb", "big-sphere.html"], f"and nothing else written ({left})")
        goes_on(viewer, shots)
        return 0
    finally:
        if viewer:
            viewer.close()
        e2e.tear_down(xvfb, tmp)


if __name__ == "__main__":
    sys.exit(main())
