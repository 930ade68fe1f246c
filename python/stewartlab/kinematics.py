"""Where the platform's joints are for a pose: what a drawing or an animation of the platform
needs from a results file's /model and a pose q = (X, Y, Z, alpha, beta, gamma).

The angles are body-fixed X-Y-Z Euler angles (rad), as everywhere in stewartlab; the rotation is
SciPy's (intrinsic "XYZ"). tests/python/test_results_reader.py checks that the leg lengths this
gives equal those the simulation logged."""
import numpy as np
from scipy.spatial.transform import Rotation


def top_joints(model, q):
    """The top joints p + R(angles) a_i in the base frame (m): shape (6, 3) for one pose,
    (samples, 6, 3) for poses of shape (samples, 6)."""
    q = np.asarray(q, dtype=float)
    poses = q.reshape(-1, 6)
    rotation = Rotation.from_euler("XYZ", poses[:, 3:])
    joints = np.stack([rotation.apply(a) for a in model.top_points], axis=1)
    joints = joints + poses[:, None, :3]
    return joints[0] if q.ndim == 1 else joints


def leg_lengths(model, q):
    """|top joint - base joint| of each leg (m), shape (..., 6)."""
    return np.linalg.norm(top_joints(model, q) - model.base_points, axis=-1)
