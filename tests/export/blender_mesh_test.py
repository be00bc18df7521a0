#!/usr/bin/env python3
"""Blender as the real client of `fracaleido export mesh` (label blender; docs/export.md).

Exports the Menger sponge as .ply, .obj and .glb meshes and a .vdb volume, and imports each with
Blender's own importer headless: the bounds Blender reports must be ours (as the export printed
them), in Blender's Z-up world: PLY and VDB as they are, glTF and OBJ (Y-up files) turned by the
importer from a Y-up timeline's (x, y, z) to (x, -z, y). Each mesh carries a colour attribute that Blender reads as the timeline's colour;
the volume is one grid, "surface", whose band reaches 3 voxels beyond the mesh.

usage: blender_mesh_test.py SOURCE_DIR FRACALEIDO [--picture OUT.png]
  --picture: also renders docs/export.md's picture: our frame beside Blender's Cycles render of
  the exported .glb mesh through the exported camera.
"""
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support  # noqa: E402
from blender_support import run  # noqa: E402

SOURCE, FRACALEIDO = sys.argv[1], sys.argv[2]
CHECK = os.path.join(SOURCE, "tests", "export", "blender_mesh_check.py")
SPONGE = os.path.join(SOURCE, "timelines", "menger-sponge.yaml")
TOLERANCE = 1e-4
VOXEL = "0.05"
# The sponge's coloring: {mode: solid, color: [0.9, 0.84, 0.74]} (sRGB-encoded), in linear light.
SOLID_LINEAR = [((c + 0.055) / 1.055) ** 2.4 for c in (0.9, 0.84, 0.74)]


def blender(request, folder):
    return blender_support.blender(CHECK, request, folder)


def export(folder, name, *more):
    path = os.path.join(folder, name)
    out = run(FRACALEIDO, "export", "volume" if name.endswith(".vdb") else "mesh", SPONGE, "--time", "0", "-o", path,
              *more)
    m = re.search(r"bounds \[(.*?)\]\.\.\[(.*?)\]", out)
    return path, [float(v) for v in m.group(1).split(", ")], [float(v) for v in m.group(2).split(", ")]


def picture(path, folder):
    frame, width, height = 0, 640, 360
    mesh, _, _ = export(folder, "picture.glb", "--voxel", "0.01", "--simplify", "0.5")
    camera = os.path.join(folder, "camera.glb")
    run(FRACALEIDO, "export", "camera", SPONGE, "-o", camera)
    ours, theirs = os.path.join(folder, "ours.png"), os.path.join(folder, "blender.png")
    run(FRACALEIDO, "still", SPONGE, "--frame", str(frame), "--resolution", "%dx%d" % (width, height), "-o", ours)
    blender({"files": [mesh], "picture": {"path": theirs, "camera": camera, "frame": frame, "fps": 30,
                                          "resolution": [width, height],
                                          # the timeline's light [-0.6, -1, -0.5] in Blender's world
                                          "sun": [-0.6, 0.5, -1.0]}}, folder)
    run("oiiotool", ours, theirs, "--ch", "R,G,B", "--mosaic", "2x1", "-o", path)
    print("wrote %s" % path)


failures = []
with tempfile.TemporaryDirectory() as folder:
    if "--picture" in sys.argv:
        picture(os.path.abspath(sys.argv[sys.argv.index("--picture") + 1]), folder)
    exports = [export(folder, "sponge." + e, "--voxel", VOXEL, "--set", "fractal.iterations=3")
               for e in ("ply", "obj", "glb", "vdb")]
    seen = blender({"files": [p for p, _, _ in exports]}, folder)
    for path, low, high in exports:
        tolerance = TOLERANCE
        if path.endswith(".vdb"):
            # The level set's active voxels reach its band (3 voxels) beyond the surface; Blender
            # gives their box to the voxel.
            band = 3 * float(VOXEL)
            want_low, want_high = [v - band for v in low], [v + band for v in high]
            tolerance = float(VOXEL)
        elif path.endswith(".ply"):
            want_low, want_high = low, high
        else:  # a Y-up file of a Y-up timeline: (x, y, z) -> (x, -z, y)
            want_low, want_high = [low[0], -high[2], low[1]], [high[0], -low[2], high[1]]
        got = seen[path]
        for name, want, have in (("low", want_low, got["low"]), ("high", want_high, got["high"])):
            if any(abs(a - b) > tolerance * max(1, abs(a)) for a, b in zip(want, have)):
                failures.append("%s: Blender's %s %s, ours %s" % (os.path.basename(path), name, have, want))
        if path.endswith(".vdb"):
            if got["grids"] != ["surface"]:
                failures.append("%s: grids %s in Blender, expected ['surface']" % (os.path.basename(path), got["grids"]))
            print("%s: grids %s in Blender, bounds %s..%s" % (os.path.basename(path), got["grids"], got["low"],
                                                              got["high"]))
            continue
        if not got["color_attributes"]:
            failures.append("%s: no colour attribute in Blender" % os.path.basename(path))
        elif any(abs(a - b) > 0.01 for a, b in zip(got["first_color"], SOLID_LINEAR)):
            failures.append("%s: Blender reads the colour as linear %s, ours is %s"
                            % (os.path.basename(path), got["first_color"], SOLID_LINEAR))
        print("%s: %d vertices, %d faces in Blender, bounds %s..%s" % (os.path.basename(path), got["vertices"],
                                                                       got["faces"], got["low"], got["high"]))
if failures:
    sys.exit("\n".join(failures))
print("blender mesh import: bounds match for ply, obj, glb and vdb")
