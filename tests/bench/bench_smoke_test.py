#!/usr/bin/env python3
"""A tiny run of tools/bench/run (--quick): its JSON must hold every figure, each sane.

    bench_smoke_test.py SOURCE_DIR FRACALEIDO_BINARY FRACALEIDO_BENCH_BINARY
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE, FRACALEIDO, HARNESS = sys.argv[1:4]
# fracaleido is BUILD/app/fracaleido; tools/bench/run finds both binaries under BUILD.
BUILD = os.path.dirname(os.path.dirname(os.path.abspath(FRACALEIDO)))
GIB = 1024.0 ** 3


def positive(x):
    return isinstance(x, (int, float)) and math.isfinite(x) and x > 0


class QuickRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        path = os.path.join(cls.dir.name, "bench.json")
        cls.done = subprocess.run([os.path.join(SOURCE, "tools", "bench", "run"), "--quick", "--build", BUILD,
                                   "--json", path], capture_output=True, text=True)
        cls.report = None
        if cls.done.returncode == 0:
            with open(path) as f:
                cls.report = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def setUp(self):
        self.assertEqual(self.done.returncode, 0, self.done.stderr[-3000:])

    def test_gpu_figures(self):
        r = self.report
        self.assertTrue(positive(r["peak_flops_per_second"]))
        self.assertEqual([s["scene"] for s in r["gpu"]], ["devils-axis.yaml", "flythrough.yaml"])
        for s in r["gpu"]:
            g = s["gpu_ms"]
            passes = ("cone", "march", "surface", "hbao", "blur", "shade", "copy")
            for key in passes:
                self.assertTrue(positive(g[key]), (s["scene"], key))
            self.assertEqual(g["shadow"], 0, s["scene"])  # no shadows in these scenes
            self.assertAlmostEqual(g["total"], sum(g[k] for k in passes),
                                   delta=0.5 * g["total"])  # a median of sums vs a sum of medians
            self.assertGreaterEqual(s["wall_ms"], 0.5 * g["total"])
            de = s["de_per_frame"]
            pixels = s["width"] * s["height"]
            # Each 4x4 block's cone takes at least one step, shared out among the block's pixels.
            self.assertGreaterEqual(de["march"], pixels / 16)
            self.assertLessEqual(de["hit_samples"], pixels)
            self.assertAlmostEqual(de["normal"], 6 * de["hit_samples"], delta=1e-6 * pixels)
            self.assertAlmostEqual(de["total"], de["march"] + de["normal"] + de["trap"] + de["de_ao"], delta=1)
            self.assertTrue(positive(s["de_per_second"]))
            self.assertTrue(positive(s["flops_per_de"]))
            self.assertAlmostEqual(s["march_flops_per_second"], s["de_per_second"] * s["flops_per_de"],
                                   delta=1e-4 * s["march_flops_per_second"])
            self.assertGreater(s["march_share_of_peak"], 0)
            self.assertGreater(s["marched_block_share"], 0)  # the cone's blocks the march marched
            self.assertLessEqual(s["marched_block_share"], 1.0001)
            # The rays the march's second part marched on: none with two rays an invocation.
            self.assertGreaterEqual(s["continued_ray_share"], 0)
            self.assertLess(s["continued_ray_share"], 0.5)
            self.assertLess(s["march_share_of_peak"], 2)
        self.assertEqual(r["gpu"][0]["flops_per_de"], 655)  # 12 x (3 x 12 + 10 + 8) + 7
        # The DE-alone ceiling of each matched scene, in chains of two, four and eight.
        self.assertEqual([(c["scene"], c["rays"]) for c in r["de_ceilings"]],
                         [("devils-axis.yaml", 2), ("devils-axis.yaml", 4), ("devils-axis.yaml", 8)])
        for c in r["de_ceilings"]:
            self.assertEqual(c["flops_per_de"], 655)
            self.assertAlmostEqual(c["flops_per_second"], c["de_per_second"] * c["flops_per_de"],
                                   delta=1e-4 * c["flops_per_second"])
            self.assertAlmostEqual(c["share_of_peak"], c["flops_per_second"] / r["peak_flops_per_second"], delta=1e-4)
            self.assertGreater(c["share_of_peak"], 0)

    def test_mandelbulber_comparison(self):
        (m,) = self.report["mandelbulber2"]
        for key in ("fracaleido_s", "fracaleido_after_mandelbulber2_s", "mandelbulber2_ao_off_s", "mandelbulber2_ssao_s",
                    "ratio_ssao", "ratio_ao_off"):
            self.assertTrue(positive(m[key]), key)
        self.assertAlmostEqual(m["ratio_ssao"], m["mandelbulber2_ssao_s"] / m["fracaleido_s"], places=9)

    def test_start_memory_animation(self):
        r = self.report
        self.assertTrue(positive(r["start"]["cold_s"]) and positive(r["start"]["warm_s"]))
        first = r["start"]["animation"]
        self.assertTrue(positive(first["cold_first_frame_s"]) and positive(first["warm_first_frame_s"]))
        # The target is the time to the first written frame of `render`, not the whole `still` process.
        target = next(t for t in r["targets"] if t["key"] == "warm_first_frame_s")
        self.assertEqual(target["value"], first["warm_first_frame_s"])
        (memory,) = r["peak_memory_bytes"].values()
        self.assertGreater(memory, 16 * 2 ** 20)  # a Vulkan process with its libraries
        self.assertLess(memory, 8 * GIB)
        a = r["animation"]
        self.assertEqual(a["frames"], 24)
        self.assertTrue(positive(a["end_to_end_s"]) and positive(a["pure_render_s"]))
        self.assertAlmostEqual(a["ratio"], a["end_to_end_s"] / a["pure_render_s"], places=9)

    def test_camera(self):
        camera = self.report["animation"]["camera"]
        flicker = camera["flicker"]
        self.assertEqual([row["samples"] for row in flicker["rows"]], [1, 4])
        for row in flicker["rows"]:
            self.assertTrue(positive(row["flicker_rms"]) and positive(row["error_rms"]))
        # More samples are closer to the reference and flicker less.
        self.assertLess(flicker["rows"][1]["error_rms"], flicker["rows"][0]["error_rms"])
        self.assertLess(flicker["rows"][1]["flicker_rms"], flicker["rows"][0]["flicker_rms"])
        self.assertEqual([row["mode"] for row in camera["cost"]["rows"]],
                         ["pinhole", "lens", "shutter", "lens and shutter"])
        for row in camera["cost"]["rows"]:
            self.assertTrue(positive(row["render_s"]), row["mode"])
        self.assertIn("temporal flicker (slow-orbit", self.done.stdout)

    def test_targets(self):
        keys = [t["key"] for t in self.report["targets"]]
        self.assertEqual(keys, ["mandelbulber2_ratio", "march_share_of_peak", "warm_first_frame_s", "peak_memory_4k_gib"])
        for t in self.report["targets"]:
            self.assertIn(t["result"], ("PASS", "FAIL"))
            ok = t["value"] >= t["limit"] if t["op"] == ">=" else t["value"] <= t["limit"]
            self.assertEqual(t["result"], "PASS" if ok else "FAIL", t["key"])
        self.assertIn("| target | value | limit | result |", self.done.stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
