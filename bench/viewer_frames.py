#!/usr/bin/env python3
"""Frames per second of the viewer while a slider or the camera is dragged.

Starts `lightlab` under its own Xvfb (1920×1080) with a throwaway HOME (the
default 1280×720 window and panel layout) and drags with xdotool, faster
than frames can be drawn, so every frame has something new to show. The
viewer logs each frame it finishes (LIGHTLAB_FRAME_LOG); this reports frames
per second and the frame-time median and 95th percentile over the drag, and
the process start to the first frame, for each row:

  α        the Material panel's α slider pressed and dragged back and forth,
           in the 1280×720 window (each SCENE given), and with --fullscreen
           at 1920×1080 full screen (F11: the projector)
  hover    the mouse moved (no button) over the Material panel, in the
           1280×720 window, with --hover: every frame redraws the panels,
           while the scene, unchanged, need not be drawn again
  orbit    a 1M-triangle glTF (written at run time by --glb-writer, i.e.
           lightlab_load_time_bench --write-glb, the load-time benchmark's
           own model) orbited with the left button in the 1280×720 window
           with the panels hidden (Tab), so the view is the whole window

With --before BINARY every row runs with that binary too, in the same run,
one after the other: the before/after figures of one machine.

    bench/viewer_frames.py [--lightlab build/app/lightlab] [--before OLD]
                           [--seconds 8] [--fullscreen] [--hover] [--glb-writer BENCH]
                           [--json OUT] [SCENE ...]   (default: builtin:default
                                                       builtin:shininess-sweep)

The drag must reach its target: the α (or the camera) of the scene the
viewer keeps on exit must have changed, or the row is reported as failed;
a hover must leave α as it was.
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def find_alpha_slider(wid, env, tmp):
    """Window coordinates on the α slider: it is found by the orange band
    that marks the metals range (α 100–500) along its lower edge."""
    shot = os.path.join(tmp, "window.png")
    subprocess.run(["import", "-window", wid, shot], env=env, check=True)
    size = subprocess.run(["identify", "-format", "%w %h", shot], capture_output=True, text=True, check=True)
    w, h = (int(v) for v in size.stdout.split())
    rgb = subprocess.run(["convert", shot, "-depth", "8", "rgb:-"], capture_output=True, check=True).stdout
    band = [(x, y) for y in range(h // 2) for x in range(w // 2)
            if rgb[(y * w + x) * 3] > 200 and 140 < rgb[(y * w + x) * 3 + 1] < 205 and rgb[(y * w + x) * 3 + 2] < 110]
    if len(band) < 20:
        raise RuntimeError("the α slider's metals band is not on screen")
    xs = [x for x, _ in band]
    return (min(xs) + max(xs)) // 2, min(y for _, y in band) - 4


def start_xvfb(tmp):
    read_fd, write_fd = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1920x1080x24", "-nolisten",
                             "tcp", "-noreset"], pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    with os.fdopen(read_fd) as f:
        display = ":" + f.readline().strip()
    return xvfb, display


def wait_for(predicate, what, timeout=20.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    raise RuntimeError(f"timed out waiting for {what}")


def scene_kept(path):
    with open(path) as f:
        return json.load(f)


def watched(kept, action):
    """What the drag must change: α of the first object, or the camera."""
    return kept["camera"] if action == "orbit" else kept["objects"][0]["material"]["shininess"]


def measure(lightlab, scene, action, fullscreen, seconds, display, tmp):
    home = tempfile.mkdtemp(dir=tmp)
    config = os.path.join(home, "config")
    log = os.path.join(home, "frames.log")
    env = dict(os.environ, HOME=home, XDG_CONFIG_HOME=config, DISPLAY=display, LIGHTLAB_FRAME_LOG=log)
    last_scene = os.path.join(config, "lightlab", "last-scene.json")
    # What the drag changes, before it: the scene the viewer keeps when it quits at once.
    quit_script = os.path.join(home, "quit.txt")
    with open(quit_script, "w") as f:
        f.write("frames 2\nquit\n")
    subprocess.run([lightlab, scene, "--script", quit_script], env=dict(env, LIGHTLAB_FRAME_LOG=""), check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60)
    before = watched(scene_kept(last_scene), action)
    started = time.monotonic()
    viewer = subprocess.Popen([lightlab, scene], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wid = wait_for(lambda: subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "LightLab"], env=env,
                                              capture_output=True, text=True).stdout.split(), "the window")[0]
        first_frame = wait_for(lambda: os.path.exists(log) and open(log).readline().strip(), "the first frame")
        if fullscreen:
            subprocess.run(["xdotool", "key", "--window", wid, "F11"], env=env, check=True)
        if action == "orbit":
            subprocess.run(["xdotool", "key", "--window", wid, "Tab"], env=env, check=True)  # panels off
        time.sleep(5.0 if action == "orbit" else 1.0)  # first frames, shaders; the model's simplified copy
        geometry = dict(line.split("=") for line in subprocess.run(
            ["xdotool", "getwindowgeometry", "--shell", wid], env=env, capture_output=True, text=True,
            check=True).stdout.split())
        size = (int(geometry["WIDTH"]), int(geometry["HEIGHT"]))
        if action in ("alpha", "hover"):
            sx, sy = find_alpha_slider(wid, env, home)
            span, step = 30, 2  # 60 px one way, then back: α 100 … 1000
        else:
            sx, sy = size[0] // 2, size[1] // 2
            span, step = 60, 3  # a quarter turn one way, then back
        x, y = int(geometry["X"]) + sx, int(geometry["Y"]) + sy
        steps = []
        moves = int(seconds / 0.004)
        for i in range(moves):
            dx = step if (i // span) % 2 == 0 else -step
            steps += ["mousemove_relative", "--", str(dx), "0", "sleep", "0.004"]
        press = [] if action == "hover" else ["mousedown", "1"]
        subprocess.run(["xdotool", "mousemove", str(x), str(y), *press], env=env, check=True)
        start = time.monotonic()
        subprocess.run(["xdotool", *steps], env=env, check=True)
        end = time.monotonic()
        if press:
            subprocess.run(["xdotool", "mousemove_relative", "40", "0"], env=env, check=True)  # end off the start
            subprocess.run(["xdotool", "mouseup", "1"], env=env, check=True)
        time.sleep(0.3)
        subprocess.run(["xdotool", "key", "ctrl+q"], env=env, check=True)
        viewer.wait(timeout=30)
    finally:
        if viewer.poll() is None:
            viewer.kill()
            viewer.wait()
    with open(log) as f:
        stamps = [float(line) for line in f if line.strip()]
    during = [t for t in stamps if start <= t <= end]
    after = watched(scene_kept(last_scene), action)
    intervals = [b - a for a, b in zip(during, during[1:])]
    return {
        "scene": scene,
        "action": action,
        "fullscreen": fullscreen,
        "window": f"{size[0]}x{size[1]}",
        "start_to_first_frame_ms": 1000 * (float(first_frame) - started),
        "drag_seconds": end - start,
        "frames": len(during),
        "fps": len(during) / (end - start),
        "frame_ms_median": 1000 * statistics.median(intervals) if intervals else None,
        "frame_ms_p95": 1000 * sorted(intervals)[int(0.95 * (len(intervals) - 1))] if intervals else None,
        "reached": (after == before if action == "hover" else after != before) and len(during) > 0,
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", default="build/app/lightlab")
    parser.add_argument("--before", help="another lightlab binary (e.g. built at an older commit), run in turn")
    parser.add_argument("--seconds", type=float, default=8.0)
    parser.add_argument("--fullscreen", action="store_true", help="also the α rows at 1920x1080 full screen")
    parser.add_argument("--hover", action="store_true", help="also the mouse moved over the panels of each SCENE")
    parser.add_argument("--glb-writer", help="lightlab_load_time_bench: writes the 1M-triangle .glb to orbit")
    parser.add_argument("--json")
    parser.add_argument("scenes", nargs="*", default=["builtin:default", "builtin:shininess-sweep"])
    args = parser.parse_args()
    for tool in ("Xvfb", "xdotool", "import", "convert"):
        if not shutil.which(tool):
            print(f"viewer_frames: {tool} is not installed (scripts/install-deps.sh)", file=sys.stderr)
            return 1
    tmp = tempfile.mkdtemp(prefix="lightlab-frames-")
    rows = [(scene, "alpha", False) for scene in args.scenes]
    if args.fullscreen:
        rows += [(scene, "alpha", True) for scene in args.scenes]
    if args.hover:
        rows += [(scene, "hover", False) for scene in args.scenes]
    if args.glb_writer:
        model = os.path.join(tmp, "sphere-1M.glb")
        subprocess.run([args.glb_writer, "--write-glb", model], check=True)
        rows.append((model, "orbit", False))
    binaries = [("now", args.lightlab)] + ([("before", args.before)] if args.before else [])
    xvfb, display = start_xvfb(tmp)
    results, failed = [], False
    try:
        for scene, action, fullscreen in rows:
            for name, binary in binaries:
                r = measure(binary, scene, action, fullscreen, args.seconds, display, tmp)
                r["binary"] = name
                r["path"] = binary
                results.append(r)
    finally:
        xvfb.terminate()
        xvfb.wait()
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{'row':44} {'binary':7} {'fps':>6} {'median ms':>10} {'p95 ms':>8} {'frames':>7} {'start→1st ms':>13}")
    for r in results:
        failed |= not r["reached"]
        what = {"alpha": "α ", "hover": "hover ", "orbit": "orbit "}[r["action"]] + os.path.basename(r["scene"])
        what += " " + r["window"]
        what += " full screen" if r["fullscreen"] else ""
        note = "" if r["reached"] else "  (the drag missed its target)"
        print(f"{what:44} {r['binary']:7} {r['fps']:6.1f} {r['frame_ms_median'] or 0:10.1f} "
              f"{r['frame_ms_p95'] or 0:8.1f} {r['frames']:7d} {r['start_to_first_frame_ms']:13.0f}{note}")
    if args.json:
        window_alpha = [r for r in results if r["binary"] == "now" and r["action"] == "alpha" and not r["fullscreen"]]
        with open(args.json, "w") as f:
            json.dump({"viewer_frames_while_dragging": window_alpha, "rows": results}, f, indent=2)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
