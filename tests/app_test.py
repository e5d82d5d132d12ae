#!/usr/bin/env python3
"""rasterstep, the window app, as a user runs it: under Xvfb, screenshots checked by region.

Usage: app_test.py APP SOURCE_DIR

The panels tile the window by app/gui/layout.cpp's proportions; at 1280 x 800 the stage
view is the middle column's top (x 22%..64%, y 0..62%), the final image the right column's
top-left (x 64%..82%, y 0..213 px), the scene panel the left column's top. Each check names
what a user would see: the stage's big pixels filling in as the timeline advances, its grid,
the final image, and a bad scene's error line.
"""
import json
import os
import subprocess
import sys
import tempfile

app, src = sys.argv[1], sys.argv[2]
sanitized = "--sanitized" in sys.argv[3:]  # the sanitizer build: the long sweeps once, not four times
work = tempfile.mkdtemp()
failures = []
checks = 0
W, H = 1280, 800


def expect(name, condition, detail=""):
    global checks
    checks += 1
    if not condition:
        failures.append(f"{name} {detail}")
        print(f"FAIL {name} {detail}")


def run(*args, expect_exit=0):
    """Runs the app under its own Xvfb screen; returns (exit code, stdout, stderr)."""
    cmd = ["xvfb-run", "-a", "-s", f"-screen 0 {W}x{H}x24", app, *args]
    env = dict(os.environ, RASTERSTEP_NO_PROGRESS="1")  # never the tester's own progress file
    return retried(cmd, env, 300)


def retried(cmd, env, timeout):
    """Runs cmd; once more if LeakSanitizer's own tracer crashed at exit ("Tracer caught signal",
    seen now and then under the sanitizer build on a loaded machine: not a leak report, which
    says "detected memory leaks" and is never retried)."""
    for attempt in range(2):
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
        if "Tracer caught signal" not in p.stderr:
            break
    return p.returncode, p.stdout, p.stderr


def pixels(png):
    """The PNG as (width, height, bytes RGB), by imagemagick."""
    if not os.path.exists(png):
        return 1, 1, bytes(3)  # checks on it then fail by name, not with a traceback
    size = subprocess.run(["identify", "-format", "%w %h", png], capture_output=True, text=True).stdout.split()
    raw = subprocess.run(["convert", png, "-depth", "8", "rgb:-"], capture_output=True).stdout
    return int(size[0]), int(size[1]), raw


def region(image, x0, y0, x1, y1):
    """Fractions of the region's pixels that are saturated colors, neutral grays and red."""
    w, h, raw = image
    saturated = gray = red = orange = green = 0
    total = 1e-9
    for y in range(int(y0), min(int(y1), h)):
        row = raw[(y * w) * 3:(y * w + w) * 3]
        for x in range(int(x0), min(int(x1), w)):
            r, g, b = row[x * 3], row[x * 3 + 1], row[x * 3 + 2]
            total += 1
            if max(r, g, b) - min(r, g, b) > 150:
                saturated += 1
            if max(r, g, b) - min(r, g, b) < 10 and 25 < r < 150:
                gray += 1
            if r > 200 and g < 150 and b < 150:
                red += 1
            if r > 235 and 130 < g < 170 and b < 30:
                orange += 1
            if g > 100 and g - r > 60 and g - b > 60:
                green += 1
    return {"saturated": saturated / total, "gray": gray / total, "red": red / total, "orange": orange / total,
            "green": green / total}


def pixels_differ(a, b, box):
    """Whether two screenshots differ anywhere inside box."""
    w, _, ra = a
    _, _, rb = b
    x0, y0, x1, y1 = (int(v) for v in box)
    return any(ra[(y * w + x0) * 3:(y * w + x1) * 3] != rb[(y * w + x0) * 3:(y * w + x1) * 3] for y in range(y0, y1))


STAGE = (0.24 * W, 0.10 * H, 0.62 * W, 0.58 * H)
FINAL = (0.65 * W, 60, 0.81 * W, 200)
SCENE_PANEL = (0, 0, 0.22 * W, 0.20 * H)
quad = os.path.join(src, "assets/scenes/tiler-quad.json")

# Before the first step: the stage is its cleared (black) frame under the grid; the final
# image is whole.
shot = os.path.join(work, "start.png")
code, out, err = run("--scene", quad, "--screenshot", shot, "--frames", "3", "--play-to", "-1")
expect("start-exit", code == 0, err)
expect("start-says-step", "step -1 of" in out, out)
last = int(out.split(" of ")[1].split(",")[0]) if " of " in out else 0
expect("start-has-steps", last > 500, out)  # 64 x 48: a vertex stage, 2 triangles, ~900 pixels
image = pixels(shot)
expect("start-size", image[:2] == (W, H), str(image[:2]))
stage, final = region(image, *STAGE), region(image, *FINAL)
expect("start-stage-empty", stage["saturated"] < 0.002, str(stage))
expect("start-stage-grid", 0.05 < stage["gray"] < 0.6, str(stage))  # the pixel grid over black
expect("start-final-present", final["saturated"] > 0.2, str(final))

# At the end of the timeline: the stage is filled like the final image.
shot = os.path.join(work, "end.png")
code, out, err = run("--scene", quad, "--screenshot", shot, "--frames", "3", "--play-to", str(last))
expect("end-exit", code == 0, err)
expect("end-says-step", f"step {last} of {last}" in out, out)
stage_end = region(pixels(shot), *STAGE)
expect("end-stage-filled", stage_end["saturated"] > 0.15, str(stage_end))

# Half way: part of the quad, so fewer colored big pixels than at the end.
shot = os.path.join(work, "middle.png")
code, out, err = run("--scene", quad, "--screenshot", shot, "--frames", "3", "--play-to", str(last // 2))
expect("middle-says-step", f"step {last // 2} of {last}" in out, out)
stage_mid = region(pixels(shot), *STAGE)
expect("middle-stage-partly-filled", 0.02 < stage_mid["saturated"] < stage_end["saturated"] - 0.02,
       f"{stage_mid} vs end {stage_end}")

# A lesson opens paused at step 0 (a lecturer's first frame), and says so.
shot = os.path.join(work, "opens.png")
code, out, err = run("--scene", quad, "--screenshot", shot, "--frames", "20")
expect("opens-paused-at-step-0", "step 0 of" in out, out)

# With --play: after 30 frames at 60 steps a frame, the timeline has moved.
shot = os.path.join(work, "play.png")
code, out, err = run("--scene", quad, "--screenshot", shot, "--frames", "30", "--rate", "3600", "--play")
step = int(out.split("step ")[1].split(" ")[0]) if "step " in out else -1
expect("play-advances", step > 100, out)

# The app as a user runs it (no --screenshot): two screenshots of the X screen 1.5 s
# apart (imagemagick's import) show the stage filling in between them.
first, second = os.path.join(work, "live1.png"), os.path.join(work, "live2.png")
script = (f'"{app}" --scene "{quad}" --rate 150 --play & pid=$!; sleep 2.5; import -window root "{first}"; '
          f'sleep 1.5; import -window root "{second}"; kill $pid; wait $pid')
subprocess.run(["xvfb-run", "-a", "-s", f"-screen 0 {W}x{H}x24", "bash", "-c", script], capture_output=True,
               timeout=120)
live1, live2 = region(pixels(first), *STAGE), region(pixels(second), *STAGE)
expect("live-animates", live2["saturated"] > live1["saturated"] + 0.02 and live1["saturated"] > 0.01,
       f"{live1} then {live2}")

# Keys, as a user presses them (xdotool): End fills the stage, Home empties it again; the
# notes' F key ten times moves the eye 2 units back, so the sphere in the final image
# shrinks; M switches Gouraud to flat, so the final image changes.
def keys_session(scene, steps):
    """Runs the app paused at -1, then for each (xdotool arguments, name) acts and screenshots."""
    # (Under the sanitizers each key's re-render is several times slower: a longer wait.)
    settle = 2.5 if sanitized else 0.7
    script = f'"{app}" --scene "{scene}" --play-to -1 & pid=$!; sleep {3 if sanitized else 2}; xdotool mousemove 640 300; sleep 0.3; '
    for keys, name in steps:
        # A run of keys (the F key ten times) re-renders once per key: wait for them all.
        presses = max(1, len(keys.split()) - 1) if keys.startswith("key ") else 1
        wait = settle * max(1.0, presses / (1 if sanitized else 4))
        script += f'xdotool {keys}; sleep {wait}; import -window root "{os.path.join(work, name)}"; '
    script += "kill $pid; wait $pid"
    subprocess.run(["xvfb-run", "-a", "-s", f"-screen 0 {W}x{H}x24", "bash", "-c", script], capture_output=True,
                   timeout=120)
    return [pixels(os.path.join(work, name)) for _, name in steps]


end, home = keys_session(quad, [("key End", "key-end.png"), ("key Home", "key-home.png")])
expect("key-end-fills-stage", region(end, *STAGE)["saturated"] > 0.15, str(region(end, *STAGE)))
expect("key-home-empties-stage", region(home, *STAGE)["saturated"] < 0.002, str(region(home, *STAGE)))
sphere = os.path.join(src, "assets/scenes/lit-sphere.json")
before, after, flat, clicked = keys_session(sphere, [
    ("key Right", "key-0.png"), ("key " + " ".join(["F"] * 10), "key-f.png"), ("key m", "key-m.png"),
    (f"mousemove {int(0.66 * W)} 80 click 1", "click.png")])
red_before, red_after = region(before, *FINAL)["saturated"], region(after, *FINAL)["saturated"]
expect("key-f-moves-camera-back", 0.3 * red_before < red_after < 0.8 * red_before, f"{red_before} -> {red_after}")
expect("key-m-switches-shading", region(flat, *FINAL) != region(after, *FINAL), str(region(flat, *FINAL)))

# A click on the final image picks another pixel: the inspector's text changes.
INSPECTOR = (0.65 * W, 0.72 * H, 0.99 * W, 0.99 * H)
expect("click-picks-pixel", pixels_differ(clicked, flat, INSPECTOR), "the inspector did not change")

# Topic 2's shared edge: in the textbook convention the 24 centers on the diagonal are
# filled twice, and the stage marks them (orange); in OpenGL's, none is.
marks = {}
for convention in ["textbook", "opengl"]:
    scene = json.load(open(os.path.join(src, "assets/scenes/shared-edge.json")))
    scene["convention"] = convention
    path = os.path.join(work, f"shared-{convention}.json")
    json.dump(scene, open(path, "w"))
    shot = os.path.join(work, f"shared-{convention}.png")
    run("--scene", path, "--screenshot", shot, "--frames", "3", "--play-to", "100000")
    marks[convention] = region(pixels(shot), *STAGE)["orange"]
expect("double-fills-marked", marks["textbook"] > 0.001 and marks["opengl"] == 0, str(marks))

# A 3D scene: the camera view and the OpenGL view draw too (no crash, image not blank).
shot = os.path.join(work, "teapot.png")
code, out, err = run("--scene", os.path.join(src, "assets/scenes/teapot.json"), "--screenshot", shot,
                     "--frames", "3", "--play-to", "5000")
expect("teapot-exit", code == 0, err)
teapot_final = region(pixels(shot), *FINAL)
expect("teapot-final-present", teapot_final["gray"] + teapot_final["saturated"] < 0.99, str(teapot_final))

# A lecture hall's font: at font scale 2 the layout changes to two columns (the lesson on
# the right, layout.cpp), and the stage there is filled at the end.
STAGE_NARROW = (0.55 * W, 0.2 * H, 0.83 * W, 0.52 * H)
STAGE_PRESENTING = (0.1 * W, 0.3 * H, 0.45 * W, 0.7 * H)
shot = os.path.join(work, "font2.png")
code, out, err = run("--scene", quad, "--font-scale", "2", "--screenshot", shot, "--frames", "4", "--play-to", "100000")
image = pixels(shot)
expect("font2-lesson-on-the-right", region(image, *STAGE_NARROW)["saturated"] > 0.15, str(region(image, *STAGE_NARROW)))
expect("font2-not-three-columns", region(image, *STAGE_PRESENTING)["saturated"] < 0.02, str(region(image, *STAGE_PRESENTING)))
# Presentation mode (F5, or --present): the stage view fills the left half.
shot = os.path.join(work, "present.png")
code, out, err = run("--scene", quad, "--font-scale", "2", "--present", "--screenshot", shot, "--frames", "4",
                     "--play-to", "100000")
image = pixels(shot)
expect("present-stage-large", region(image, *STAGE_PRESENTING)["saturated"] > 0.15, str(region(image, *STAGE_PRESENTING)))
# And the key itself, pressed as a user does: F5 in, F5 out.
presenting, back = keys_session(quad, [("key End key F5", "key-f5.png"), ("key F5", "key-f5-back.png")])
LEFT_COLUMN = (0.1 * W, 0.3 * H, 0.2 * W, 0.5 * H)  # the scene panel's text in three columns; the stage when presenting
expect("key-f5-presents", region(presenting, *LEFT_COLUMN)["saturated"] > 0.1, str(region(presenting, *LEFT_COLUMN)))
expect("key-f5-again-restores", region(back, *STAGE)["saturated"] > 0.1 and
       region(back, *LEFT_COLUMN)["saturated"] < 0.05, f"{region(back, *STAGE)} {region(back, *LEFT_COLUMN)}")

# A textured scene: the texture view comes up in its tab (the right column's middle) with
# the current polygon's texture, and the stage is textured too.
TEXTURE_VIEW = (0.65 * W, 0.33 * H, 0.99 * W, 0.66 * H)
shot = os.path.join(work, "textured.png")
code, out, err = run("--scene", os.path.join(src, "assets/scenes/textured-cube.json"), "--screenshot", shot,
                     "--frames", "4", "--play-to", "100000")
expect("textured-exit", code == 0, err)
view = region(pixels(shot), *TEXTURE_VIEW)
expect("texture-view-shows-texture", view["green"] > 0.1, str(view))  # the last face's green checks

# The chart: a quick measurement drawn as series of colored points and lines in its tab,
# and point 0 (flat shading, 8 segments) opened as a click would: the final image is that
# sphere and the OpenGL view its error against the exact reference, red and yellow.
shot = os.path.join(work, "chart.png")
code, out, err = run("--chart", "--chart-pick", "0", "--screenshot", shot, "--frames", "5")
expect("chart-exit", code == 0, err)
expect("chart-opened-the-point", "measured: flat, 8 segments" in out, out)
image = pixels(shot)
chart = region(image, 0.65 * W, 0.40 * H, 0.99 * W, 0.60 * H)
# (the series' colored points and lines; where they fall moves with the times measured)
expect("chart-has-series", chart["saturated"] + chart["red"] + chart["green"] > 0.003, str(chart))
error_map = region(image, 0.83 * W, 100, 0.99 * W, 210)
expect("chart-error-map", error_map["saturated"] > 0.05 and error_map["red"] > 0.005, str(error_map))

# Every lesson opens at its first step: the lesson panel (the left column's top) carries its
# text, and the stage view is not blank. A bad lesson id is one line and exit 1.
def bright(image, x0, y0, x1, y1):
    """The fraction of the region's pixels that are light text (every channel above 170)."""
    w, h, raw = image
    n = total = 0
    for y in range(int(y0), min(int(y1), h)):
        for x in range(int(x0), min(int(x1), w)):
            i = (y * w + x) * 3
            total += 1
            n += min(raw[i], raw[i + 1], raw[i + 2]) > 170
    return n / max(total, 1)


def amber(image):
    """How many pixels are the lessons' highlight amber, RGB (255, 170, 0), which nothing else draws."""
    w, h, raw = image
    return sum(1 for i in range(0, w * h * 3, 3) if raw[i] == 255 and raw[i + 1] == 170 and raw[i + 2] == 0)


def busy(image, x0, y0, x1, y1):
    """How many distinct colors the region holds (a blank view holds one or two)."""
    w, h, raw = image
    colors = set()
    for y in range(int(y0), min(int(y1), h), 2):
        for x in range(int(x0), min(int(x1), w), 2):
            i = (y * w + x) * 3
            colors.add(raw[i:i + 3])
    return len(colors)


# Each lesson's first step, and its last: the lesson band (where the app's layout report
# says it is) has text, the step's highlights are drawn (amber), and at the last step the
# step's own panel, in front, shows a picture that is not blank. A scene opened without a
# lesson draws no amber at all.
LESSON_PANEL = (0, 0.06 * H, 0.22 * W, 0.55 * H)  # (the lesson list's place, with no lesson open)
PICTURES = {"stage", "final", "opengl", "camera", "light", "texture", "chart", "shading"}
steps_of = {}
highlights_of = {}  # (lesson, step) -> the names its "look at" promises are framed in amber
for lesson in ["shading-model", "tiler", "gouraud", "phong", "texture", "stepping", "projected-shadows",
               "shadow-buffer", "camera", "shaded-objects", "rendering-textures"]:
    listing = subprocess.run([os.path.join(os.path.dirname(app), "rasterstep-cli"), "lesson", lesson],
                             capture_output=True, text=True).stdout
    steps_of[lesson] = listing.count("\nstep ")
    # each step's highlights, as the CLI lists them ("  highlights: a b c" under "step K of N")
    for k, block in enumerate(listing.split("\nstep ")[1:], 1):
        names = next((l.split(":", 1)[1].split() for l in block.splitlines() if l.strip().startswith("highlights:")), [])
        highlights_of[(lesson, k)] = set(names)
    for step in sorted({1, max(steps_of[lesson], 1)}):
        shot = os.path.join(work, f"lesson-{lesson}-{step}.png")
        layout = os.path.join(work, f"lesson-{lesson}-{step}.json")
        code, out, err = run("--lesson", lesson, "--step", str(step), "--screenshot", shot, "--frames", "4",
                             "--layout-report", layout)
        name = f"lesson-{lesson}-step-{step}"
        expect(f"{name}-exit", code == 0, err)
        expect(f"{name}-opened", f"scene lesson {lesson}" in out, out)
        report = json.load(open(layout)) if os.path.exists(layout) else {"panels": {}, "focus": ["?"]}
        image = pixels(shot)
        band = report["panels"].get("lesson", {}).get("window", [0, 0, 1, 1])
        text = bright(image, *band)
        expect(f"{name}-band-has-text", text > 0.01, f"{text:.4f} in {band}")
        marks = amber(image)
        expect(f"{name}-highlights-drawn", marks > 150, f"{marks} amber pixels")
        focus = report["focus"][0]
        if step > 1 and focus in PICTURES:
            picture = report["panels"].get(focus, {}).get("picture", [0, 0, 1, 1])
            colors = busy(image, *picture)
            expect(f"{name}-focus-not-blank", colors > 2, f"{focus}: {colors} colors in {picture}")  # (blank: one or two)
plain = amber(pixels(os.path.join(work, "middle.png")))
expect("no-lesson-no-amber", plain == 0, f"{plain} amber pixels in a scene opened without a lesson")
code, out, err = run("--lesson", "no-such-lesson", "--screenshot", os.path.join(work, "none.png"))
expect("lesson-bad-id", code == 1 and err.count("\n") == 1 and "no-such-lesson" in err, repr(err))
code, out, err = run("--lesson", "tiler", "--step", "9", "--screenshot", os.path.join(work, "none.png"))
expect("lesson-step-past-end", code == 1 and err.count("\n") == 1 and "past its end" in err, repr(err))


def reddish(image, x0, y0, x1, y1):
    """How many pixels of the region are the error text's red (255, 120, 120), give or take."""
    w, h, raw = image
    n = 0
    for y in range(int(y0), min(int(y1), h)):
        for x in range(int(x0), min(int(x1), w)):
            i = (y * w + x) * 3
            n += raw[i] > 200 and 90 < raw[i + 1] < 150 and 90 < raw[i + 2] < 150
    return n


# A broken lesson file opened in the app (as the list does): the app stays up, says what is
# wrong in one line naming the file and the field, in red in the lesson panel, over the list.
for name, body, field in [("wrong-field", '{"id": "x", "title": "t", "topic": "T", "scene": "tiler-quad.json", '
                           '"steps": [{"at": "polygon", "text": "a"}]}', "steps[0].at"),
                          ("missing-scene", '{"id": "x", "title": "t", "topic": "T", "scene": "nowhere.json", '
                           '"steps": [{"text": "a"}]}', "scene")]:
    broken = os.path.join(work, f"{name}.json")
    with open(broken, "w") as f:
        f.write(body)
    shot = os.path.join(work, f"lesson-{name}.png")
    code, out, err = run("--open-lesson", broken, "--screenshot", shot, "--frames", "5")
    expect(f"lesson-{name}-stays-up", code == 0 and os.path.exists(shot), f"exit {code} {err}")
    expect(f"lesson-{name}-one-line", err.count("\n") == 1 and broken in err and field in err, repr(err))
    image = pixels(shot)
    expect(f"lesson-{name}-error-shown", reddish(image, *LESSON_PANEL) > 100, str(reddish(image, *LESSON_PANEL)))
    expect(f"lesson-{name}-list-shown", bright(image, *LESSON_PANEL) > 0.01, "")

# A lesson's step puts the timeline at its place: the Gouraud lesson's step 2, pixel (30, 20),
# where rasterstep-cli lesson (core's resolveStep on the same scene) says it is.
cli = os.path.join(os.path.dirname(app), "rasterstep-cli")
said = subprocess.run([cli, "lesson", "gouraud", "--step", "2"], capture_output=True, text=True).stdout
place = said.split("(timeline step ")[1].split(")")[0] if "(timeline step " in said else "?"
code, out, err = run("--lesson", "gouraud", "--step", "2", "--screenshot", os.path.join(work, "lesson-step.png"), "--frames", "3")
expect("lesson-step-place", place != "?" and f"step {place} of" in out and int(place) > 0, out + said)

# Export for slides: every step of a lesson as numbered PNGs, and an animated GIF of them.
frames = os.path.join(work, "frames")
code, out, err = run("--lesson", "tiler", "--export-frames", frames, "--gif", os.path.join(frames, "tiler.gif"), "--frames", "3")
expect("export-exit", code == 0, err)
pngs = sorted(f for f in os.listdir(frames) if f.endswith(".png")) if os.path.isdir(frames) else []
n = steps_of["tiler"]  # as rasterstep-cli lesson lists them
expect("export-one-png-a-step", n >= 4 and pngs == [f"step-{k:02d}.png" for k in range(1, n + 1)], f"{pngs} of {n}")
gif_frames = subprocess.run(["identify", os.path.join(frames, "tiler.gif")], capture_output=True, text=True).stdout.count("GIF")
expect("export-gif-frames", gif_frames == n, str(gif_frames))
expect("export-steps-differ", len(pngs) == n and pixels_differ(pixels(os.path.join(frames, pngs[0])),
                                                                 pixels(os.path.join(frames, pngs[1])), STAGE), "")
code, out, err = run("--export-frames", frames)
expect("export-needs-lesson", code == 1 and "needs --lesson" in err, repr(err))
# One panel of a range of steps: only the stage view's window, steps 2 and 3, and their GIF.
part = os.path.join(work, "part")
code, out, err = run("--lesson", "tiler", "--export-frames", part, "--steps", "2-3", "--panel", "stage",
                     "--gif", os.path.join(part, "range.gif"), "--frames", "3")
pngs = sorted(f for f in os.listdir(part) if f.endswith(".png")) if os.path.isdir(part) else []
expect("export-range-steps", code == 0 and pngs == ["step-02.png", "step-03.png"], f"{pngs} {err}")
sizes = [subprocess.run(["identify", "-format", "%w %h", os.path.join(part, f)], capture_output=True, text=True).stdout
         for f in pngs]
expect("export-panel-is-smaller", all(0 < int(w) * int(h) < W * H for w, h in (z.split() for z in sizes)), str(sizes))
gif_frames = subprocess.run(["identify", os.path.join(part, "range.gif")], capture_output=True, text=True).stdout.count("GIF")
expect("export-range-gif", gif_frames == 2, str(gif_frames))
code, out, err = run("--lesson", "tiler", "--export-frames", part, "--steps", "3-9")
expect("export-range-past-end", code == 1 and err.count("\n") == 1 and "--steps" in err, repr(err))
code, out, err = run("--lesson", "tiler", "--screenshot", os.path.join(work, "p.png"), "--panel", "stgae")
expect("panel-unknown", code == 1 and err.count("\n") == 1 and "stgae" in err, repr(err))

# A bad scene on the command line: one line naming the file and the field; no PNG.
bad = os.path.join(work, "bad.json")
with open(bad, "w") as f:
    f.write('{ "width": 64, "height": 48, "shadng": "flat" }')
shot = os.path.join(work, "bad.png")
code, out, err = run("--scene", bad, "--screenshot", shot)
expect("bad-exit", code == 1, f"exit {code}")
expect("bad-one-line", err.count("\n") == 1 and bad in err and "shadng" in err, repr(err))
expect("bad-no-png", not os.path.exists(shot))

# A bad scene opened in the app: the error shows in red, the open scene stays.
shot = os.path.join(work, "bad-open.png")
code, out, err = run("--scene", quad, "--open", bad, "--screenshot", shot, "--frames", "4", "--play-to", "-1")
expect("bad-open-exit", code == 0, err)
expect("bad-open-logged", bad in err and "shadng" in err, repr(err))
expect("bad-open-keeps-scene", quad in out, out)
panel = region(pixels(shot), *SCENE_PANEL)
expect("bad-open-red-line", panel["red"] > 0.005, str(panel))

# The step decides the layout: every step of every lesson, at a lecture hall's sizes, as the
# app's own layout report says the room sees it (--export-frames with --layout-report writes
# it beside each step's picture): the step's panel in front; its picture (for the panels
# that draw one) at least a third of the window; the lesson band whole, with nothing below
# its bottom; no label over another and no number broken across lines.
def run_at(size, *args, timeout=300):
    cmd = ["xvfb-run", "-a", "-s", f"-screen 0 {size}x24", app, "--window-size", size, *args]
    env = dict(os.environ, RASTERSTEP_NO_PROGRESS="1")
    return retried(cmd, env, timeout)


def exported_steps(size, lesson, folder, bad, *args):
    """Exports every step of the lesson at this size (its picture and layout report in
    folder) and yields (step, report) for each; what went wrong is added to bad."""
    code, out, err = run_at(size, "--lesson", lesson, *args, "--export-frames", folder, "--layout-report", "on",
                            "--frames", "3")
    if code != 0:
        bad.append(f"{lesson}: exit {code} {err.strip()}")
        return
    for k in range(1, steps_of[lesson] + 1):
        try:
            yield k, json.load(open(os.path.join(folder, f"step-{k:02d}.json")))
        except OSError:
            bad.append(f"{lesson} step {k}: no layout report")


def area(rect):
    return max(rect[2] - rect[0], 0) * max(rect[3] - rect[1], 0)


LESSONS = list(steps_of)
# Each lesson's "break it" switch, the step where it shows, and what it needs to show.
SWITCHES = [("tiler", 6, "textbook-fill", []), ("phong", 3, "no-renormalize", []),
            ("stepping", 2, "affine", []), ("shadow-buffer", 3, "zero-bias", []),
            ("texture", 4, "notes-index", []),
            ("camera", 6, "no-reorthonormalize", ["--roll", "100000"])]
LARGE = {"stage", "camera", "light", "texture", "chart", "final", "opengl"}  # the pictures a focus must show large
PAIRS = [("1280x800", "2")] if sanitized else [("1280x800", "2"), ("1920x1080", "2"), ("1920x1080", "1.5"), ("1280x800", "1")]
for size, font in PAIRS:
    w, h = (int(v) for v in size.split("x"))
    bad = []
    for lesson in LESSONS:
        folder = os.path.join(work, f"layout-{size}-{font}", lesson)
        for k, r in exported_steps(size, lesson, folder, bad, "--font-scale", font):
            where = f"{lesson} step {k}"
            focus = r["focus"][0]
            shown = r["panels"].get(focus, {})
            if r["mode"] != "lesson" or not shown.get("front"):
                bad.append(f"{where}: {focus} is not in front ({r['mode']})")
            elif focus in LARGE and area(shown.get("picture", [0, 0, 0, 0])) < w * h / 3:
                bad.append(f"{where}: {focus}'s picture is {area(shown.get('picture', [0, 0, 0, 0])) / (w * h):.2f} of the window")
            band = r["panels"].get("lesson", {})
            if not band.get("front") or band.get("scrollMaxY", 1) > 0:
                bad.append(f"{where}: the lesson band needs scrolling ({band.get('scrollMaxY')} px)")
            if r["labelOverlaps"] or r["brokenNumbers"]:
                bad.append(f"{where}: {r['labelOverlaps']} overlapping labels, {r['brokenNumbers']} broken numbers {r['notes'][:2]}")
            # "look at: ..." names what is framed in amber where it is drawn: each name must be
            # drawn in a panel the room sees (or be a panel, its tab framed)
            unframed = highlights_of.get((lesson, k), set()) - set(r.get("highlighted", []))
            if unframed:
                bad.append(f"{where}: look at {sorted(unframed)}, but nothing on screen is framed for it")
    expect(f"layout-{size}-font-{font}", not bad, "; ".join(bad[:8]) + (f" (and {len(bad) - 8} more)" if len(bad) > 8 else ""))

# With its switch on, a lesson's band still needs no scrolling at a lecture hall's font: the
# switch's words take room, and the question folds to one line where it would not fit
# (every step, 1280 x 800, font 2, where the band is narrowest).
bad = []
for lesson, _, switch, _ in SWITCHES:
    folder = os.path.join(work, "layout-switched", lesson)
    for k, r in exported_steps("1280x800", lesson, folder, bad, "--font-scale", "2", "--switch", switch):
        band = r["panels"].get("lesson", {})
        if not band.get("front") or band.get("scrollMaxY", 1) > 0:
            bad.append(f"{lesson} step {k}, {switch} on: the lesson band needs scrolling ({band.get('scrollMaxY')} px)")
expect("layout-switched-band-whole", not bad, "; ".join(bad[:8]))

# Presentation mode carries the lesson: --present with --lesson writes its screenshot and
# exits for every lesson, the step's panel over the window's width (its picture at least a
# quarter of the window) with the step's text under it as a caption, whole.
import time
for lesson in (LESSONS[:2] if sanitized else LESSONS):
    shot, layout = os.path.join(work, f"present-{lesson}.png"), os.path.join(work, f"present-{lesson}.json")
    began = time.monotonic()
    code, out, err = run_at("1280x800", "--lesson", lesson, "--present", "--font-scale", "2", "--screenshot", shot,
                            "--layout-report", layout, timeout=60)
    took = time.monotonic() - began
    r = json.load(open(layout)) if code == 0 and os.path.exists(layout) else {"panels": {}, "focus": ["?"], "mode": "?"}
    focus, caption = r["focus"][0], r["panels"].get("lesson", {})
    picture = r["panels"].get(focus, {}).get("picture", [0, 0, 0, 0])
    expect(f"present-{lesson}", code == 0 and took < (60 if sanitized else 20) and r["mode"] == "lessonPresentation" and
           r["panels"].get(focus, {}).get("front") and caption.get("scrollMaxY", 1) == 0 and
           (focus not in LARGE or area(picture) >= 1280 * 800 / 4),
           f"exit {code} in {took:.1f} s, {r['mode']}, {focus} {picture}, caption {caption} {err}")

# And every step of every lesson, presented at 1280 x 800, font 2: the focus in front, its
# picture at least a quarter of the window, the caption whole.
bad = []
for lesson in (LESSONS[:2] if sanitized else LESSONS):
    folder = os.path.join(work, "present-steps", lesson)
    for k, r in exported_steps("1280x800", lesson, folder, bad, "--present", "--font-scale", "2"):
        focus = r["focus"][0]
        shown, caption = r["panels"].get(focus, {}), r["panels"].get("lesson", {})
        if r["mode"] != "lessonPresentation" or not shown.get("front"):
            bad.append(f"{lesson} step {k}: {focus} is not in front ({r['mode']})")
        elif focus in LARGE and area(shown.get("picture", [0, 0, 0, 0])) < 1280 * 800 / 4:
            bad.append(f"{lesson} step {k}: {focus}'s picture is {area(shown.get('picture', [0, 0, 0, 0])) / (1280 * 800):.2f} of the window")
        if caption.get("scrollMaxY", 1) > 0:
            bad.append(f"{lesson} step {k}: the caption needs scrolling ({caption.get('scrollMaxY')} px)")
expect("present-every-step", not bad, "; ".join(bad[:8]))

# Presenting a step that names two panels ("OpenGL agrees"): both side by side in front,
# the focus's picture still at least a quarter of the window, the caption whole.
shot, layout = os.path.join(work, "present-pair.png"), os.path.join(work, "present-pair.json")
code, out, err = run_at("1920x1080", "--lesson", "shaded-objects", "--step", "2", "--present", "--font-scale", "1.5",
                        "--screenshot", shot, "--layout-report", layout, timeout=60)
r = json.load(open(layout)) if code == 0 and os.path.exists(layout) else {"panels": {}, "mode": "?"}
final, gl, caption = (r["panels"].get(n, {}) for n in ("final", "opengl", "lesson"))
expect("present-pair", code == 0 and r["mode"] == "lessonPresentation" and final.get("front") and gl.get("front") and
       area(final.get("picture", [0, 0, 0, 0])) >= 1920 * 1080 / 4 and area(gl.get("picture", [0, 0, 0, 0])) > 0 and
       final["window"][2] <= gl["window"][0] + 1 and caption.get("scrollMaxY", 1) == 0,
       f"exit {code}, {r['mode']}, final {final}, opengl {gl}, caption {caption} {err}")

# A presenter's clicker: Page Down and the right arrow step the lesson (the caption's text
# changes), Page Up steps back to the same picture.
cmd = ("true" if sanitized else f'"{app}" --lesson tiler --present --font-scale 2 & pid=$!; sleep 2.5; import -window root "{work}/clicker-0.png"; '
       f'xdotool key Next; sleep 0.8; import -window root "{work}/clicker-1.png"; '
       f'xdotool key Right; sleep 0.8; import -window root "{work}/clicker-2.png"; '
       f'xdotool key Prior key Prior; sleep 0.8; import -window root "{work}/clicker-3.png"; kill $pid; wait $pid')
subprocess.run(["xvfb-run", "-a", "-s", f"-screen 0 {W}x{H}x24", "bash", "-c", cmd], capture_output=True, timeout=120,
               env=dict(os.environ, RASTERSTEP_NO_PROGRESS="1"))
if not sanitized:
    c0, c1, c2, c3 = (pixels(os.path.join(work, f"clicker-{k}.png")) for k in range(4))
    CAPTION = (0.7 * W, 0, W, H)  # (the tiler's 4:3 stage leaves the caption the window's right side)
    expect("clicker-page-down-steps", pixels_differ(c0, c1, CAPTION), "the caption did not change")
    expect("clicker-right-steps", pixels_differ(c1, c2, CAPTION), "the caption did not change")
    expect("clicker-page-up-steps-back", not pixels_differ(c0, c3, CAPTION), "two Page Ups did not return to step 1")

# Every "break it" switch breaks something where the lesson says: the picture of the step's
# panel differs with the switch on (the camera's: its numbers, after 100,000 rolls).
for lesson, step, switch, extra in ([] if sanitized else SWITCHES):
    shots = []
    for on in (False, True):
        shot, layout = os.path.join(work, f"switch-{switch}-{on}.png"), os.path.join(work, f"switch-{switch}-{on}.json")
        args = ["--lesson", lesson, "--step", str(step), "--screenshot", shot, "--layout-report", layout, "--frames", "4", *extra]
        code, out, err = run(*args, *(["--switch", switch] if on else []))
        r = json.load(open(layout)) if code == 0 and os.path.exists(layout) else {"panels": {}, "focus": ["?"]}
        shown = r["panels"].get(r["focus"][0], {})
        place = "window" if lesson == "camera" else "picture"  # (the camera's numbers are under its picture)
        shots.append((pixels(shot), shown.get(place) or [0, 0, 1, 1]))
    (off, box), (on_image, _) = shots
    expect(f"switch-{switch}-shows", pixels_differ(off, on_image, box), f"nothing changed in {box}")

# Tiny windows never crash.
for size in ["1x1", "200x100"]:
    code, out, err = run("--scene", quad, "--window-size", size, "--screenshot", os.path.join(work, "tiny.png"),
                         "--frames", "3")
    expect(f"tiny-{size}", code == 0, err)

print(f"{checks - len(failures)} of {checks} checks passed")
sys.exit(1 if failures else 0)
