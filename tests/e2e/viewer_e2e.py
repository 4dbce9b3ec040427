#!/usr/bin/env python3
"""End-to-end test of the viewer window, driven as a user would.

Starts its own Xvfb (on a free display, -displayfd), runs the real
`lightlab` binary on a scene with a known highlight and:

 1. presses F12 (xdotool): the PNG of the 3D view must equal a headless
    `lightlab render` of the same scene at the same size, and its highlight
    must be where the scene puts it (computed here from the contract's
    equation, independently of the C++ code);
 2. presses F12 again: a second, new file; the first is untouched;
 3. drags the light's marker with the mouse, F12: the image changes, the
    highlight moves the way the light moved, the PNG's embedded scene has
    the new light position, and it renders headless to the same pixels;
 4. closes the window, starts the viewer again with no scene and a
    --script that screenshots, raises the shininess and screenshots: the
    first image equals step 3's (the last scene was restored), the second has
    a smaller highlight;
 5. opens the shininess sweep by script, F12: the screenshot carries the α
    labels the view shows (painted under each sphere, the spheres
    themselves equal to a headless render without labels).

Set LIGHTLAB_E2E_KEEP=1 to keep the temporary folder (screenshots) for a look.
Needs Xvfb, xdotool and ImageMagick's convert. Exits 77 (CTest: skipped)
when they are missing.
"""

import argparse
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

TIMEOUT = 15.0


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)
    print("ok: " + message)


# --- the contract's maths, independent of core/ ---------------------------

def sub(a, b): return [a[i] - b[i] for i in range(3)]
def add(a, b): return [a[i] + b[i] for i in range(3)]
def mul(a, s): return [a[i] * s for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def normalize(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


def project(camera, width, height, p):
    """Window pixel (x right, y down) of world point p: lookAt + perspective."""
    eye, target, up = camera["eye"], camera["target"], camera.get("up", [0, 1, 0])
    f = normalize(sub(target, eye))
    s = normalize(cross(f, up))
    u = cross(s, f)
    d = sub(p, eye)
    xe, ye, ze = dot(d, s), dot(d, u), -dot(d, f)
    t = 1.0 / math.tan(math.radians(camera["fovy_deg"]) / 2)
    aspect = width / height
    ndc_x = (t / aspect) * xe / -ze
    ndc_y = t * ye / -ze
    return ((ndc_x + 1) / 2 * width, (1 - ndc_y) / 2 * height)


def expected_highlight(scene, width, height):
    """Where on a unit sphere at the origin the red channel peaks (Phong,
    one point light), projected to the window."""
    cam, light = scene["camera"], scene["lights"][0]
    mat = scene["objects"][0]["material"]
    eye, lp = cam["eye"], light["position"]
    best, best_p = -1.0, None
    # Search the hemisphere facing the eye and the light.
    centre = normalize(add(normalize(eye), normalize(lp)))
    a = normalize(cross(centre, [0.3, 1, 0.1]))
    b = cross(centre, a)
    steps = 240
    for i in range(steps + 1):
        for j in range(steps + 1):
            u = (i / steps - 0.5) * 1.6
            v = (j / steps - 0.5) * 1.6
            n = normalize(add(centre, add(mul(a, u), mul(b, v))))
            p = n
            l = normalize(sub(lp, p))
            vv = normalize(sub(eye, p))
            ndl = dot(n, l)
            if ndl <= 0 or dot(n, vv) <= 0:
                continue
            r = sub(mul(n, 2 * ndl), l)
            spec = max(dot(r, vv), 0.0) ** mat["shininess"]
            red = mat["ka"][0] * light["ambient"][0] + mat["kd"][0] * light["diffuse"][0] * ndl + \
                mat["ks"][0] * light["specular"][0] * spec
            if red > best:
                best, best_p = red, p
    return project(cam, width, height, best_p)


# --- images -----------------------------------------------------------------

def read_rgb(path):
    """(width, height, bytes RGB) through ImageMagick."""
    ident = subprocess.run(["identify", "-format", "%w %h", path], capture_output=True, text=True, check=True)
    w, h = (int(x) for x in ident.stdout.split())
    raw = subprocess.run(["convert", path, "-depth", "8", "rgb:-"], capture_output=True, check=True).stdout
    if len(raw) != w * h * 3:
        fail(f"{path}: decoded {len(raw)} bytes for {w}x{h}")
    return w, h, raw


def png_scene(path):
    """The lightlab:scene iTXt chunk, parsed."""
    data = open(path, "rb").read()
    pos = 8
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"iTXt" and body.startswith(b"lightlab:scene\0"):
            rest = body[len(b"lightlab:scene\0"):]
            compressed, _method = rest[0], rest[1]
            rest = rest[2:]
            rest = rest[rest.index(b"\0") + 1:]  # language
            rest = rest[rest.index(b"\0") + 1:]  # translated keyword
            return json.loads(zlib.decompress(rest) if compressed else rest)
        pos += 12 + length
    fail(f"{path}: no lightlab:scene chunk")


def compare(a, b, columns=None, rows=None):
    """(max channel difference, number of pixels differing by more than 2),
    over columns [x0, x1) and rows [y0, y1) when given, else the whole image."""
    (wa, ha, pa), (wb, hb, pb) = a, b
    if (wa, ha) != (wb, hb):
        fail(f"sizes differ: {wa}x{ha} vs {wb}x{hb}")
    x0, x1 = columns or (0, wa)
    y0, y1 = rows or (0, ha)
    worst, count = 0, 0
    for y in range(y0, y1):
        row = y * wa * 3
        for i in range(row + x0 * 3, row + x1 * 3, 3):
            d = max(abs(pa[i] - pb[i]), abs(pa[i + 1] - pb[i + 1]), abs(pa[i + 2] - pb[i + 2]))
            worst = max(worst, d)
            count += d > 2
    return worst, count


def highlight(image, threshold=250):
    """Centroid and size of the pixels whose red channel is at least
    `threshold` (the object is blue: only the highlight gets red there)."""
    w, h, p = image
    sx = sy = n = 0
    for y in range(h):
        row = y * w * 3
        for x in range(w):
            if p[row + x * 3] >= threshold:
                sx += x + 0.5
                sy += y + 0.5
                n += 1
    return (sx / n, sy / n, n) if n else (None, None, 0)


# --- processes --------------------------------------------------------------

def start_xvfb():
    """An Xvfb on a free display (-displayfd), checked to accept a client
    before it is used; started again (up to three times) when it does not.
    -noreset: by default an X server resets when its last client leaves, and
    a viewer connecting just then (after an xdotool call or the previous
    viewer closed) fails with "Failed to open display"."""
    for attempt in range(3):
        log = tempfile.TemporaryFile()
        read_fd, write_fd = os.pipe()
        proc = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1280x800x24", "-nolisten",
                                 "tcp", "-noreset"], pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=log)
        os.close(write_fd)
        number = b""
        deadline = time.time() + TIMEOUT
        while not number.endswith(b"\n") and time.time() < deadline:
            chunk = os.read(read_fd, 16)
            if not chunk:
                break
            number += chunk
        os.close(read_fd)
        display = ":" + number.decode().strip()
        for _ in range(20):
            if number.strip() and proc.poll() is None and subprocess.run(
                    ["xdotool", "getdisplaygeometry"], env=dict(os.environ, DISPLAY=display),
                    capture_output=True).returncode == 0:
                return proc, display
            time.sleep(0.1)
        proc.kill()
        proc.wait()
        log.seek(0)
        print(f"Xvfb on '{display}' did not accept a client (attempt {attempt + 1}): "
              f"{log.read().decode(errors='replace')[-500:]}", file=sys.stderr)
    fail("Xvfb did not start")


# --- the sandbox every e2e script runs in ------------------------------------

def tools_missing():
    """True (after saying which) when a tool the e2e tests drive is not installed."""
    for tool in ("Xvfb", "xdotool", "convert", "identify"):
        if not shutil.which(tool):
            print(f"skipped: {tool} is not installed (scripts/install-deps.sh)")
            return True
    return False


def sandbox(prefix):
    """A temporary folder with its own HOME (screenshots land in its default
    folder) and config folder: (tmp, shots, env)."""
    tmp = tempfile.mkdtemp(prefix=prefix)
    home = os.path.join(tmp, "home")
    os.makedirs(home)
    env = dict(os.environ, HOME=home, XDG_CONFIG_HOME=os.path.join(tmp, "config"))
    env.pop("WAYLAND_DISPLAY", None)
    return tmp, os.path.join(home, "Pictures", "LightLab"), env


def tear_down(xvfb, tmp):
    """Stops the X server and removes the sandbox (kept with LIGHTLAB_E2E_KEEP=1)."""
    xvfb.terminate()
    try:
        xvfb.wait(timeout=5)
    except subprocess.TimeoutExpired:
        xvfb.kill()
    if os.environ.get("LIGHTLAB_E2E_KEEP"):
        print("kept " + tmp)
    else:
        shutil.rmtree(tmp, ignore_errors=True)


def scripted_viewer(lightlab, folder, settings, script, env, arguments=()):
    """The viewer started on `script` (its text, written to FOLDER/script.txt)
    with a config folder of its own under `folder` (FOLDER/config, its
    viewer.json `settings`), its output to FOLDER/viewer.log: (proc, log path).
    `env` carries the rest (DISPLAY, HOME). Wait for it with finished()."""
    config = os.path.join(folder, "config", "lightlab")
    os.makedirs(config, exist_ok=True)
    with open(os.path.join(config, "viewer.json"), "w") as f:
        json.dump(settings, f)
    script_path = os.path.join(folder, "script.txt")
    with open(script_path, "w") as f:
        f.write(script)
    log_path = os.path.join(folder, "viewer.log")
    with open(log_path, "w") as log:
        proc = subprocess.Popen([lightlab, *arguments, "--script", script_path],
                                env=dict(env, XDG_CONFIG_HOME=os.path.join(folder, "config")),
                                stdout=log, stderr=subprocess.STDOUT)
    return proc, log_path


def finished(name, proc, log_path, timeout=120):
    """Waits for a scripted_viewer run and checks it exited cleanly (its
    log's end printed when not); returns what it printed."""
    code = proc.wait(timeout=timeout)
    said = open(log_path).read()
    if code != 0:
        print(said[-2000:], file=sys.stderr)
    check(code == 0, f"{name}: the viewer exited cleanly (exit status {code})")
    return said


def wait_for(predicate, what, timeout=TIMEOUT):
    deadline = time.time() + timeout
    while time.time() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    fail("timed out waiting for " + what)


class Viewer:
    """The real `lightlab` binary in a window of the test's X server, its
    stdout and stderr in `log`: the window found by its title, its place on
    the screen (x, y, w, h), keys and mouse through xdotool, and Ctrl+Q (then
    a kill) to close it. The e2e scripts beside this one share it."""

    def __init__(self, lightlab, args, env, log):
        self.log = log
        self.env = env
        with open(log, "w") as out:
            self.proc = subprocess.Popen([lightlab, *args], env=env, stdout=out, stderr=subprocess.STDOUT)
        self.wid = wait_for(lambda: subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "LightLab"],
                                                   env=env, capture_output=True, text=True).stdout.split(),
                            "the window")[0]
        geometry = dict(line.split("=") for line in subprocess.run(
            ["xdotool", "getwindowgeometry", "--shell", self.wid], env=env, capture_output=True, text=True,
            check=True).stdout.split())
        self.x, self.y, self.w, self.h = (int(geometry[k]) for k in ("X", "Y", "WIDTH", "HEIGHT"))

    def xdo(self, *command, pause=0.15):
        """One xdotool command, then a pause for the viewer to draw what it did."""
        subprocess.run(["xdotool", *command], env=self.env, check=True)
        time.sleep(pause)

    def key(self, name, pause=0.4):
        self.xdo("key", name, pause=pause)

    def title(self):
        return subprocess.run(["xdotool", "getwindowname", self.wid], env=self.env, capture_output=True,
                              text=True).stdout.strip()

    def output(self):
        """Everything the viewer printed so far."""
        with open(self.log) as f:
            return f.read()

    def lines(self):
        return self.output().splitlines()

    def close(self):
        if self.proc.poll() is None:
            self.key("ctrl+q")
            try:
                self.proc.wait(timeout=TIMEOUT)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


def shot_order(name):
    """lightlab-YYYYMMDD-HHMMSS[-N].png in the order they were taken."""
    parts = name[:-len(".png")].split("-")
    return (parts[1], parts[2], int(parts[3]) if len(parts) > 3 else 1)


def pngs(folder):
    if not os.path.isdir(folder):
        return []
    return sorted((f for f in os.listdir(folder) if f.endswith(".png")), key=shot_order)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if tools_missing():
        return 77
    tmp, shots, env = sandbox("lightlab-e2e-")

    scene = {
        "version": 1,
        "background": [0, 0, 0],
        "camera": {"eye": [0, 0, 7], "target": [0, 0, 0], "fovy_deg": 40, "near": 1, "far": 50},
        "lighting": {"model": "phong", "shading": "fragment"},
        "lights": [{"type": "point", "position": [2.0, 1.5, 1.5], "ambient": [0.1, 0.1, 0.1],
                    "diffuse": [0.9, 0.9, 0.9], "specular": [1, 1, 1]}],
        "objects": [{"mesh": "sphere", "material": {"ka": [0.1, 0.2, 0.6], "kd": [0.1, 0.2, 0.6],
                                                     "ks": [1, 1, 1], "shininess": 40}}],
    }
    scene_path = os.path.join(tmp, "highlight.json")
    with open(scene_path, "w") as f:
        json.dump(scene, f)

    xvfb, display = start_xvfb()
    env["DISPLAY"] = display
    viewer = None
    try:
        viewer = subprocess.Popen([args.lightlab, scene_path], env=env)
        wid = wait_for(lambda: subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "LightLab"], env=env,
                                              capture_output=True, text=True).stdout.split(), "the window")[0]
        geometry = dict(line.split("=") for line in subprocess.run(
            ["xdotool", "getwindowgeometry", "--shell", wid], env=env, capture_output=True, text=True,
            check=True).stdout.split())
        wx, wy, ww, wh = (int(geometry[k]) for k in ("X", "Y", "WIDTH", "HEIGHT"))

        def xdo(*command):
            subprocess.run(["xdotool", *command], env=env, check=True)
            time.sleep(0.15)

        def screenshot(count_before):
            xdo("key", "F12")
            names = wait_for(lambda: len(pngs(shots)) > count_before and pngs(shots), "a screenshot file")
            # The file appears when complete (written under a temporary name, then renamed).
            path = os.path.join(shots, [n for n in names if n not in seen][0])
            seen.add(os.path.basename(path))
            wait_for(lambda: os.path.getsize(path) > 0, "the screenshot's contents")
            return path

        seen = set()
        xdo("mousemove", str(wx + ww - 40), str(wy + wh - 40))  # over the 3D view: keys go here
        time.sleep(0.5)

        # 1. F12: the 3D view equals the headless render and has the highlight where the scene puts it.
        shot1 = screenshot(0)
        img1 = read_rgb(shot1)
        vw, vh = img1[0], img1[1]
        check(0 < vw <= ww and 0 < vh <= wh, f"screenshot of the 3D view is {vw}x{vh} in a {ww}x{wh} window")
        headless1 = os.path.join(tmp, "headless1.png")
        subprocess.run([args.lightlab, "render", scene_path, "-o", headless1, "--width", str(vw), "--height", str(vh),
                        "--light-markers"], env=env, check=True, capture_output=True)
        worst, count = compare(img1, read_rgb(headless1))
        check(count <= vw * vh // 1000 and worst <= 8,
              f"viewer's 3D view equals headless render (max diff {worst}, {count} pixels > 2)")
        ex, ey = expected_highlight(scene, vw, vh)
        hx, hy, hn = highlight(img1)
        check(hn > 0, f"highlight present ({hn} pixels)")
        check(math.hypot(hx - ex, hy - ey) < 4.0,
              f"highlight at ({hx:.1f}, {hy:.1f}), the equation puts it at ({ex:.1f}, {ey:.1f})")
        first_bytes = open(shot1, "rb").read()

        # 2. A second F12 writes a new file and leaves the first alone.
        shot2 = screenshot(1)
        check(shot2 != shot1 and len(pngs(shots)) == 2, f"second F12 wrote a new file ({os.path.basename(shot2)})")
        check(open(shot1, "rb").read() == first_bytes, "first screenshot unchanged")

        # 3. Drag the light's marker 200 px to the left (the view sits right of the panels, under the menu).
        mx, my = project(scene["camera"], vw, vh, scene["lights"][0]["position"])
        check(20 < mx < vw - 20 and 20 < my < vh - 20, f"the light's marker is in the view at ({mx:.0f}, {my:.0f})")
        view_x, view_y = wx + ww - vw, wy + wh - vh
        sx, sy = int(view_x + mx), int(view_y + my)
        xdo("mousemove", str(sx), str(sy))
        xdo("mousedown", "1")
        for step in range(1, 11):
            xdo("mousemove", str(sx - 20 * step), str(sy))
        xdo("mouseup", "1")
        time.sleep(0.3)
        xdo("mousemove", str(wx + ww - 40), str(wy + wh - 40))
        shot3 = screenshot(2)
        img3 = read_rgb(shot3)
        moved = png_scene(shot3)["lights"][0]["position"]
        check(moved[0] < scene["lights"][0]["position"][0] - 0.5,
              f"dragging the marker moved the light from x = {scene['lights'][0]['position'][0]} to {moved[0]:.2f}")
        worst, count = compare(img1, img3)
        check(count > 500, f"moving the light changed the image ({count} pixels)")
        hx3, hy3, _ = highlight(img3)
        check(hx3 is not None and hx3 < hx - 3, f"highlight moved left with the light ({hx:.1f} -> {hx3:.1f})")
        headless3 = os.path.join(tmp, "headless3.png")
        subprocess.run([args.lightlab, "render", shot3, "-o", headless3, "--width", str(vw), "--height", str(vh),
                        "--light-markers"], env=env, check=True, capture_output=True)
        worst, count = compare(img3, read_rgb(headless3))
        check(count <= vw * vh // 1000 and worst <= 8, "the moved scene's screenshot equals its headless render")

        # 4. Close; start again with no scene: the last one comes back. Then raise α by script.
        xdo("key", "ctrl+q")
        check(viewer.wait(timeout=TIMEOUT) == 0, "Ctrl+Q closed the viewer cleanly")
        def scripted_run(name, commands, screenshots, *scene):
            """Runs the viewer (on `scene`, or the last one) with a --script;
            the paths of the `screenshots` new screenshots it wrote."""
            script = os.path.join(tmp, name + ".txt")
            with open(script, "w") as f:
                f.write("\n".join(commands + ["quit"]) + "\n")
            run = subprocess.Popen([args.lightlab, *scene, "--script", script], env=env)
            try:
                code = run.wait(timeout=30)
            except subprocess.TimeoutExpired:
                run.kill()
                run.wait()
                fail(f"the {name} run did not finish within 30 s")
            check(code == 0, f"the {name} run finished")
            new = [n for n in pngs(shots) if n not in seen]
            check(len(new) == screenshots, f"the {name} run wrote {screenshots} screenshot(s) ({new})")
            seen.update(new)
            return [os.path.join(shots, n) for n in new]

        shot4, shot5 = scripted_run("shininess", ["frames 3", "key F12", "set objects[0].material.shininess=400",
                                                  "frames 2", "key F12"], 2)
        img4, img5 = read_rgb(shot4), read_rgb(shot5)
        worst, count = compare(img3, img4)
        check(count <= vw * vh // 1000, f"the last scene was restored on restart ({count} pixels differ)")
        _, _, n4 = highlight(img4)
        _, _, n5 = highlight(img5)
        check(n5 < n4 * 0.7, f"higher shininess, smaller highlight ({n4} -> {n5} pixels)")
        check(png_scene(shot5)["objects"][0]["material"]["shininess"] == 400,
              "the screenshot's scene has the new shininess")

        # 5. The sweep's α labels are in the screenshot, under each sphere, and nowhere on a sphere.
        shot6, = scripted_run("sweep", ["open builtin:shininess-sweep", "frames 3", "key F12"], 1)
        img6 = read_rgb(shot6)
        sw, sh, labelled = img6
        plain = os.path.join(tmp, "sweep-plain.png")
        subprocess.run([args.lightlab, "render", shot6, "-o", plain, "--width", str(sw), "--height", str(sh)],
                       env=env, check=True, capture_output=True)
        _, _, unlabelled = read_rgb(plain)
        sweep = png_scene(shot6)

        def changed(x0, y0, x1, y1):
            n = 0
            for y in range(max(0, int(y0)), min(sh, int(y1))):
                for x in range(max(0, int(x0)), min(sw, int(x1))):
                    i = (y * sw + x) * 3
                    n += labelled[i:i + 3] != unlabelled[i:i + 3]
            return n

        labelled_spheres = 0
        for obj in sweep["objects"]:
            centre = obj["transforms"][0]["translate"]
            cx, cy = project(sweep["camera"], sw, sh, centre)
            _, bottom = project(sweep["camera"], sw, sh, [centre[0], centre[1] - 1.0, centre[2]])
            radius = bottom - cy
            if not (radius < cx < sw - radius):
                continue  # cut off by a narrow view
            check(changed(cx - 0.6 * radius, cy - 0.9 * radius, cx + 0.6 * radius, bottom - 2) == 0,
                  f"the sphere at ({cx:.0f}, {cy:.0f}) is not painted over")
            under = changed(cx - radius, bottom, cx + radius, bottom + 0.5 * radius)
            check(under > 30, f"a label under the sphere at ({cx:.0f}, {cy:.0f}) ({under} pixels)")
            labelled_spheres += 1
        check(labelled_spheres >= 6, f"{labelled_spheres} spheres checked for labels")
    finally:
        if viewer and viewer.poll() is None:
            viewer.kill()
            viewer.wait()
        tear_down(xvfb, tmp)
    print("viewer end-to-end: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
