#!/usr/bin/env python3
"""Frames per second of the viewer while a slider is dragged.

Starts `lightlab` under its own Xvfb with a throwaway HOME (the default
window and panel layout), presses the mouse on the Material panel's α
slider and drags it back and forth with xdotool for a few seconds, faster
than frames can be drawn, so every frame has a new α to show. The viewer
logs each frame it finishes (LIGHTLAB_FRAME_LOG); this reports frames per
second and the frame-time median and 95th percentile over the drag, for
each scene given. A measurement, not a test: it prints figures.

    bench/viewer_frames.py [--lightlab build/app/lightlab] [--seconds 8]
                           [--json OUT] [SCENE ...]   (default: builtin:default
                                                       builtin:shininess-sweep)

The drag must reach the slider: the α of the scene the viewer keeps on exit
must have changed, or the run is reported as failed.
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
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1600x1000x24", "-nolisten",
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


def measure(lightlab, scene, seconds, display, tmp):
    home = tempfile.mkdtemp(dir=tmp)
    config = os.path.join(home, "config")
    log = os.path.join(home, "frames.log")
    env = dict(os.environ, HOME=home, XDG_CONFIG_HOME=config, DISPLAY=display, LIGHTLAB_FRAME_LOG=log)
    last_scene = os.path.join(config, "lightlab", "last-scene.json")
    # α before the drag: the scene the viewer keeps when it quits at once.
    quit_script = os.path.join(home, "quit.txt")
    with open(quit_script, "w") as f:
        f.write("frames 2\nquit\n")
    subprocess.run([lightlab, scene, "--script", quit_script], env=dict(env, LIGHTLAB_FRAME_LOG=""), check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=30)
    with open(last_scene) as f:
        alpha_before = json.load(f)["objects"][0]["material"]["shininess"]
    viewer = subprocess.Popen([lightlab, scene], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wid = wait_for(lambda: subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "LightLab"], env=env,
                                              capture_output=True, text=True).stdout.split(), "the window")[0]
        geometry = dict(line.split("=") for line in subprocess.run(
            ["xdotool", "getwindowgeometry", "--shell", wid], env=env, capture_output=True, text=True,
            check=True).stdout.split())
        time.sleep(1.0)  # first frames, shader compilation
        sx, sy = find_alpha_slider(wid, env, home)
        x, y = int(geometry["X"]) + sx, int(geometry["Y"]) + sy
        steps = []
        moves = int(seconds / 0.004)
        for i in range(moves):
            dx = 2 if (i // 30) % 2 == 0 else -2  # 60 px one way, then back: α 100 … 1000
            steps += ["mousemove_relative", "--", str(dx), "0", "sleep", "0.004"]
        subprocess.run(["xdotool", "mousemove", str(x), str(y), "mousedown", "1"], env=env, check=True)
        start = time.monotonic()
        subprocess.run(["xdotool", *steps], env=env, check=True)
        end = time.monotonic()
        subprocess.run(["xdotool", "mousemove_relative", "40", "0"], env=env, check=True)  # end off the start
        subprocess.run(["xdotool", "mouseup", "1"], env=env, check=True)
        time.sleep(0.3)
        subprocess.run(["xdotool", "key", "ctrl+q"], env=env, check=True)
        viewer.wait(timeout=20)
    finally:
        if viewer.poll() is None:
            viewer.kill()
            viewer.wait()
    with open(log) as f:
        stamps = [float(line) for line in f if line.strip()]
    during = [t for t in stamps if start <= t <= end]
    with open(last_scene) as f:
        alpha = json.load(f)["objects"][0]["material"]["shininess"]
    intervals = [b - a for a, b in zip(during, during[1:])]
    return {
        "scene": scene,
        "drag_seconds": end - start,
        "frames": len(during),
        "fps": len(during) / (end - start),
        "frame_ms_median": 1000 * statistics.median(intervals) if intervals else None,
        "frame_ms_p95": 1000 * sorted(intervals)[int(0.95 * (len(intervals) - 1))] if intervals else None,
        "alpha_before": alpha_before,
        "alpha_after": alpha,
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", default="build/app/lightlab")
    parser.add_argument("--seconds", type=float, default=8.0)
    parser.add_argument("--json")
    parser.add_argument("scenes", nargs="*", default=["builtin:default", "builtin:shininess-sweep"])
    args = parser.parse_args()
    for tool in ("Xvfb", "xdotool", "import", "convert"):
        if not shutil.which(tool):
            print(f"viewer_frames: {tool} is not installed (scripts/install-deps.sh)", file=sys.stderr)
            return 1
    tmp = tempfile.mkdtemp(prefix="lightlab-frames-")
    xvfb, display = start_xvfb(tmp)
    results, failed = [], False
    try:
        for scene in args.scenes:
            r = measure(args.lightlab, scene, args.seconds, display, tmp)
            results.append(r)
    finally:
        xvfb.terminate()
        xvfb.wait()
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{'scene':32} {'fps':>7} {'median ms':>10} {'p95 ms':>8} {'frames':>7}  α before → after")
    for r in results:
        ok = r["alpha_after"] != r["alpha_before"] and r["frames"] > 0
        failed |= not ok
        note = "" if ok else "  (the drag missed the α slider)"
        print(f"{r['scene']:32} {r['fps']:7.1f} {r['frame_ms_median'] or 0:10.1f} {r['frame_ms_p95'] or 0:8.1f} "
              f"{r['frames']:7d}  {r['alpha_before']:.4g} → {r['alpha_after']:.4g}{note}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"viewer_frames_while_dragging": results}, f, indent=2)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
