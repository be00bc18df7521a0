#!/usr/bin/env python3
"""Blender as the real client of `fracaleido export camera` (label blender; docs/export.md).

Renders three frames of a moving, rolling camera to EXR, takes world points from the P AOV at
known pixels, exports the camera as .glb and .chan, imports each into Blender headless (its
glTF importer, its Nuke .chan add-on) and projects the points through the imported camera at
the same frames: each must land on its pixel's centre within 0.5 px. Once with a Y-up and once
with a Z-up timeline (the files are Y-up; Blender is Z-up).

usage: blender_camera_test.py SOURCE_DIR FRACALEIDO [--picture OUT.png]
  --picture: also renders docs/export.md's picture: Blender's render through the imported .glb
  camera of markers at P-AOV points, over our frame (640x360; tools/docs-images passes it).
"""
import math
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support  # noqa: E402
from blender_support import run  # noqa: E402

SOURCE, FRACALEIDO = sys.argv[1], sys.argv[2]
CHECK = os.path.join(SOURCE, "tests", "export", "blender_camera_check.py")
WIDTH, HEIGHT, FPS = 64, 36, 12
FRAMES = [0, 3, 5]
TOLERANCE_PX = 0.5

TIMELINE = """version: 1
output: {resolution: [64, 36], fps: 12, frames: 6}
render: {max_steps: 120, samples: 1}
fractal:
  iterations: 4
  scale: 3
  offset: [-2, -2, -2]
  operators:
    - plane_fold: {normal: [1, 0, 0]}
    - plane_fold: {normal: [0, 1, 0]}
    - plane_fold: {normal: [0, 0, 1]}
    - plane_fold: {normal: [1, -1, 0]}
    - plane_fold: {normal: [1, 0, -1]}
    - plane_fold: {normal: [0, 1, -1]}
    - plane_fold: {normal: [0, 0, 1], distance: 0.3333333}
camera:
  position:
    keys:
      - {time: 0, value: [2.1, 1.3, 2.6]}
      - {time: 0.42, value: [-1.8, 1.9, 2.4]}
  look_at: {keys: [{time: 0, value: [0.1, -0.05, 0]}, {time: 0.42, value: [-0.2, 0.1, 0.15]}]}
  up: UP
  fov: 44
  roll: {keys: [{time: 0, value: -10}, {time: 0.42, value: 35}]}
"""



def exr_channels(path, names):
    """{(x, y): [values of `names`]} from oiiotool's dump of the EXR."""
    header = run("oiiotool", "--info", "-v", path)
    channels = [re.sub(r" \(.*\)$", "", c) for c in re.search(r"channel list: (.*)", header).group(1).split(", ")]
    index = [channels.index(n) for n in names]
    pixels = {}
    for line in run("oiiotool", "--dumpdata", path).splitlines():
        m = re.match(r"\s*Pixel \((\d+), (\d+)\): (.*)", line)
        if m:
            values = [float(v) for v in m.group(3).split()]
            pixels[(int(m.group(1)), int(m.group(2)))] = [values[i] for i in index]
    return pixels


def hit_pixels(pixels):
    """Three hit pixels spread over the frame: the hits nearest to three targets."""
    hits = [p for p, v in pixels.items() if math.isfinite(v[3])]
    if len(hits) < 50:
        sys.exit("only %d hit pixels: the camera misses the sponge" % len(hits))
    targets = [(WIDTH * 0.2, HEIGHT * 0.25), (WIDTH * 0.5, HEIGHT * 0.5), (WIDTH * 0.8, HEIGHT * 0.75)]
    return [min(hits, key=lambda p: (p[0] - tx) ** 2 + (p[1] - ty) ** 2) for tx, ty in targets]


def check(up_name, up, folder):
    timeline = os.path.join(folder, "t.yaml")
    with open(timeline, "w") as f:
        f.write(TIMELINE.replace("UP", up))
    run(FRACALEIDO, "render", timeline, "--frames", ",".join(map(str, FRAMES)),
        "-o", os.path.join(folder, "f_####.exr"))
    chosen, points = {}, {}
    for frame in FRAMES:
        pixels = exr_channels(os.path.join(folder, "f_%04d.exr" % frame), ["P.X", "P.Y", "P.Z", "Z"])
        chosen[frame] = hit_pixels(pixels)
        world = [pixels[p][:3] for p in chosen[frame]]
        # Blender's world is Z-up: a Y-up timeline's files land turned a quarter about X, as any
        # glTF or Nuke scene does; a Z-up timeline's land as they are (docs/export.md).
        points[str(frame)] = [[x, -z, y] for x, y, z in world] if up_name == "Y" else world

    worst = 0.0
    failures = []
    for extension in ("glb", "chan"):
        camera = os.path.join(folder, "cam." + extension)
        run(FRACALEIDO, "export", "camera", timeline, "-o", camera)
        projected = blender_support.blender(
            CHECK, {"file": camera, "fps": FPS, "resolution": [WIDTH, HEIGHT], "frames": points}, folder)
        for frame in FRAMES:
            for (x, y), (px, py) in zip(chosen[frame], projected[str(frame)]):
                error = max(abs(px - (x + 0.5)), abs(py - (y + 0.5)))
                worst = max(worst, error)
                if error > TOLERANCE_PX:
                    failures.append("%s-up .%s frame %d: pixel (%d, %d) projects to (%.3f, %.3f)"
                                    % (up_name, extension, frame, x, y, px, py))
    print("%s-up: worst distance from the pixel centre %.4f px (glb and chan, frames %s)" % (up_name, worst, FRAMES))
    return failures


def picture(path, folder):
    """Our frame 3 at 640x360 with Blender's markers at a grid of its hit points."""
    width, height, frame = 640, 360, 3
    timeline = os.path.join(folder, "t.yaml")
    with open(timeline, "w") as f:
        f.write(TIMELINE.replace("UP", "[0, 0, 1]").replace("samples: 1", "samples: 4").replace("iterations: 4", "iterations: 8").replace("max_steps: 120", "max_steps: 300")
                + "light: {direction: [-0.6, -0.5, -1]}\ncoloring: {mode: solid, color: [0.9, 0.84, 0.74]}\n")
    size = ["--resolution", "%dx%d" % (width, height)]
    exr, png = os.path.join(folder, "frame.exr"), os.path.join(folder, "frame.png")
    run(FRACALEIDO, "still", timeline, "--frame", str(frame), *size, "-o", exr)
    run(FRACALEIDO, "still", timeline, "--frame", str(frame), *size, "-o", png)
    pixels = exr_channels(exr, ["P.X", "P.Y", "P.Z", "Z"])
    points = [pixels[(x, y)][:3] for x in range(40, width, 80) for y in range(30, height, 60)
              if math.isfinite(pixels[(x, y)][3])]
    camera = os.path.join(folder, "cam.glb")
    run(FRACALEIDO, "export", "camera", timeline, "-o", camera)
    markers = os.path.join(folder, "markers.png")
    blender_support.blender(CHECK, {"file": camera, "fps": FPS, "resolution": [width, height], "frames": {},
                                    "picture": {"path": markers, "frame": frame, "points": points, "radius": 0.02}},
                            folder)
    run("oiiotool", markers, png, "--ch", "R,G,B,A=1.0", "--over", "--ch", "R,G,B", "-o", path)
    print("wrote %s (%d markers)" % (path, len(points)))


failures = []
if "--picture" in sys.argv:
    with tempfile.TemporaryDirectory() as folder:
        picture(os.path.abspath(sys.argv[sys.argv.index("--picture") + 1]), folder)
for up_name, up in (("Y", "[0, 1, 0]"), ("Z", "[0, 0, 1]")):
    with tempfile.TemporaryDirectory() as folder:
        failures += check(up_name, up, folder)
if failures:
    sys.exit("\n".join(failures))
print("blender camera import: every point within %.1f px" % TOLERANCE_PX)
