"""MediaPipe Objectron's results -> fleet_mapping/BoxDetection's fields, and finding Objectron's model files.

Pure Python (no ROS, no MediaPipe, no numpy) so that it is tested without them. Objectron gives per object 9
landmarks in its order (0 the centre, 1..8 the corners: docs/infrastructure.md): landmarks_2d normalised to the
image (x right, y down, 0..1) and landmarks_3d in its camera frame (x right, y up, z towards the viewer). The
message wants pixels, the normalised values and the 3D points in the optical frame (x right, y down, z forward).
"""
import math
import os

KEYPOINTS = 9
# MediaPipe's legacy Objectron solution: the 2D detector every model needs, and one 3D box model per class.
DETECTOR_MODEL = 'object_detection_ssd_mobilenetv2_oidv4_fp16.tflite'
BOX_MODELS = {
    'Shoe': 'object_detection_3d_sneakers.tflite',
    'Chair': 'object_detection_3d_chair.tflite',
    'Cup': 'object_detection_3d_cup.tflite',
    'Camera': 'object_detection_3d_camera.tflite',
}
MODEL_URL = 'https://storage.googleapis.com/mediapipe-assets/'


class ModelNotFound(RuntimeError):
    pass


def _points(landmarks, dims):
    """(x, y[, z]) tuples from a MediaPipe landmark list (.landmark[i].x ...) or a list of tuples."""
    items = landmarks.landmark if hasattr(landmarks, 'landmark') else landmarks
    out = []
    for p in items:
        out.append(tuple(getattr(p, a) for a in 'xyz'[:dims]) if hasattr(p, 'x') else tuple(p[:dims]))
    return out


def _check(points, what):
    if len(points) != KEYPOINTS:
        raise ValueError('%s: %d landmarks, Objectron gives 9' % (what, len(points)))
    for i, p in enumerate(points):
        if not all(math.isfinite(v) for v in p):
            raise ValueError('%s: landmark %d is not finite' % (what, i))


def box_detection_fields(landmarks_2d, width, height, landmarks_3d=None):
    """dict of u, v, u_normalized, v_normalized, keypoints_3d (list of (x, y, z), optical frame); ValueError why."""
    if width <= 0 or height <= 0:
        raise ValueError('image size %dx%d' % (width, height))
    flat = _points(landmarks_2d, 2)
    _check(flat, 'landmarks_2d')
    fields = {
        'u_normalized': [x for x, _ in flat], 'v_normalized': [y for _, y in flat],
        'u': [x * width for x, _ in flat], 'v': [y * height for _, y in flat], 'keypoints_3d': [],
    }
    if landmarks_3d is not None:
        solid = _points(landmarks_3d, 3)
        _check(solid, 'landmarks_3d')
        fields['keypoints_3d'] = [(x, -y, -z) for x, y, z in solid]  # y up, z back -> y down, z forward
    return fields


def find_models(model_dir, model_name):
    """Paths of the detector and the box model for model_name in model_dir; ModelNotFound says what is missing."""
    if model_name not in BOX_MODELS:
        raise ModelNotFound('unknown Objectron model %r (one of %s)' % (model_name, ', '.join(sorted(BOX_MODELS))))
    wanted = [DETECTOR_MODEL, BOX_MODELS[model_name]]
    missing = [f for f in wanted if not os.path.isfile(os.path.join(model_dir, f))]
    if missing:
        raise ModelNotFound('no Objectron model found in %s: missing %s (MediaPipe downloads them from %s<file> at run '
                            'time; fetch them there on a machine with internet and put them in model_dir)'
                            % (model_dir, ', '.join(missing), MODEL_URL))
    return [os.path.join(model_dir, f) for f in wanted]


def install_models(paths, mediapipe_root):
    """Links the model files where MediaPipe looks before it downloads (mediapipe/modules/objectron/)."""
    target_dir = os.path.join(mediapipe_root, 'modules', 'objectron')
    for path in paths:
        target = os.path.join(target_dir, os.path.basename(path))
        if not os.path.exists(target):
            os.symlink(os.path.abspath(path), target)
