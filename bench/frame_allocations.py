#!/usr/bin/env python3
"""Heap allocations per frame while the α slider is dragged, by whose code.

Runs bench/viewer_frames.py's α drag on one scene with the viewer under
heaptrack, then sorts every allocation made inside the frame loop
(ViewerApp::update) by the innermost LightLab function on its stack:

  LightLab    the allocation is made by LightLab's code or the C++ library
              it calls: what issue 13 asks to be zero on the hot path
  libraries   made inside Mesa, Xlib or GLFW, called from LightLab (the GL
              driver's and the X connection's own bookkeeping)

Shader compiles (ahead of need, on idle frames) are left out. Each count is
divided by the frames drawn during the drag; the few frames before it add a
little to every figure.

    bench/frame_allocations.py [--lightlab build/app/lightlab] [--seconds 4]
                               [SCENE]   (default builtin:default)

Needs heaptrack (Debian's package; bench/run.sh skips this without it).
A Release binary names its functions too; RelWithDebInfo (scripts/build.sh)
also names the inlined ones, which Release counts under their callers.
"""

import argparse
import collections
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
COMPILES = ("Program::build", "assembleStage", "prepareProgramAhead")


def standard_library(frame):
    """A frame of the C++ standard library (what LightLab's own containers
    and strings call into), as heaptrack names it."""
    name = frame.lstrip()
    for prefix in ("void ", "bool ", "auto "):
        name = name.removeprefix(prefix)
    return name.startswith(("std::", "__gnu_cxx::", "operator new", "__cxa_", "__", "malloc")) or not name


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", default="build/app/lightlab")
    parser.add_argument("--seconds", type=float, default=4.0)
    parser.add_argument("scene", nargs="?", default="builtin:default")
    args = parser.parse_args()
    for tool in ("heaptrack", "heaptrack_print"):
        if not shutil.which(tool):
            print(f"frame_allocations: {tool} is not installed (apt-get install heaptrack)", file=sys.stderr)
            return 1
    tmp = tempfile.mkdtemp(prefix="lightlab-allocations-")
    try:
        record = os.path.join(tmp, "viewer")
        # viewer_frames.py starts the viewer twice: once to read the scene it
        # keeps, once to measure (with a frame log); only the second is traced.
        wrapper = os.path.join(tmp, "lightlab")
        with open(wrapper, "w") as f:
            f.write("#!/bin/sh\n"
                    f'[ -n "$LIGHTLAB_FRAME_LOG" ] && exec heaptrack -o {record} {os.path.abspath(args.lightlab)} "$@"\n'
                    f'exec {os.path.abspath(args.lightlab)} "$@"\n')
        os.chmod(wrapper, 0o755)
        result = os.path.join(tmp, "frames.json")
        subprocess.run([sys.executable, os.path.join(HERE, "viewer_frames.py"), "--lightlab", wrapper, "--seconds",
                        str(args.seconds), "--json", result, args.scene], check=True, stdout=subprocess.DEVNULL)
        with open(result) as f:
            frames = json.load(f)["rows"][0]["frames"]
        stacks = os.path.join(tmp, "stacks.txt")
        traced = [p for p in os.listdir(tmp) if p.startswith("viewer")][0]
        subprocess.run(["heaptrack_print", "-f", os.path.join(tmp, traced), "--flamegraph-cost-type", "allocations",
                        "-F", stacks], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        ours, theirs = collections.Counter(), collections.Counter()
        with open(stacks) as f:
            for line in f:
                stack, count = line.rsplit(" ", 1)
                calls = stack.split(";")
                if not any("ViewerApp::update" in c for c in calls) or any(k in c for c in calls for k in COMPILES):
                    continue
                innermost = max(i for i, c in enumerate(calls) if "lightlab::" in c)
                where = calls[innermost].split("(")[0]
                mine = all(standard_library(c) for c in calls[innermost + 1:])
                (ours if mine else theirs)[where] += int(count)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{args.scene}: {frames} frames while α was dragged")
    print(f"LightLab's own code: {sum(ours.values()) / frames:.2f} allocations a frame")
    for where, count in ours.most_common(8):
        print(f"  {count / frames:8.2f}  {where}")
    print(f"inside libraries (Mesa, Xlib, GLFW) called from LightLab: {sum(theirs.values()) / frames:.1f} a frame")
    for where, count in theirs.most_common(5):
        print(f"  {count / frames:8.2f}  {where}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
