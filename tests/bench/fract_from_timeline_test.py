#!/usr/bin/env python3
"""tools/bench/fract-from-timeline against the matched pair (fixtures/devils-axis.mandelbulber.fract,
a copy of ../shared/bench/devils-axis.fract, whose shape was checked against ours by eye), its lights
and shadows (the scenes devils-axis-shadows and -shadows-2, whose renders were checked against
Mandelbulber2's by eye), the background, glow, sky and gradient (docs/shading.md's pictures) and its
refusals.

    fract_from_timeline_test.py SOURCE_DIR FRACALEIDO_BINARY
"""
import json
import os
import re
import subprocess
import sys
import tempfile
import math
import unittest

SOURCE, FRACALEIDO = sys.argv[1], sys.argv[2]
TOOL = os.path.join(SOURCE, "tools", "bench", "fract-from-timeline")
SCENE = os.path.join(SOURCE, "tools", "bench", "scenes", "devils-axis.yaml")
SHADOWS = os.path.join(SOURCE, "tools", "bench", "scenes", "devils-axis-shadows.yaml")
SHADOWS_2 = os.path.join(SOURCE, "tools", "bench", "scenes", "devils-axis-shadows-2.yaml")
LIGHT = "light: {direction: [-1, -1, -1], shadows: {enabled: false}}\n"  # devils-axis.yaml's
REFERENCE = os.path.join(SOURCE, "tests", "bench", "fixtures", "devils-axis.mandelbulber.fract")


COLOUR_KEY = re.compile(r"(colou?r(_\d+)?|_gradient)$")  # values in hex words: main_light_colour, glow_color_1


def parse_fract(path):
    """{(section, key): [values]} with numbers as floats, but colours' and gradients' hex words as they are."""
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
                if COLOUR_KEY.search(key):
                    parsed.append(word)
                    continue
                try:
                    parsed.append(float(word))
                except ValueError:
                    parsed.append(word)
            entries[(section, key)] = parsed
    return entries


def evaluated(timeline):
    """`fracaleido eval`'s state of a timeline at time 0."""
    done = subprocess.run([FRACALEIDO, "eval", timeline, "--time", "0"], capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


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
        # The hand-made file left the light and the shadows at Mandelbulber2's defaults: its light
        # relative to the camera, its shadows on (penetrating, a 1-degree cone). Ours: the
        # timeline's light, whose shadows are whatever its default is.
        self.assertEqual(reference.pop(("main_parameters", "shadows_enabled")), ["true"])
        shadows = evaluated(SCENE)["light"]["shadows"]
        self.assertEqual(ours.pop(("main_parameters", "shadows_enabled")), ["true" if shadows["enabled"] else "false"])
        cone = ours.pop(("main_parameters", "shadows_cone_angle"), None)
        self.assertEqual(cone, [shadows["softness"] / 2] if shadows["enabled"] else None)
        lights = {key: ours.pop(("main_parameters", key)) for key in
                  ("main_light_alpha", "main_light_beta", "main_light_colour", "main_light_intensity",
                   "main_light_position_relative", "penetrating_lights")}
        self.assertAlmostEqual(lights["main_light_alpha"][0], 135, places=6)  # from (1, 1, 1)
        self.assertAlmostEqual(lights["main_light_beta"][0], math.degrees(math.asin(1 / math.sqrt(3))), places=6)
        self.assertEqual(lights["main_light_colour"], ["ffff", "ffff", "ffff"])
        self.assertEqual(lights["main_light_intensity"], [1.0])
        self.assertEqual(lights["main_light_position_relative"], ["false"])
        self.assertEqual(lights["penetrating_lights"], ["false"])
        # The hand-made file kept Mandelbulber2's sky-blue background; ours is the timeline's black.
        background = {key: ours.pop(("main_parameters", key)) for key in
                      ("background_3_colors_enable", "background_color_1", "background_color_2", "background_color_3")}
        self.assertEqual(background, {"background_3_colors_enable": ["true"], "background_color_1": ["0000"] * 3,
                                      "background_color_2": ["0000"] * 3, "background_color_3": ["0000"] * 3})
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
        done, path = self.generate(SCENE, "--ao-rays", out="rays.fract")
        self.assertEqual(done.returncode, 0, done.stderr)
        entries = parse_fract(path)
        self.assertEqual(entries[("main_parameters", "ambient_occlusion_enabled")], ["true"])
        self.assertEqual(entries[("main_parameters", "ambient_occlusion_mode")], [0.0])
        done, _ = self.generate(SCENE, "--ssao", "--ao-rays", out="both.fract")
        self.assertEqual(done.returncode, 2)

    def with_lights(self, lights, name="lights.yaml"):
        """devils-axis.yaml with `lights` (YAML text) for its light."""
        with open(SCENE) as f:
            text = f.read()
        self.assertIn(LIGHT, text)
        timeline = os.path.join(self.dir.name, name)
        with open(timeline, "w") as f:
            f.write(text.replace(LIGHT, lights))
        return timeline

    def test_shadows_off(self):
        done, path = self.generate(self.with_lights("light: {direction: [-1, -1, -1], shadows: false}\n"))
        self.assertEqual(done.returncode, 0, done.stderr)
        entries = parse_fract(path)
        self.assertEqual(entries[("main_parameters", "shadows_enabled")], ["false"])
        self.assertEqual(entries[("main_parameters", "penetrating_lights")], ["false"])
        self.assertNotIn(("main_parameters", "shadows_cone_angle"), entries)
        self.assertFalse([key for _, key in entries if key.startswith("aux_light")])

    def test_shadows_one_light(self):
        done, path = self.generate(SHADOWS)
        self.assertEqual(done.returncode, 0, done.stderr)
        entries = parse_fract(path)
        self.assertEqual(entries[("main_parameters", "shadows_enabled")], ["true"])
        # Mandelbulber2's soft range is tan(cone angle), ours tan(softness / 2): half our 2 degrees.
        self.assertEqual(entries[("main_parameters", "shadows_cone_angle")], [1.0])
        self.assertEqual(entries[("main_parameters", "penetrating_lights")], ["false"])
        self.assertEqual(entries[("main_parameters", "main_light_alpha")], [135.0])
        self.assertFalse([key for _, key in entries if key.startswith("aux_light")])
        done, path = self.generate(SHADOWS, "--set", "light.shadows.softness=5", out="softer.fract")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(parse_fract(path)[("main_parameters", "shadows_cone_angle")], [2.5])

    def test_shadows_two_lights(self):
        done, path = self.generate(SHADOWS_2)
        self.assertEqual(done.returncode, 0, done.stderr)
        entries = parse_fract(path)
        main = {key: value for (section, key), value in entries.items() if section == "main_parameters"}
        self.assertEqual(main["shadows_enabled"], ["true"])
        self.assertEqual(main["shadows_cone_angle"], [1.0])
        self.assertEqual(main["penetrating_lights"], ["false"])
        self.assertEqual(main["aux_light_enabled_1"], ["true"])
        self.assertEqual(main["aux_light_position_1"], [1.6, -1.2, 0.3])
        self.assertEqual(main["aux_light_colour_1"], ["ffff", "ffff", "ffff"])
        # 2.20 lights an auxiliary light by 100 I / d^2 / 24, ours by I / d^2: our 2 is its 0.48.
        self.assertAlmostEqual(main["aux_light_intensity_1"][0], 0.48, places=9)
        self.assertEqual(main["aux_light_visibility"], [0.0])  # no glowing sprite where it stands
        self.assertEqual(sorted(key for key in main if key.startswith("aux_light")),
                         ["aux_light_colour_1", "aux_light_enabled_1", "aux_light_intensity_1",
                          "aux_light_position_1", "aux_light_visibility"])

    def test_light_directions_and_colours(self):
        # Mandelbulber2 lights along (sin a cos b, -cos a cos b, sin b); ours along minus `direction`.
        timeline = self.with_lights(
            "lights:\n  - {direction: [-1, 0, 0], color: [1, 0.5, 0], intensity: 0.5, shadows: false}\n"
            "  - {position: [0, 0, 2], color: [0.5, 1, 1], shadows: false}\n"
            "  - {position: [1, 2, 3], intensity: 0, shadows: false}\n")
        done, path = self.generate(timeline)
        self.assertEqual(done.returncode, 0, done.stderr)
        entries = parse_fract(path)
        main = {key: value for (section, key), value in entries.items() if section == "main_parameters"}
        self.assertEqual((main["main_light_alpha"], main["main_light_beta"]), ([90.0], [0.0]))
        self.assertEqual(main["main_light_colour"], ["ffff", "8000", "0000"])
        self.assertEqual(main["main_light_intensity"], [0.5])
        self.assertEqual(main["aux_light_colour_1"], ["8000", "ffff", "ffff"])
        self.assertEqual(main["aux_light_intensity_1"], [0.24])
        self.assertEqual(main["aux_light_position_2"], [1.0, 2.0, 3.0])
        self.assertEqual(main["aux_light_intensity_2"], [0.0])
        self.assertEqual(main["shadows_enabled"], ["false"])
        for i, (direction, alpha, beta) in enumerate((("[0, 1, 0]", 0, 0), ("[0, 0, -1]", 0, 90), ("[1, 1, 0]", -45, 0))):
            timeline = self.with_lights("light: {direction: %s}\n" % direction, name="d%d.yaml" % i)
            done, path = self.generate(timeline, out="d%d.fract" % i)
            self.assertEqual(done.returncode, 0, done.stderr)
            entries = parse_fract(path)
            self.assertAlmostEqual(entries[("main_parameters", "main_light_alpha")][0], alpha, places=6, msg=direction)
            self.assertAlmostEqual(entries[("main_parameters", "main_light_beta")][0], beta, places=6, msg=direction)

    def test_refuses_lights_it_cannot_map(self):
        point = "{position: [1.6, -1.2, 0.3], shadows: {enabled: %s, softness: %s}}"
        sun = "{direction: [-1, -1, -1], shadows: {enabled: %s, softness: 2}}"
        cases = [
            ([sun % "false", point % ("true", 2)], "lights[1].shadows: on where light 0's are off: Mandelbulber2 has "
             "one shadows switch (shadows_enabled) for all its lights"),
            ([sun % "true", point % ("false", 2)], "lights[1].shadows: off where light 0's are on: Mandelbulber2 has "
             "one shadows switch (shadows_enabled) for all its lights"),
            ([sun % "true", point % ("true", 2), point % ("true", 4)], "lights[2].shadows.softness: 4 degrees where "
             "light 0's is 2: Mandelbulber2 has one soft-shadow cone (shadows_cone_angle) for all its lights"),
            ([sun % "true", sun % "true"], "lights[1]: a second directional light: Mandelbulber2's auxiliary lights "
             "are point lights"),
            ([point % ("true", 2), point % ("true", 2)], "lights[0]: a point light first: Mandelbulber2's main light "
             "is directional"),
            ([sun % "false"] + [point % ("false", 2)] * 5, "lights: 6 lights; Mandelbulber2 2.20 has a main light and "
             "4 auxiliary lights"),
        ]
        for i, (lights, message) in enumerate(cases):
            with self.subTest(message=message):
                timeline = self.with_lights("lights:\n" + "".join("  - %s\n" % light for light in lights),
                                            name="refused%d.yaml" % i)
                done, path = self.generate(timeline, out="refused%d.fract" % i)
                self.assertEqual(done.returncode, 2)
                self.assertEqual(done.stderr, timeline + ": error: " + message + "\n")
                self.assertFalse(os.path.exists(path))
        # Without shadows a softness is never used: lights may differ in it.
        timeline = self.with_lights("lights:\n  - %s\n  - %s\n" % (sun % "false", point % ("false", 7)))
        done, path = self.generate(timeline)
        self.assertEqual(done.returncode, 0, done.stderr)

    def main_parameters(self, *flags, out="look.fract"):
        done, path = self.generate(SCENE, *flags, out=out)
        self.assertEqual(done.returncode, 0, done.stderr)
        return {key: value for (section, key), value in parse_fract(path).items() if section == "main_parameters"}

    def test_background(self):
        main = self.main_parameters("--set", "background={top: [1, 0.5, 0], bottom: [0, 0.5, 1]}")
        self.assertEqual(main["background_color_1"], ["ffff", "8000", "0000"])  # straight up: our top row
        self.assertEqual(main["background_color_2"], ["8000", "8000", "8000"])  # the horizon: their mean
        self.assertEqual(main["background_color_3"], ["0000", "8000", "ffff"])

    def test_glow(self):
        self.assertEqual(self.main_parameters()["glow_enabled"], ["false"])
        main = self.main_parameters("--set", "glow.enabled=true", "--set", "glow.color=[1, 0.5, 0]",
                                    "--set", "glow.strength=0.25", out="glow.fract")
        self.assertEqual(main["glow_enabled"], ["true"])
        self.assertEqual(main["glow_color_1"], ["ffff", "8000", "0000"])
        self.assertEqual(main["glow_color_2"], ["ffff", "8000", "0000"])
        self.assertEqual(main["glow_intensity"], [1.0])  # our strength x 4

    def test_sky_is_the_light_map_of_the_multi_ray_ao(self):
        main = self.main_parameters("--set", "sky.enabled=true", "--set", "shading.ambient=0.3",
                                    "--set", "sky.top=[1, 1, 1]", "--set", "sky.bottom=[0, 0, 0]", out="sky.fract")
        self.assertEqual(main["ambient_occlusion_enabled"], ["true"])
        self.assertEqual(main["ambient_occlusion_mode"], [0.0])  # multi-ray, though no flag asked for it
        self.assertAlmostEqual(main["ambient_occlusion"][0], 0.6, places=9)  # half its rays escape a face
        (lightmap,) = main["file_lightmap"]
        self.assertEqual(lightmap, os.path.join(self.dir.name, "sky-sky.ppm"))
        with open(lightmap, "rb") as f:
            header = [f.readline() for _ in range(3)]
            pixels = f.read()
        self.assertEqual(header, [b"P6\n", b"8 180\n", b"255\n"])
        self.assertEqual(len(pixels), 8 * 180 * 3)
        row = lambda y: list(pixels[y * 24:y * 24 + 3])
        self.assertEqual(row(0), [0, 0, 0])  # the top row looks straight down: the bottom colour
        self.assertEqual(row(179), [255, 255, 255])
        # The horizon: half of each in linear light, 0.5 encoded as sRGB (188 of 255).
        self.assertEqual(row(90), [188] * 3)
        self.assertEqual(pixels[24 * 90:24 * 91], bytes(row(90)) * 8)  # every column alike
        done, path = self.generate(SCENE, "--set", "sky.enabled=true", "--ssao", out="refused.fract")
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr, SCENE + ": error: sky: Mandelbulber2 lights its ambient by direction only "
                         "with its multi-ray AO, not with --ssao\n")
        self.assertFalse(os.path.exists(path))
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "refused-sky.ppm")))
        # Neither file is replaced: the light map existing stops the settings file too.
        with open(os.path.join(self.dir.name, "again-sky.ppm"), "w") as f:
            f.write("mine\n")
        done, path = self.generate(SCENE, "--set", "sky.enabled=true", out="again.fract")
        self.assertEqual(done.returncode, 2)
        self.assertIn("again-sky.ppm exists (never overwritten)", done.stderr)
        self.assertFalse(os.path.exists(path))

    def test_gradient_through_the_origin_trap(self):
        main = self.main_parameters("--set", "coloring.mode=origin_trap", "--set", "coloring.palette_frequency=2",
                                    "--set", "coloring.palette_offset=1.25", "--set",
                                    "coloring.gradient=[{at: 0.5, color: [1, 0, 0]}, {at: 1, color: [0, 0, 1]}]")
        # A stop at 0 added with the first colour: before the first stop ours is its colour.
        self.assertEqual(main["mat1_surface_color_gradient"], ["0", "ff0000", "5000", "ff0000", "10000", "0000ff"])
        self.assertEqual(main["mat1_surface_gradient_enable"], ["true"])
        self.assertEqual(main["mat1_fractal_coloring_algorithm"], [0.0])  # standard: min |z| over the orbit
        self.assertEqual(main["mat1_fractal_coloring_extra_color_options_false"], ["true"])
        self.assertEqual(main["mat1_fractal_coloring_orbit_trap_scale1"], [1.0])
        self.assertEqual(main["mat1_fractal_coloring_aux_color_scale1"], [0.0])
        self.assertEqual(main["mat1_fractal_coloring_rad_div_de_scale1"], [0.0])
        # Its position min |z| x 1000 / 2560 x speed: our frequency 2 is its speed 5.12.
        self.assertAlmostEqual(main["mat1_coloring_speed"][0], 5.12, places=9)
        self.assertEqual(main["mat1_coloring_palette_offset"], [0.25])
        # Without a gradient, or in orbit_trap, Mandelbulber2 keeps its own colouring.
        self.assertFalse([key for key in self.main_parameters(out="plain.fract") if key.startswith("mat1_")])
        self.assertFalse([key for key in self.main_parameters("--set", "coloring.gradient=fire", out="orbit.fract")
                          if key.startswith("mat1_")])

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

    def test_fracaleido_that_does_not_run(self):
        path = os.path.join(self.dir.name, "out.fract")
        missing = os.path.join(self.dir.name, "no-fracaleido")
        done = subprocess.run([TOOL, SCENE, path, "--fracaleido", missing], capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr, "fract-from-timeline: error: --fracaleido: cannot run %s: No such file or "
                         "directory\n" % missing)
        self.assertFalse(os.path.exists(path))

    def test_bad_resolution_flag(self):
        done, path = self.generate(SCENE, "--resolution", "64by36")
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr, "fract-from-timeline: error: --resolution: expected WxH, got '64by36'\n")
        self.assertFalse(os.path.exists(path))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
