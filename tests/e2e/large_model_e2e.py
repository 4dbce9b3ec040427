#!/usr/bin/env python3
"""End-to-end test of large models while the view is dragged (issue 13).

Writes a 240 000-triangle sphere as a .glb (over the 200 k threshold, so the
viewer builds a simplified copy of it in the background), opens it in the
real `lightlab` binary under its own Xvfb (helpers from viewer_e2e.py) and:

 1. presses the left mouse button in the view and holds it still (an orbit
    that has not moved yet): the window shows the copy, and says so in the
    view's top right corner ("simplified while moving: ...");
 2. presses F12 while the button is still held: that screenshot must be the
    full mesh, pixel for pixel the screenshot F12 takes after the button is
    released (same camera, nothing moved);
 3. after the release the note is gone and the window shows the full mesh
    again within half a second.

Needs Xvfb, xdotool and ImageMagick. Exits 77 (CTest: skipped) without them.
"""

import argparse
import math
import os
import struct
import subprocess
import sys
import time
from array import array

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_e2e as e2e  # noqa: E402
from viewer_e2e import Viewer, check, read_rgb, wait_for, pngs  # noqa: E402

SEGMENTS, RINGS = 400, 300  # 240 000 triangles


def write_sphere_glb(path):
    positions, indices = array("f"), array("I")
    for r in range(RINGS + 1):
        theta = math.pi * r / RINGS
        for s in range(SEGMENTS + 1):
            phi = 2 * math.pi * s / SEGMENTS
            positions.extend((math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi)))
    row = SEGMENTS + 1
    for r in range(RINGS):
        for s in range(SEGMENTS):
            a, b = r * row + s, (r + 1) * row + s
            indices.extend((a, b, b + 1, a, b + 1, a + 1))
    # The normal of a unit sphere is its position.
    pos = positions.tobytes()
    idx = indices.tobytes()
    count = len(positions) // 3
    gltf = ('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],'
            '"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"indices":2}]}],'
            f'"buffers":[{{"byteLength":{2 * len(pos) + len(idx)}}}],'
            f'"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{len(pos)}}},'
            f'{{"buffer":0,"byteOffset":{len(pos)},"byteLength":{len(pos)}}},'
            f'{{"buffer":0,"byteOffset":{2 * len(pos)},"byteLength":{len(idx)}}}],'
            f'"accessors":[{{"bufferView":0,"componentType":5126,"count":{count},"type":"VEC3",'
            '"min":[-1,-1,-1],"max":[1,1,1]},'
            f'{{"bufferView":1,"componentType":5126,"count":{count},"type":"VEC3"}},'
            f'{{"bufferView":2,"componentType":5125,"count":{len(indices)},"type":"SCALAR"}}]}}').encode()
    gltf += b" " * (-len(gltf) % 4)
    body = pos + pos + idx
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(gltf) + 8 + len(body)))
        f.write(struct.pack("<II", len(gltf), 0x4E4F534A) + gltf)
        f.write(struct.pack("<II", len(body), 0x004E4942) + body)


def differing(a, b, x0, y0, x1, y1):
    """Pixels of the rectangle that differ by more than 2 in some channel."""
    return e2e.compare(a, b, columns=(x0, x1), rows=(y0, y1))[1]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, shots, env = e2e.sandbox("lightlab-large-model-e2e-")
    model = os.path.join(tmp, "sphere-240k.glb")
    write_sphere_glb(model)

    def window(viewer, name):
        path = os.path.join(tmp, name)
        subprocess.run(["import", "-window", viewer.wid, path], env=env, check=True)
        return read_rgb(path)

    def screenshot(viewer):
        before = set(pngs(shots)) if os.path.isdir(shots) else set()
        viewer.xdo("key", "F12")
        name = wait_for(lambda: os.path.isdir(shots) and [n for n in pngs(shots) if n not in before],
                        "a screenshot file")[0]
        path = os.path.join(shots, name)
        wait_for(lambda: os.path.getsize(path) > 0, "the screenshot's contents")
        time.sleep(0.3)
        return read_rgb(path)

    xvfb, display = e2e.start_xvfb()
    env["DISPLAY"] = display
    viewer = None
    try:
        viewer = Viewer(args.lightlab, [model], env, os.path.join(tmp, "viewer.log"))
        wait_for(lambda: "Opened the model" in viewer.output(), "the model to open")
        time.sleep(3.0)  # the copy is built in the background (about a second here)
        at_rest = window(viewer, "rest.png")
        w, h = at_rest[0], at_rest[1]
        # The view is right of the sidebar; its middle is on the sphere.
        cx, cy = viewer.x + w * 2 // 3, viewer.y + h // 2
        viewer.xdo("mousemove", str(cx), str(cy))
        viewer.xdo("mousedown", "1", pause=0.6)
        held = window(viewer, "held.png")
        corner = differing(held, at_rest, w - 480, 25, w, 60)
        check(corner > 100, f"while the button is held the view says it draws a simplified copy ({corner} pixels)")
        drag_shot = screenshot(viewer)
        viewer.xdo("mouseup", "1", pause=0.5)
        released = window(viewer, "released.png")
        check(differing(released, at_rest, w - 480, 25, w, 60) == 0,
              "within half a second of the release the note is gone")
        rest_shot = screenshot(viewer)
        worst, count = e2e.compare(drag_shot, rest_shot)
        check(worst == 0, f"the screenshot taken while dragging is the full mesh, as at rest "
                          f"(max difference {worst}, {count} pixels)")
        copy_vs_full = differing(held, released, w // 3, 70, w, h)
        print(f"note: the copy and the full mesh differ in {copy_vs_full} pixels of the window")
        viewer.close()
        check(viewer.proc.returncode == 0, "the viewer closed cleanly")
    finally:
        if viewer and viewer.proc.poll() is None:
            viewer.proc.kill()
            viewer.proc.wait()
        e2e.tear_down(xvfb, tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())
