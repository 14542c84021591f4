"""Objectron's result form -> BoxDetection fields, on results MediaPipe recorded from its Objectron model.

MediaPipe's own test (mediapipe/python/solutions/objectron_test.py, v0.10.9) records the 2D landmarks its shoe
model finds in testdata/shoes.jpg, as [row, column] pixels: those are the real results used here. The image's size
is not recorded there, so the tests normalise them with a size of their own and check the round trip; what is
checked on the real data is Objectron's order as this package reads it (docs/infrastructure.md).
"""
import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'src', 'objectron'))
import objectron_conversion as oc  # noqa: E402

SHOES_ROW_COL = [[[236, 413], [408, 474], [135, 457], [383, 505], [80, 478], [408, 345], [130, 347], [384, 355],
                  [72, 353]],
                 [[241, 206], [411, 279], [131, 280], [392, 249], [78, 252], [412, 155], [140, 178], [396, 105],
                  [89, 137]]]
W, H = 640, 520  # large enough to hold every recorded pixel


class Landmark:  # MediaPipe's landmark_pb2 landmark: .x .y (.z)
    def __init__(self, x, y, z=0.0):
        self.x, self.y, self.z = x, y, z


class LandmarkList:
    def __init__(self, points):
        self.landmark = [Landmark(*p) for p in points]


def recorded(shoe):
    return LandmarkList([(c / W, r / H) for r, c in SHOES_ROW_COL[shoe]])


class ObjectronConversion(unittest.TestCase):
    def test_recorded_shoes_become_pixels_in_objectrons_order(self):
        for shoe in range(2):
            f = oc.box_detection_fields(recorded(shoe), W, H)
            for k, (r, c) in enumerate(SHOES_ROW_COL[shoe]):
                self.assertAlmostEqual(f['u'][k], c, places=9)
                self.assertAlmostEqual(f['v'][k], r, places=9)
                self.assertAlmostEqual(f['u_normalized'][k], c / W, places=12)
            # Objectron's order: 1-4 and 5-8 are its two sides, odd/even its back/front; 1, 2, 5, 6 bottom, 3, 4,
            # 7, 8 top (this package's cornerSigns). In the real results each bottom corner is lower in the image
            # (larger v) than the top corner above it, and the centre lies between the corners.
            for bottom, top in ((1, 3), (2, 4), (5, 7), (6, 8)):
                self.assertGreater(f['v'][bottom], f['v'][top], 'shoe %d corners %d/%d' % (shoe, bottom, top))
            for axis in ('u', 'v'):
                corners = f[axis][1:]
                self.assertTrue(min(corners) < f[axis][0] < max(corners))

    def test_3d_landmarks_go_to_the_optical_frame(self):
        pts = [(0.1 * k, 0.2, -1.0 - k) for k in range(9)]
        f = oc.box_detection_fields(recorded(0), W, H, LandmarkList(pts))
        self.assertEqual(len(f['keypoints_3d']), 9)
        x, y, z = f['keypoints_3d'][3]
        self.assertAlmostEqual(x, 0.3)
        self.assertAlmostEqual(y, -0.2)  # Objectron's y up -> optical y down
        self.assertAlmostEqual(z, 4.0)   # Objectron's camera looks along -z -> optical +z, in front

    def test_bad_results_are_refused_with_a_reason(self):
        bad = recorded(0)
        bad.landmark[4].x = float('nan')
        with self.assertRaisesRegex(ValueError, 'landmark 4 is not finite'):
            oc.box_detection_fields(bad, W, H)
        inf3d = [(0.0, 0.0, -1.0)] * 8 + [(math.inf, 0.0, -1.0)]
        with self.assertRaisesRegex(ValueError, 'landmarks_3d: landmark 8'):
            oc.box_detection_fields(recorded(1), W, H, LandmarkList(inf3d))
        with self.assertRaisesRegex(ValueError, '8 landmarks'):
            oc.box_detection_fields(LandmarkList([(0.5, 0.5)] * 8), W, H)
        with self.assertRaisesRegex(ValueError, 'image size'):
            oc.box_detection_fields(recorded(0), 0, H)

    def test_missing_models_are_named_and_found_ones_linked_where_mediapipe_looks(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaises(oc.ModelNotFound) as e:
                oc.find_models(d, 'Chair')
            self.assertIn('object_detection_3d_chair.tflite', str(e.exception))
            self.assertIn(oc.DETECTOR_MODEL, str(e.exception))
            with self.assertRaisesRegex(oc.ModelNotFound, 'unknown Objectron model'):
                oc.find_models(d, 'Box')
            for f in (oc.DETECTOR_MODEL, oc.BOX_MODELS['Chair']):
                open(os.path.join(d, f), 'wb').close()
            paths = oc.find_models(d, 'Chair')
            root = os.path.join(d, 'mediapipe')
            os.makedirs(os.path.join(root, 'modules', 'objectron'))
            oc.install_models(paths, root)
            oc.install_models(paths, root)  # again: already there
            self.assertTrue(os.path.islink(os.path.join(root, 'modules', 'objectron', oc.BOX_MODELS['Chair'])))


if __name__ == '__main__':
    unittest.main()
