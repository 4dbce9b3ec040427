#!/usr/bin/env python3
"""End-to-end test of a shader exercise in the viewer, worked as a student would.

Starts its own Xvfb and the real `lightlab` binary on
builtin:exercise-phong-specular, and with xdotool clicks into the editor,
selects all and types (the keys a student presses):

 1. the stub is checked as the exercise opens and drawn: in the split view
    (F12, the view only) the left half is the stub's picture (no highlight:
    it differs from a headless `lightlab render` of the same scene) and the
    right half the reference (equal to it);
 2. a wrong function (Blinn-Phong's n.h in place of Phong's r.v): the live
    check draws it (the left half changes), Grade names the first failing
    case, the same case `lightlab grade --json` names for the same code;
 3. a line that does not compile: the error is reported at its line (3) and
    the view keeps the last good version (the same picture as in 2);
 4. the right function: the whole view equals the headless reference, and
    Grade says "All 3 cases pass", as `lightlab grade` does;
 5. the viewer closed and started again on the exercise: the student's
    function was kept (the work file in the settings folder holds it) and is
    drawn at once (the view equals the reference again).

The viewer prints "exercise: ..." lines (what a terminal sees); with
LIGHTLAB_E2E_LOG=1 also where the editor and the Grade button are.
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
from viewer_e2e import Viewer, check, read_rgb, png_scene, wait_for, pngs  # noqa: E402

EXERCISE = "builtin:exercise-phong-specular"
SIGNATURE = "float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {"
WRONG = SIGNATURE + """
  if (dot(n, l) <= 0.0) return 0.0;
  vec3 h = normalize(l + v);
  return pow(max(dot(n, h), 0.0), alpha);
}
"""
BROKEN = SIGNATURE + """
  if (dot(n, l) <= 0.0) return 0.0;
  vec3 r = reflekt(-l, n);
  return pow(max(dot(r, v), 0.0), alpha);
}
"""
RIGHT = SIGNATURE + """
  if (dot(n, l) <= 0.0) return 0.0;
  vec3 r = reflect(-l, n);
  return pow(max(dot(r, v), 0.0), alpha);
}
"""
CHECK_TIMEOUT = 40.0  # a check starts a grading process (EGL, compiles, three cases twice)


def columns(a, b, x0, x1):
    """(max channel difference, pixels differing by more than 2) of columns [x0, x1)."""
    return e2e.compare(a, b, columns=(x0, x1))

def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lightlab", required=True)
    args = parser.parse_args()
    if e2e.tools_missing():
        return 77
    tmp, shots, env = e2e.sandbox("lightlab-exercise-e2e-")
    env["LIGHTLAB_E2E_LOG"] = "1"
    work_file = os.path.join(env["XDG_CONFIG_HOME"], "lightlab", "exercises", "exercise-phong-specular.glsl")
    seen = set()

    def screenshot(viewer):
        before = len(pngs(shots))
        viewer.key("F12")
        names = wait_for(lambda: len(pngs(shots)) > before and pngs(shots), "a screenshot file")
        path = os.path.join(shots, [n for n in names if n not in seen][0])
        seen.add(os.path.basename(path))
        wait_for(lambda: os.path.getsize(path) > 0, "the screenshot's contents")
        time.sleep(0.3)
        return path

    def reference(path):
        """The headless render (the shipped shaders) of the scene a screenshot holds, at its size."""
        shot = read_rgb(path)
        base = os.path.join(tmp, os.path.basename(path))  # not in the screenshot folder, which is watched
        scene_path = base + ".scene.json"
        with open(scene_path, "w") as f:
            json.dump(png_scene(path), f)
        out = base + ".reference.png"
        subprocess.run([args.lightlab, "render", scene_path, "-o", out, "--width", str(shot[0]), "--height",
                        str(shot[1]), "--light-markers"], env=env, check=True, capture_output=True)
        return shot, read_rgb(out)

    def cli_grade(code):
        student = os.path.join(tmp, "student.glsl")
        with open(student, "w") as f:
            f.write(code)
        r = subprocess.run([args.lightlab, "grade", EXERCISE, student, "--json"], env=env, capture_output=True,
                           text=True)
        return json.loads(r.stdout)

    def count(viewer, prefix):
        return sum(1 for line in viewer.lines() if line.startswith(prefix))

    def layout(viewer):
        lines = [line for line in viewer.lines() if line.startswith("exercise: layout ")]
        numbers = [int(n) for n in re.findall(r"-?\d+", lines[-1])]
        return numbers[0:2], numbers[2:4]

    def press(viewer, chord):
        """Down and up in separate frames: ImGui 1.86 reads key states once a
        frame, and a press released before the next frame is lost."""
        viewer.xdo("keydown", chord, pause=0.1)
        viewer.xdo("keyup", chord, pause=0.05)

    def type_function(viewer, code):
        """Click into the editor, select all, type `code`; wait until its check has ended."""
        checks = count(viewer, "exercise: checked")
        (ex, ey), _ = layout(viewer)
        viewer.xdo("mousemove", str(viewer.x + ex), str(viewer.y + ey))
        viewer.xdo("mousedown", "1")
        viewer.xdo("mouseup", "1")
        press(viewer, "ctrl+a")
        for line in code.splitlines():
            # xdotool types "\n" as Linefeed, which no keyboard has: Return is the key.
            viewer.xdo("type", "--delay", "15", line, pause=0.05)
            press(viewer, "Return")
        viewer.xdo("mousemove", str(viewer.x + viewer.w - 20), str(viewer.y + viewer.h - 20))
        # A pause while typing checks what was typed so far: wait for the check of the whole text.
        whole = f"exercise: checked {len(code.encode())} bytes"

        def checked():
            done = [line for line in viewer.lines() if line.startswith("exercise: checked")][checks:]
            return [line for line in done if line.startswith(whole)]
        last = wait_for(checked, "the live check of the typed code", CHECK_TIMEOUT)[-1]
        check(open(work_file).read() == code, "what was typed is in the editor and kept in " + work_file)
        return last

    def grade(viewer):
        grades = count(viewer, "exercise: graded:")
        _, (gx, gy) = layout(viewer)
        viewer.xdo("mousemove", str(viewer.x + gx), str(viewer.y + gy))
        viewer.xdo("mousedown", "1")
        viewer.xdo("mouseup", "1")
        viewer.xdo("mousemove", str(viewer.x + viewer.w - 20), str(viewer.y + viewer.h - 20))
        wait_for(lambda: count(viewer, "exercise: graded:") > grades, "Grade's verdict", CHECK_TIMEOUT)
        return [line for line in viewer.lines() if line.startswith("exercise: graded:")][-1]

    xvfb, display = e2e.start_xvfb()
    env["DISPLAY"] = display
    viewer = None
    try:
        viewer = Viewer(args.lightlab, [EXERCISE], env, os.path.join(tmp, "exercise.log"))
        wait_for(lambda: "exercise: opened exercise-phong-specular" in viewer.output(), "the exercise to open")
        wait_for(lambda: count(viewer, "exercise: checked") >= 1, "the stub's check", CHECK_TIMEOUT)
        check("runs, drawn" in viewer.output(), "the stub compiles and runs: it is drawn")
        wait_for(lambda: count(viewer, "exercise: layout ") >= 1, "the panel's layout")
        time.sleep(0.5)

        # 1. The stub (no specular term) on the left, the reference on the right.
        shot, ref = reference(screenshot(viewer))
        w = shot[0]
        half = w // 2
        worst, n = columns(shot, ref, half + 3, w)
        check(n <= w * shot[1] // 1000, f"the right half is the reference ({n} pixels differ, worst {worst})")
        worst, n = columns(shot, ref, 0, half - 3)
        check(n > 50, f"the left half is the stub's picture, without the highlight ({n} pixels differ)")

        # 2. A wrong function: drawn live, and Grade names the case the grader names.
        result = type_function(viewer, WRONG)
        check("runs, drawn" in result, f"the wrong function compiles and is drawn: '{result}'")
        time.sleep(0.5)
        wrong_path = screenshot(viewer)
        wrong, ref = reference(wrong_path)
        worst, n = columns(wrong, ref, 0, half - 3)
        check(n > 50, f"the left half shows the wrong highlight ({n} pixels differ from the reference)")
        stub_vs_wrong = columns(wrong, shot, 0, half - 3)[1]
        check(stub_vs_wrong > 50, f"and it changed from the stub's ({stub_vs_wrong} pixels)")
        verdict = grade(viewer)
        report = cli_grade(WRONG)
        check(not report["passed"], "lightlab grade fails the wrong function too")
        first = next(i for i, c in enumerate(report["cases"]) if not c["passed"])
        name = report["cases"][first]["name"]
        check(f"case {first + 1}" in verdict.lower() and name in verdict and "pass" not in verdict,
              f"Grade names the first failing case: '{verdict}'")
        check(report["cases"][first]["hint"].lower() in verdict.lower(), "with the case's hint")
        time.sleep(0.5)
        wrong = read_rgb(screenshot(viewer))  # the failing case's scene is shown now

        # 3. Code that does not compile: the error at its line, the last good version stays.
        result = type_function(viewer, BROKEN)
        check("Does not compile" in result, f"the live check says it does not compile: '{result}'")
        report = cli_grade(BROKEN)
        if report["problems"]:
            line = report["problems"][0]["line"]
            check(f"line {line}:" in result, f"at the line the grader gives ({line}): '{result}'")
        else:
            # The grader could place no error in the student's lines: the viewer shows its log.
            check(report["compile_log"].splitlines()[0] in result, f"with the grader's log: '{result}'")
        time.sleep(0.5)
        kept = read_rgb(screenshot(viewer))
        worst, n = columns(kept, wrong, 0, w)
        check(n == 0, f"the view still shows the last good version ({n} pixels changed)")

        # 4. The right function: the view is the reference; every case passes.
        result = type_function(viewer, RIGHT)
        check("runs, drawn" in result, f"the right function is drawn: '{result}'")
        time.sleep(0.5)
        right, ref = reference(screenshot(viewer))
        worst, n = columns(right, ref, 0, w)
        check(n <= w * right[1] // 1000, f"the whole view equals the reference ({n} pixels differ, worst {worst})")
        verdict = grade(viewer)
        report = cli_grade(RIGHT)
        cases = len(report["cases"])
        check(report["passed"], "lightlab grade passes it")
        check(f"All {cases} cases pass" in verdict, f"Grade says so: '{verdict}'")
        viewer.close()
        check(viewer.proc.returncode == 0, "the viewer closed cleanly")

        # 5. Kept across a restart.
        check(open(work_file).read() == RIGHT, "the function is kept in the settings folder")
        viewer = Viewer(args.lightlab, [EXERCISE], env, os.path.join(tmp, "again.log"))
        wait_for(lambda: count(viewer, "exercise: checked") >= 1, "the kept function's check", CHECK_TIMEOUT)
        check("runs, drawn" in viewer.output(), "the kept function is checked and drawn at once")
        time.sleep(0.5)
        again, ref = reference(screenshot(viewer))
        worst, n = columns(again, ref, 0, again[0])
        check(n <= again[0] * again[1] // 1000, f"and the view equals the reference again ({n} pixels differ)")
        viewer.close()
        check(viewer.proc.returncode == 0, "the viewer closed cleanly after the restart")
    finally:
        if viewer and viewer.proc.poll() is None:
            viewer.proc.kill()
            viewer.proc.wait()
        e2e.tear_down(xvfb, tmp)
    print("exercise end-to-end: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
