#!/usr/bin/env python3
"""End-to-end test of File ▸ Export animation… in the viewer window.

Starts its own Xvfb and the real `lightlab` binary on a one-sphere scene:

 1. File ▸ Export animation… (clicked with xdotool) opens the window: the
    layout ImGui keeps on close names it, and a screenshot shows it; its
    Export, with the defaults (α from the current 10 to 1000, 60 frames,
    MP4, the view's size), writes lightlab-YYYYMMDD-HHMMSS.mp4 into the
    screenshot folder and nothing else;
 2. a script's `export-animation` (the job the window's Export starts)
    writes a 6-frame 160×120 GIF of an α sweep: ImageMagick's `identify`
    decodes it and counts 6 frames of that size, and the viewer says where;
 3. `cancel-export` right after an MP4 export starts leaves its folder
    empty (no temporary), and the viewer says it was cancelled;
 4. a range outside α's limits is refused before anything starts: the
    message names the key path, and the folder stays empty.

Needs Xvfb, xdotool and ImageMagick. Exits 77 (CTest: skipped) without them.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import check, wait_for, TIMEOUT  # noqa: E402

SCENE = {
    "version": 1,
    "background": [0, 0, 0],
    "camera": {"eye": [0, 0, 7], "target": [0, 0, 0], "fovy_deg": 40, "near": 1, "far": 50},
    "lights": [{"type": "point", "position": [2.0, 1.5, 3.0], "ambient": [0.1, 0.1, 0.1],
                "diffuse": [0.9, 0.9, 0.9], "specular": [1, 1, 1]}],
    "objects": [{"mesh": "sphere", "material": {"ka": [0.1, 0.2, 0.6], "kd": [0.1, 0.2, 0.6],
                                                 "ks": [1, 1, 1], "shininess": 10}}],
}


def run_script(lightlab, scene, script_lines, tmp, name, env):
    """Runs the viewer with a script that ends in quit; returns its output."""
    script = os.path.join(tmp, name + ".txt")
    with open(script, "w") as f:
        f.write("\n".join(["frames 3", *script_lines, "frames 3", "quit"]) + "\n")
    log = os.path.join(tmp, name + ".log")
    with open(log, "w") as out:
        proc = subprocess.Popen([lightlab, scene, "--script", script], env=env, stdout=out,
                                stderr=subprocess.STDOUT)
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            check(False, f"{name}: the viewer ended its script within 60 s")
    with open(log) as f:
        text = f.read()
    check(proc.returncode == 0, f"{name}: the viewer closed cleanly (exit {proc.returncode}):\n{text}")
    return text


def identify(path):
    """Each frame's canvas size (%W %H: a GIF frame stores only the rectangle that changed)."""
    out = subprocess.run(["identify", "-format", "%W %H\n", path], capture_output=True, text=True, check=True)
    return [tuple(int(v) for v in line.split()) for line in out.stdout.split("\n") if line.strip()]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, shots, env = e2e.sandbox("lightlab-export-e2e-")
    scene = os.path.join(tmp, "sphere.json")
    with open(scene, "w") as f:
        json.dump(SCENE, f)
    xvfb, display = e2e.start_xvfb()
    env["DISPLAY"] = display
    viewer = None
    try:
        # 1. The menu item opens the window.
        log = open(os.path.join(tmp, "menu.log"), "w")
        viewer = subprocess.Popen([args.lightlab, scene], env=env, stdout=log, stderr=subprocess.STDOUT)
        wid = wait_for(lambda: subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "LightLab"],
                                              env=env, capture_output=True, text=True).stdout.split(),
                       "the window")[0]
        time.sleep(1.0)
        subprocess.run(["xdotool", "windowmove", wid, "0", "0"], env=env, check=True)
        time.sleep(0.5)
        geometry = subprocess.run(["xdotool", "getwindowgeometry", "--shell", wid], env=env, capture_output=True,
                                  text=True, check=True).stdout
        origin = dict(line.split("=") for line in geometry.split())
        x0, y0 = int(origin["X"]), int(origin["Y"])

        def click(x, y):
            # Press and release in separate frames: a click within one frame is lost to ImGui 1.86's polling.
            subprocess.run(["xdotool", "mousemove", str(x0 + x), str(y0 + y), "mousedown", "1"], env=env, check=True)
            time.sleep(0.15)
            subprocess.run(["xdotool", "mouseup", "1"], env=env, check=True)
            time.sleep(0.5)

        click(18, 9)  # File
        # The File menu's items, one line each from the top: Open, Save, ---, Screenshot, Export animation...
        item_y = int(os.environ.get("LIGHTLAB_E2E_EXPORT_ITEM_Y", "110"))
        click(60, item_y)
        subprocess.run(["xdotool", "mousemove", str(x0 + 700), str(y0 + 500)], env=env, check=True)
        time.sleep(0.5)
        subprocess.run(["import", "-window", "root", os.path.join(tmp, "menu.png")], env=env, check=True)
        # The window opens centred in a fresh layout; Export is its last row.
        bx, by = (int(v) for v in os.environ.get("LIGHTLAB_E2E_EXPORT_BUTTON", "470,500").split(","))
        click(bx, by)
        mp4 = wait_for(lambda: [n for n in (os.listdir(shots) if os.path.isdir(shots) else [])
                                if re.fullmatch(r"lightlab-\d{8}-\d{6}\.mp4", n)], "the dialog's MP4", timeout=60)
        check(os.listdir(shots) == mp4, f"the dialog's export left one file in the screenshot folder: "
                                        f"{os.listdir(shots)}")
        check(os.path.getsize(os.path.join(shots, mp4[0])) > 0, "the dialog's MP4 has contents")
        # Through XTEST, as the other e2e tests quit: with --window, xdotool sends
        # the release to a window the press has just closed, and fails (BadWindow).
        subprocess.run(["xdotool", "key", "ctrl+q"], env=env, check=True)
        viewer.wait(timeout=TIMEOUT)
        log.close()
        ini = os.path.join(env["XDG_CONFIG_HOME"], "lightlab", "imgui.ini")
        with open(ini) as f:
            layout = f.read()
        # The window's title is trLabel's "Export animation###Export animation": ImGui keeps "###Export animation".
        check("[Window][###Export animation]" in layout,
              f"File ▸ Export animation… opened its window (the kept layout names it; see {tmp}/menu.png)")

        # 2. A 6-frame GIF.
        out = os.path.join(tmp, "gif")
        os.makedirs(out)
        gif = os.path.join(out, "sweep.gif")
        text = run_script(args.lightlab, scene,
                          [f"export-animation objects[0].material.shininess=1..1000:log 6 10 {gif} 160x120"],
                          tmp, "gif", env)
        check(os.path.isfile(gif), f"the GIF was written: {gif}\n{text}")
        frames = identify(gif)
        check(len(frames) == 6, f"the GIF decodes to 6 frames, not {len(frames)}")
        check(all(f == (160, 120) for f in frames), f"every frame is 160x120: {frames}")
        check("Animation exported: " + gif in text, "the viewer says where the animation went")
        check(os.listdir(out) == ["sweep.gif"], f"nothing else is left beside it: {os.listdir(out)}")

        # 3. Cancelled: nothing left.
        out = os.path.join(tmp, "cancel")
        os.makedirs(out)
        text = run_script(args.lightlab, scene,
                          [f"export-animation camera 400 30 {os.path.join(out, 'turn.mp4')} 320x240",
                           "cancel-export"], tmp, "cancel", env)
        check("cancelled" in text, f"the viewer says the export was cancelled:\n{text}")
        check(os.listdir(out) == [], f"a cancelled export leaves nothing in its folder: {os.listdir(out)}")

        # 4. A range outside α's limits.
        out = os.path.join(tmp, "bad")
        os.makedirs(out)
        text = run_script(args.lightlab, scene,
                          [f"export-animation objects[0].material.shininess=1..99999 6 10 "
                           f"{os.path.join(out, 'bad.gif')} 160x120"], tmp, "bad", env)
        check("Animation not exported" in text and "objects[0].material.shininess" in text,
              f"the refusal names the key path:\n{text}")
        check(os.listdir(out) == [], f"a refused export writes nothing: {os.listdir(out)}")
    finally:
        if viewer and viewer.poll() is None:
            viewer.kill()
            viewer.wait()
        e2e.tear_down(xvfb, tmp)
    print("animation export end-to-end: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
