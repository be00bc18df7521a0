#!/usr/bin/env python3
"""The classic fractals' operator lists against Mandelbulber2's own formulas (menger_sponge,
mandelbox, at scale 2 and -1.5): the hit masks of both renders agree from three views each
(tools/bench/mandelbulber-shapes, IoU >= 0.95 at a small size), and the tool's refusals.

    mandelbulber_shapes_test.py SOURCE_DIR FRACALEIDO_BINARY
"""
import os
import re
import subprocess
import sys
import unittest

SOURCE, FRACALEIDO = sys.argv[1], sys.argv[2]
TOOL = os.path.join(SOURCE, "tools", "bench", "mandelbulber-shapes")
MIN_IOU = 0.95


def shapes(timeline, *flags):
    return subprocess.run([sys.executable, TOOL, os.path.join(SOURCE, "timelines", timeline), "--resolution",
                           "160x90", "--min-iou", str(MIN_IOU), "--fracaleido", FRACALEIDO, *flags],
                          capture_output=True, text=True)


class MandelbulberShapes(unittest.TestCase):
    def expect_agreement(self, done, views):
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        ious = [float(x) for x in re.findall(r"IoU ([0-9.]+)", done.stdout)]
        self.assertEqual(len(ious), views, done.stdout)
        for iou in ious:
            self.assertGreaterEqual(iou, MIN_IOU, done.stdout)
        # Both masks hold real shapes, not two empty frames agreeing.
        for ours in re.findall(r"hits: ours ([0-9.]+)", done.stdout):
            self.assertGreater(float(ours), 0.02, done.stdout)

    def test_menger_sponge(self):
        self.expect_agreement(shapes("menger-sponge.yaml", "--view", "2.0,1.5,2.6", "--view", "0.3,0.4,3.2",
                                     "--view=-2.2,2.4,-1.3"), 3)

    def test_mandelbox_scale_2(self):
        self.expect_agreement(shapes("mandelbox.yaml", "--view", "11,8,16", "--view", "0,4,21", "--view=-9,12,-8"), 3)

    def test_mandelbox_scale_minus_1_5(self):
        self.expect_agreement(shapes("mandelbox.yaml", "--set", "fractal.scale=-1.5", "--view", "3,2.5,5",
                                     "--view=-1.5,4,-3.5", "--view", "0.5,-1,5"), 3)

    def test_refuses_a_bad_view(self):
        done = shapes("menger-sponge.yaml", "--view", "1,2")
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr, "mandelbulber-shapes: error: --view: expected X,Y,Z, got '1,2'\n")

    def test_a_low_iou_fails(self):
        # Our sponge against Mandelbulber2's seen from elsewhere would not do; here: the same view
        # with a threshold no two renders meet.
        done = subprocess.run([sys.executable, TOOL, os.path.join(SOURCE, "timelines", "menger-sponge.yaml"),
                               "--resolution", "64x36", "--min-iou", "1.01", "--fracaleido", FRACALEIDO],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn("BELOW 1.01", done.stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
