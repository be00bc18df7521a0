#!/usr/bin/env python3
"""`fracaleido export camera -o cam.usda` parsed back against `fracaleido eval` (docs/export.md).

Debian 12 has no USD library and Blender 3.4 there has no USD importer, so the file is read
here: its layer metadata, and per frame the transform (rebuilt from eval's position, look_at,
up and roll), the field of view from focal length and vertical aperture, the aspect from the
apertures, depth of field from fStop and focusDistance.

usage: usd_camera_test.py FRACALEIDO
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

FRACALEIDO = sys.argv[1]
TIMELINE = """version: 1
output: {resolution: [160, 90], fps: 25, frames: 6}
fractal:
  operators:
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera:
  position: {keys: [{time: 0, value: [2, -3, 1]}, {time: 0.2, value: [-1, -2.5, 1.5]}]}
  look_at: [0, 0, 0.2]
  up: [0, 0, 1]
  fov: {keys: [{time: 0, value: 50}, {time: 0.2, value: 30}]}
  roll: {keys: [{time: 0, value: 0}, {time: 0.2, value: 20}]}
  aperture: {keys: [{time: 0, value: 0}, {time: 0.2, value: 0.08}]}
  focus_distance: auto
"""
failures = []


def expect(ok, message):
    if not ok:
        failures.append(message)


def near(a, b, tolerance=1e-5):
    return abs(a - b) <= tolerance * max(1.0, abs(b))


def run(*args):
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("%s failed (exit %d): %s" % (" ".join(args), done.returncode, done.stderr))
    return done.stdout


def time_samples(text, name):
    block = re.search(re.escape(name) + r"\.timeSamples = \{\n(.*?)\n    \}", text, re.S).group(1)
    samples = {}
    for line in block.splitlines():
        frame, value = line.strip().rstrip(",").split(": ", 1)
        numbers = [float(v) for v in re.findall(r"[-+0-9.eE]+", value)]
        samples[int(frame)] = numbers if len(numbers) > 1 else numbers[0]
    return samples


def metadata(text, name):
    return re.search(r"\n\s*" + re.escape(name) + r" = (.*)", text).group(1)


def sub(a, b): return [x - y for x, y in zip(a, b)]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def unit(a): return [x / math.sqrt(dot(a, a)) for x in a]


def basis(camera):
    """right, up, forward as docs/timeline-format.md defines them (roll counter-clockwise)."""
    forward = unit(sub(camera["look_at"], camera["position"]))
    right = unit(cross(forward, camera["up"]))
    up = cross(right, forward)
    c, s = math.cos(math.radians(camera["roll"])), math.sin(math.radians(camera["roll"]))
    return ([c * r + s * u for r, u in zip(right, up)], [c * u - s * r for r, u in zip(right, up)], forward)


with tempfile.TemporaryDirectory() as folder:
    timeline, usda = os.path.join(folder, "t.yaml"), os.path.join(folder, "cam.usda")
    with open(timeline, "w") as f:
        f.write(TIMELINE)
    run(FRACALEIDO, "export", "camera", timeline, "-o", usda, "--frames", "1-5")
    with open(usda) as f:
        text = f.read()
    frames = json.loads(run(FRACALEIDO, "eval", timeline, "--frames", "1-5"))

expect(text.startswith("#usda 1.0\n"), "the file starts with the usda header")
expect(metadata(text, "upAxis") == '"Z"', "upAxis follows camera.up: " + metadata(text, "upAxis"))
expect(metadata(text, "metersPerUnit") == "1", "metersPerUnit")
expect(metadata(text, "timeCodesPerSecond") == "25" and metadata(text, "framesPerSecond") == "25", "fps")
expect(metadata(text, "startTimeCode") == "1" and metadata(text, "endTimeCode") == "5", "time codes are frames")
expect(re.search(r'string generator = "Fracaleido \d+\.\d+\.\d+"', text), "a version in the file")
vertical = float(metadata(text, "float verticalAperture"))
horizontal = float(metadata(text, "float horizontalAperture"))
expect(near(horizontal / vertical, 160 / 90), "apertures have the image's aspect")

transforms = time_samples(text, "matrix4d xformOp:transform")
focal = time_samples(text, "float focalLength")
fstop = time_samples(text, "float fStop")
focus = time_samples(text, "float focusDistance")
expect(sorted(transforms) == [1, 2, 3, 4, 5], "a sample per frame: %s" % sorted(transforms))
for values in frames:
    f, camera = values["frame"], values["camera"]
    m = transforms[f]
    rows = [m[0:4], m[4:8], m[8:12], m[12:16]]
    right, up, forward = basis(camera)
    for name, row, expected in (("right", rows[0][:3], right), ("up", rows[1][:3], up),
                                ("-forward", rows[2][:3], [-x for x in forward]),
                                ("position", rows[3][:3], camera["position"])):
        expect(all(near(a, b) for a, b in zip(row, expected)), "frame %d %s: %s vs %s" % (f, name, row, expected))
    expect([r[3] for r in rows] == [0, 0, 0, 1], "frame %d: an affine matrix for row vectors" % f)
    fov = math.degrees(2 * math.atan(vertical / 2 / focal[f]))
    expect(near(fov, camera["fov"]), "frame %d fov %.5f vs %.5f" % (f, fov, camera["fov"]))
    # The lens's diameter is focal length / f-number, focal length in tenths of a unit.
    aperture = focal[f] / 10 / fstop[f] / 2 if fstop[f] > 0 else 0
    expect(near(aperture, camera["aperture"]), "frame %d aperture %.6f vs %.6f" % (f, aperture, camera["aperture"]))
    expect(near(focus[f], camera["focus_distance"]), "frame %d focus distance" % f)

if failures:
    sys.exit("\n".join(failures))
print("usda: %d frames match eval (transform, fov, aperture, focus)" % len(frames))
