#!/usr/bin/env python3
"""End-to-end tests of the viewer's model opening and presentation tools,
under Xvfb, with the real `lightlab` binary:

 1. glTF by the drop path (`drop FILE` in a --script calls the window's drop
    callback): the screenshot shows the model, not the sphere before it; its
    scene names the model and carries the model's material; a model scaled
    to 1 cm and one scaled to 500 m both fill a sane part of the view;
 2. a hostile glTF (a buffer URI that leaves the model's folder) dropped
    next: the loader's error is reported and the image stays the model's;
 3. undo / redo of a real slider (xdotool clicks on the α slider, found by
    its orange "metals" band), Ctrl+click resetting it to its default;
 4. presentation mode (F9) changes the layout, leaves the view its width, and survives a restart
    (viewer.json);
 5. shader hot reload with LIGHTLAB_SHADER_DIR on a copy of shaders/:
    an edit changes the image; a syntax error is reported with file and
    line, and the image stays as the last good program drew it.

Exits 77 (CTest: skipped) when Xvfb, xdotool or ImageMagick are missing.
Set LIGHTLAB_E2E_KEEP=1 to keep the temporary folder.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import (TIMEOUT, check, compare, fail, png_scene, pngs, read_rgb,  # noqa: E402
                        start_xvfb, wait_for)

SAMPLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "gltf-samples")


def covered(image, background=(0, 0, 0)):
    """Fraction of pixels that are not the background."""
    w, h, p = image
    n = sum(1 for i in range(0, len(p), 3) if (p[i], p[i + 1], p[i + 2]) != background)
    return n / (w * h)


def mean_rgb(image):
    w, h, p = image
    n = w * h
    return [sum(p[c::3]) / n for c in range(3)]


class Viewer:
    """One run of the viewer; screenshots land in `shots`."""

    def __init__(self, lightlab, env, shots, args, stderr_path):
        self.shots = shots
        self.seen = set(pngs(shots))
        self.stderr_path = stderr_path
        self.stderr = open(stderr_path, "w")
        self.proc = subprocess.Popen([lightlab, *args], env=env, stdout=subprocess.DEVNULL, stderr=self.stderr)

    def next_shot(self, timeout=TIMEOUT):
        def fresh():
            new = [n for n in pngs(self.shots) if n not in self.seen]
            return new[0] if new else None
        name = wait_for(fresh, "a screenshot", timeout)
        self.seen.add(name)
        path = os.path.join(self.shots, name)
        wait_for(lambda: os.path.getsize(path) > 0, "the screenshot's contents")
        return path

    def log(self):
        if not self.stderr.closed:
            self.stderr.flush()
        return open(self.stderr_path).read()

    def finish(self, what):
        code = self.proc.wait(timeout=30)
        self.stderr.close()
        if code != 0:
            print(open(self.stderr_path).read()[-2000:], file=sys.stderr)
        check(code == 0, f"{what} exited cleanly (exit status {code})")

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


def scaled_box(folder, name, scale):
    """Box.gltf under a root node scaled by `scale`."""
    model = json.load(open(os.path.join(SAMPLES, "Box.gltf")))
    model["nodes"].append({"scale": [scale] * 3, "children": list(model["scenes"][0]["nodes"])})
    model["scenes"][0]["nodes"] = [len(model["nodes"]) - 1]
    path = os.path.join(folder, name)
    json.dump(model, open(path, "w"))
    return path


def write_script(tmp, name, lines):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    parser.add_argument("--shaders", required=True, help="the source tree's shaders/ (copied for hot reload)")
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, shots, env = e2e.sandbox("lightlab-tools-e2e-")
    config = env["XDG_CONFIG_HOME"]
    env.pop("LIGHTLAB_SHADER_DIR", None)

    scene = {
        "version": 1,
        "camera": {"eye": [0, 0, 7], "target": [0, 0, 0], "fovy_deg": 40, "near": 1, "far": 50},
        "lights": [{"type": "point", "position": [2.0, 1.5, 1.5], "ambient": [0.1, 0.1, 0.1],
                    "diffuse": [0.9, 0.9, 0.9], "specular": [1, 1, 1]}],
        "objects": [{"mesh": "sphere", "material": {"ka": [0.1, 0.2, 0.6], "kd": [0.1, 0.2, 0.6],
                                                     "ks": [1, 1, 1], "shininess": 40}}],
    }
    scene_path = os.path.join(tmp, "sphere.json")
    json.dump(scene, open(scene_path, "w"))

    models = os.path.join(tmp, "models")
    os.makedirs(models)
    shutil.copy(os.path.join(SAMPLES, "Box.gltf"), models)
    box = os.path.join(models, "Box.gltf")
    tiny = scaled_box(models, "box-1cm.gltf", 0.01)
    huge = scaled_box(models, "box-500m.gltf", 500.0)
    hostile = os.path.join(models, "hostile.gltf")
    with open(os.path.join(tmp, "secret.bin"), "wb") as f:
        f.write(b"\0" * 64)
    json.dump({"asset": {"version": "2.0"}, "buffers": [{"uri": "../secret.bin", "byteLength": 64}]},
              open(hostile, "w"))

    xvfb, display = start_xvfb()
    env["DISPLAY"] = display
    viewers = []

    def run(args, name):
        v = Viewer(args_.lightlab, env, shots, args, os.path.join(tmp, name + ".stderr"))
        viewers.append(v)
        return v

    args_ = args
    try:
        # 1 + 2. Drops: model, hostile file; then the two scaled models.
        script = write_script(tmp, "drops.txt", [
            "frames 3", "key F12",
            f"drop {box}", "frames 3", "key F12",
            f"drop {hostile}", "frames 3", "key F12",
            f"drop {tiny}", "frames 3", "key F12",
            f"drop {huge}", "frames 3", "key F12",
            "quit"])
        v = run([scene_path, "--script", script], "drops")
        sphere_shot, box_shot, hostile_shot, tiny_shot, huge_shot = (v.next_shot() for _ in range(5))
        v.finish("the drop run")
        sphere_img, box_img = read_rgb(sphere_shot), read_rgb(box_shot)
        _, count = compare(sphere_img, box_img)
        check(count > 2000, f"dropping Box.gltf changed the image ({count} pixels)")
        box_scene = png_scene(box_shot)
        mesh = box_scene["objects"][0]["mesh"]
        check(isinstance(mesh, dict) and os.path.basename(mesh.get("gltf", "")) == "Box.gltf",
              f"the screenshot's scene draws the model ({mesh})")
        kd = box_scene["objects"][0]["material"]["kd"]
        check(abs(kd[0] - 0.8) < 0.01 and kd[1] < 0.01 and kd[2] < 0.01,
              f"the object took the model's material (kd {kd}, Box.gltf's base colour is 0.8, 0, 0)")
        r, g, b = mean_rgb(box_img)
        check(r > 3 * max(g, b, 1), f"the image is the red box, not the blue sphere (mean {r:.0f}, {g:.0f}, {b:.0f})")
        log = v.log()
        check("Could not open" in log and "../secret.bin" in log and "leaves the model's folder" in log,
              "the hostile file's loader error was reported")
        _, count = compare(box_img, read_rgb(hostile_shot))
        check(count == 0, f"after the hostile file the image is still the box ({count} pixels differ)")
        for path, what in ((tiny_shot, "1 cm"), (huge_shot, "500 m")):
            frac = covered(read_rgb(path))
            check(0.05 < frac < 0.9, f"the {what} model fills {frac:.0%} of the view, framed without touching near/far")

        # 3. Undo / redo of the α slider with the mouse, Ctrl+click reset.
        v = run([scene_path], "slider")

        def window():
            if v.proc.poll() is not None:  # say why instead of waiting for a window that will not come
                fail(f"the viewer exited with {v.proc.returncode} before its window appeared:\n{v.log()[-2000:]}")
            return subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "LightLab"], env=env,
                                  capture_output=True, text=True).stdout.split()

        try:
            wid = wait_for(window, "the window", timeout=30)[0]
        except SystemExit:
            print(f"viewer running: {v.proc.poll() is None}; its stderr:\n{v.log()[-2000:]}", file=sys.stderr)
            raise
        geometry = dict(line.split("=") for line in subprocess.run(
            ["xdotool", "getwindowgeometry", "--shell", wid], env=env, capture_output=True, text=True,
            check=True).stdout.split())
        wx, wy, ww, wh = (int(geometry[k]) for k in ("X", "Y", "WIDTH", "HEIGHT"))

        def xdo(*command):
            subprocess.run(["xdotool", *command], env=env, check=True)
            time.sleep(0.2)

        def shininess():
            xdo("mousemove", str(wx + ww - 40), str(wy + wh - 40))
            xdo("key", "F12")
            return png_scene(v.next_shot())["objects"][0]["material"]["shininess"]

        time.sleep(0.5)
        window_png = os.path.join(tmp, "window.png")
        subprocess.run(["import", "-window", wid, window_png], env=env, check=True)
        w, h, p = read_rgb(window_png)
        band = [(x, y) for y in range(h // 2) for x in range(w // 2)
                if p[(y * w + x) * 3] > 200 and 140 < p[(y * w + x) * 3 + 1] < 205 and p[(y * w + x) * 3 + 2] < 110]
        check(len(band) > 20, f"found the α slider's metals band ({len(band)} pixels)")
        band_y = min(y for _, y in band)
        band_x0, band_x1 = min(x for x, _ in band), max(x for x, _ in band)
        slider_y = band_y - 4  # the band runs along the frame's lower edge
        # The band spans α 100..500; the slider's far right is α near 10000.
        right_x = band_x1 + (band_x1 - band_x0) * 2
        check(shininess() == 40, "α starts at the scene's 40")
        # A drag over several frames and values: one undo step.
        start_x = (band_x0 + band_x1) // 2
        xdo("mousemove", str(wx + start_x), str(wy + slider_y))
        xdo("mousedown", "1")
        for step in range(1, 6):
            xdo("mousemove", str(wx + start_x + (right_x - start_x) * step // 5), str(wy + slider_y))
        xdo("mouseup", "1")
        dragged = shininess()
        check(dragged > 1000, f"dragging the α slider to the right raised α to {dragged:.0f}")
        xdo("key", "ctrl+z")
        check(shininess() == 40, "Ctrl+Z restored α = 40 (the whole drag is one step)")
        xdo("key", "ctrl+y")
        check(abs(shininess() - dragged) < 1e-3, f"Ctrl+Y redid it (α = {dragged:.0f})")
        xdo("key", "ctrl+z")
        xdo("key", "ctrl+shift+z")
        check(abs(shininess() - dragged) < 1e-3, "Ctrl+Shift+Z redoes too")
        xdo("mousemove", str(wx + (band_x0 + band_x1) // 2), str(wy + slider_y))
        xdo("keydown", "ctrl")
        xdo("click", "1")
        xdo("keyup", "ctrl")
        check(shininess() == 32, "Ctrl+click reset α to its default, 32")
        xdo("key", "ctrl+z")
        check(abs(shininess() - dragged) < 1e-3, "the reset is undone by Ctrl+Z")
        xdo("key", "ctrl+q")
        v.finish("the slider run")

        # 4. Presentation mode: F9 grows the panels; the next start keeps it.
        script = write_script(tmp, "present.txt", ["frames 3", "key F12", "key F9", "frames 5", "key F12", "quit"])
        v = run(["--script", script], "present1")
        normal, presenting = read_rgb(v.next_shot()), read_rgb(v.next_shot())
        v.finish("the presentation run")
        check(presenting[1] < normal[1] - 5,
              f"presentation mode's larger menu bar leaves a lower view ({normal[0]}x{normal[1]} -> "
              f"{presenting[0]}x{presenting[1]})")
        # The larger font must not take the view's width: the sidebar is held
        # to 30 % of the window in presentation mode (it took 47 % of a
        # 1280-pixel window at x1.5 before).
        check(presenting[0] >= 0.95 * normal[0],
              f"presentation mode leaves the view its width ({normal[0]} -> {presenting[0]} pixels)")
        settings = json.load(open(os.path.join(config, "lightlab", "viewer.json")))
        check(settings.get("presentation") is True, "viewer.json remembers presentation mode")
        script = write_script(tmp, "present2.txt", ["frames 5", "key F12", "quit"])
        v = run(["--script", script], "present2")
        again = read_rgb(v.next_shot())
        v.finish("the restart")
        check(again[:2] == presenting[:2], f"after a restart the view is still {again[0]}x{again[1]}")

        # 5. Hot reload from a copy of shaders/.
        shader_dir = os.path.join(tmp, "shaders")
        shutil.copytree(args.shaders, shader_dir)
        frag = os.path.join(shader_dir, "phong.frag")
        original = open(frag).read()
        end = original.rstrip().rfind("}")
        if end < 0:
            fail("phong.frag has no closing brace")
        script = write_script(tmp, "reload.txt", ["frames 3", "key F12", "sleep 3", "key F12", "sleep 3", "key F12",
                                                  "quit"])
        env_reload = dict(env, LIGHTLAB_SHADER_DIR=shader_dir)
        v = Viewer(args.lightlab, env_reload, shots, [scene_path, "--script", script],
                   os.path.join(tmp, "reload.stderr"))
        viewers.append(v)
        before = read_rgb(v.next_shot())
        with open(frag, "w") as f:
            f.write(original[:end] + "  o_Color.rgb = vec3(1.0) - o_Color.rgb;  // hot reload test\n" + original[end:])
        edited = read_rgb(v.next_shot(timeout=10))
        error_line = original[:end].count("\n") + 1
        with open(frag, "w") as f:
            f.write(original[:end] + "  o_Color = ;\n" + original[end:])
        broken = read_rgb(v.next_shot(timeout=10))
        v.finish("the hot reload run")
        _, count = compare(before, edited)
        check(count > (edited[0] * edited[1]) // 20, f"editing phong.frag changed the image ({count} pixels)")
        log = v.log()
        check("Shaders reloaded" in log, "the edit was reloaded")
        check("Shader reload failed" in log, "the syntax error was reported")
        located = re.search(r"phong\.frag:(\d+)", log)
        check(located is not None and int(located.group(1)) == error_line,
              f"the error names phong.frag:{error_line} ({located.group(0) if located else 'no location'})")
        _, count = compare(edited, broken)
        check(count == 0, f"the last good program keeps drawing ({count} pixels differ)")
    finally:
        for v in viewers:
            v.kill()
        e2e.tear_down(xvfb, tmp)
    print("viewer tools end-to-end: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
