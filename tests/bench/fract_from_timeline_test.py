#!/usr/bin/env python3
"""tools/bench/fract-from-timeline against the matched pair (fixtures/devils-axis.mandelbulber.fract,
a copy of ../shared/bench/devils-axis.fract, whose shape was checked against ours by eye) and its refusals.

    fract_from_timeline_test.py SOURCE_DIR FRACALEIDO_BINARY
"""
import os
import subprocess
import sys
import tempfile
import math
import unittest

SOURCE, FRACALEIDO = sys.argv[1], sys.argv[2]
TOOL = os.path.join(SOURCE, "tools", "bench", "fract-from-timeline")
SCENE = os.path.join(SOURCE, "tools", "bench", "scenes", "devils-axis.yaml")
REFERENCE = os.path.join(SOURCE, "tests", "bench", "fixtures", "devils-axis.mandelbulber.fract")


def parse_fract(path):
    """{(section, key): [values]} with numbers as floats."""
    entries, section = {}, None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if line.startswith("["):
                section = line.strip("[]")
                continue
            key, _, value = line.rstrip(";").partition(" ")
            parsed = []
            for word in value.split():
                try:
                    parsed.append(float(word))
                except ValueError:
                    parsed.append(word)
            entries[(section, key)] = parsed
    return entries


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


class FractFromTimeline(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def generate(self, timeline, *flags, out="out.fract"):
        path = os.path.join(self.dir.name, out)
        done = subprocess.run([TOOL, timeline, path, "--fracaleido", FRACALEIDO] + list(flags),
                              capture_output=True, text=True)
        return done, path

    def test_matches_the_hand_matched_file(self):
        done, path = self.generate(SCENE, "--resolution", "640x360")
        self.assertEqual(done.returncode, 0, done.stderr)
        ours, reference = parse_fract(path), parse_fract(REFERENCE)
        # The one key the hand-made file lacks: the field of view, as Mandelbulber2 measures it
        # (2 tan(56 degrees / 2)); its default is a 53.13-degree view, not our 56.
        (fov,) = ours.pop(("main_parameters", "fov"))
        self.assertAlmostEqual(fov, 2 * math.tan(math.radians(28)), places=6)
        self.assertEqual(sorted(ours), sorted(reference))
        for key, values in reference.items():
            self.assertEqual(len(ours[key]), len(values), key)
            if key[1].startswith("IFS_direction_"):
                # Mandelbulber2 normalises IFS directions; `fracaleido eval` prints our plane
                # normals normalised too. Compare the unit vectors.
                values, ours[key] = unit(values), unit(ours[key])
            for a, b in zip(ours[key], values):
                if isinstance(b, float):
                    self.assertAlmostEqual(a, b, places=6, msg=key)
                else:
                    self.assertEqual(a, b, key)

    def test_ssao_and_resolution(self):
        done, path = self.generate(SCENE, "--ssao")
        self.assertEqual(done.returncode, 0, done.stderr)
        entries = parse_fract(path)
        self.assertEqual(entries[("main_parameters", "ambient_occlusion_enabled")], ["true"])
        self.assertEqual(entries[("main_parameters", "ambient_occlusion_mode")], [2.0])
        self.assertEqual(entries[("main_parameters", "image_width")], [1280.0])  # the timeline's
        self.assertEqual(entries[("main_parameters", "N")], [36.0])  # 12 iterations x 3 slots

    def test_moonflake_radii_are_square_roots(self):
        done, path = self.generate(os.path.join(SOURCE, "tools", "bench", "scenes", "moonflake.yaml"))
        self.assertEqual(done.returncode, 0, done.stderr)
        entries = parse_fract(path)
        self.assertEqual(entries[("fractal_2", "mandelbox_folding_min_radius")], [0.5])
        self.assertEqual(entries[("fractal_2", "transf_scale")], [2.5])
        self.assertEqual(entries[("fractal_3", "transf_addition_constant")], [-2.0, -1.0, 0.0])
        self.assertEqual(entries[("main_parameters", "N")], [75.0])
        for a, b in zip(entries[("fractal_1", "IFS_direction_1")], unit([0.71, 0.0, -0.71])):
            self.assertAlmostEqual(a, b, places=6)

    def test_refuses_a_stack_it_cannot_map(self):
        with open(SCENE) as f:
            text = f.read().replace("- plane_fold: {normal: [0, 0.71, 0.71]}", "- box_fold: {limit: 1}")
        timeline = os.path.join(self.dir.name, "box.yaml")
        with open(timeline, "w") as f:
            f.write(text)
        done, path = self.generate(timeline)
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr, timeline + ": error: fractal.operators: box_fold has no Mandelbulber2 hybrid "
                         "slot in this mapping\n")
        self.assertFalse(os.path.exists(path))

    def test_refuses_a_sphere_fold_that_is_not_last(self):
        with open(SCENE) as f:
            text = f.read().replace("    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}\n", "")
        text = text.replace("  operators:\n", "  operators:\n    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}\n")
        timeline = os.path.join(self.dir.name, "first.yaml")
        with open(timeline, "w") as f:
            f.write(text)
        done, path = self.generate(timeline)
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr, timeline + ": error: fractal.operators: the Mandelbulber2 mapping needs plane "
                         "folds followed by exactly one sphere_fold, last (got: sphere_fold, plane_fold, plane_fold, "
                         "plane_fold)\n")
        self.assertFalse(os.path.exists(path))

    def test_never_overwrites(self):
        path = os.path.join(self.dir.name, "out.fract")
        with open(path, "w") as f:
            f.write("mine\n")
        done, _ = self.generate(SCENE)
        self.assertEqual(done.returncode, 2)
        self.assertIn("exists (never overwritten)", done.stderr)
        with open(path) as f:
            self.assertEqual(f.read(), "mine\n")

    def test_bad_resolution_flag(self):
        done, path = self.generate(SCENE, "--resolution", "64by36")
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr, "fract-from-timeline: error: --resolution: expected WxH, got '64by36'\n")
        self.assertFalse(os.path.exists(path))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
