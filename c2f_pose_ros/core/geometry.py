"""Rotations and rigid transforms: the one conversion module of the package.

Conventions (written once, used everywhere):

* Quaternions are ``(..., 4)`` arrays in **XYZW** order, as in ROS
  ``geometry_msgs/Quaternion``. They are unit quaternions; ``q`` and ``-q`` are the
  same rotation.
* A pose ``T_a_b`` is a ``(..., 4, 4)`` homogeneous matrix that maps points expressed
  in frame ``b`` into frame ``a``: ``p_a = T_a_b @ p_b``. So ``T_cam_obj`` maps object
  points into the camera optical frame, and ``T_a_c = T_a_b @ T_b_c``.
* Lengths are metres, angles radians unless a name says ``_deg``.

Every function accepts arbitrary leading batch dimensions and works on NumPy arrays
and on torch tensors alike (the estimator back-propagates through the torch path), so
there is exactly one implementation of each formula.
"""

from __future__ import annotations

from typing import Any

import numpy as np

try:  # torch is a hard dependency of the package, but the geometry stays usable without it.
    import torch
except ImportError:  # pragma: no cover - exercised only in torch-free installs
    torch = None


def _is_torch(x: Any) -> bool:
    return torch is not None and isinstance(x, torch.Tensor)


def _stack(items, axis: int, like):
    if _is_torch(like):
        return torch.stack(items, dim=axis)
    return np.stack(items, axis=axis)


def _check_last(x, n: int, name: str) -> None:
    if x.shape[-1] != n:
        raise ValueError(f"{name} must have shape (..., {n}), got {tuple(x.shape)}")


def quat_normalize(q, eps: float = 1e-12):
    """Return ``q`` scaled to unit norm.

    Args:
        q: (..., 4) quaternion, XYZW.
        eps: floor of the norm, so a zero quaternion does not divide by zero.
    """
    _check_last(q, 4, "q")
    if _is_torch(q):
        return q / q.norm(dim=-1, keepdim=True).clamp_min(eps)
    return q / np.maximum(np.linalg.norm(q, axis=-1, keepdims=True), eps)


def quat_canonical(q):
    """Return the representative of ``q`` with ``w >= 0`` (unique up to w == 0)."""
    _check_last(q, 4, "q")
    if _is_torch(q):
        return torch.where(q[..., 3:4] < 0, -q, q)
    return np.where(q[..., 3:4] < 0, -q, q)


def _quat_outer_to_matrix() -> np.ndarray:
    """(16, 9): the rotation matrix of an XYZW quaternion ``q`` is ``vec(q q^T) @ M / |q|^2`` (the homogeneous form)."""
    M = np.zeros((4, 4, 3, 3))
    x, y, z, w = range(4)
    for (a, b), r, c, v in [
        ((w, w), 0, 0, 1), ((x, x), 0, 0, 1), ((y, y), 0, 0, -1), ((z, z), 0, 0, -1),
        ((w, w), 1, 1, 1), ((x, x), 1, 1, -1), ((y, y), 1, 1, 1), ((z, z), 1, 1, -1),
        ((w, w), 2, 2, 1), ((x, x), 2, 2, -1), ((y, y), 2, 2, -1), ((z, z), 2, 2, 1),
        ((x, y), 0, 1, 2), ((z, w), 0, 1, -2), ((x, z), 0, 2, 2), ((y, w), 0, 2, 2),
        ((x, y), 1, 0, 2), ((z, w), 1, 0, 2), ((y, z), 1, 2, 2), ((x, w), 1, 2, -2),
        ((x, z), 2, 0, 2), ((y, w), 2, 0, -2), ((y, z), 2, 1, 2), ((x, w), 2, 1, 2),
    ]:
        M[a, b, r, c] += v
    return M.reshape(16, 9)


_QUAT_OUTER_TO_MATRIX = _quat_outer_to_matrix()
_QUAT_OUTER_TO_MATRIX_T: dict = {}  # the same as torch tensors, per (dtype, device)


def quat_to_matrix(q, eps: float = 1e-24):
    """Convert quaternions to rotation matrices.

    Any non-zero ``q`` is accepted (the homogeneous form divides by ``|q|^2``, the same as
    normalising first); this is what lets the estimator update ``q`` freely and renormalise.
    One product of ``q q^T`` with a constant matrix: a handful of array operations, where the
    estimator converts and back-propagates through this every iteration.

    Args:
        q: (..., 4) quaternion, XYZW.
        eps: floor of ``|q|^2`` (a zero ``q`` gives the zero matrix, not a division by zero).

    Returns:
        (..., 3, 3) rotation matrix, same array type and dtype as ``q``.
    """
    _check_last(q, 4, "q")
    lead = q.shape[:-1]
    outer = (q[..., :, None] * q[..., None, :]).reshape(*lead, 16)
    if _is_torch(q):
        key = (q.dtype, q.device)
        M = _QUAT_OUTER_TO_MATRIX_T.get(key)
        if M is None:
            with torch.inference_mode(False):  # a normal tensor, which autograd may save, even if made under inference mode
                M = _QUAT_OUTER_TO_MATRIX_T[key] = torch.tensor(_QUAT_OUTER_TO_MATRIX, dtype=q.dtype, device=q.device)
        n2 = (q * q).sum(dim=-1, keepdim=True).clamp_min(eps)
    else:
        M = _QUAT_OUTER_TO_MATRIX.astype(np.result_type(q.dtype, np.float32), copy=False)
        n2 = np.maximum((q * q).sum(axis=-1, keepdims=True), eps)
    return ((outer @ M) / n2).reshape(*lead, 3, 3)


def matrix_to_quat(R):
    """Convert rotation matrices to unit quaternions with ``w >= 0``.

    Uses the numerically stable branch on the largest diagonal term (Shepperd's method),
    so it is exact near 0 and near pi.

    Args:
        R: (..., 3, 3) rotation matrix (NumPy or torch).

    Returns:
        (..., 4) quaternion, XYZW.
    """
    if R.shape[-2:] != (3, 3):
        raise ValueError(f"R must have shape (..., 3, 3), got {tuple(R.shape)}")
    is_t = _is_torch(R)
    Rn = R.detach().cpu().numpy() if is_t else np.asarray(R)
    lead = Rn.shape[:-2]
    m = Rn.reshape(-1, 3, 3).astype(np.float64)
    m00, m01, m02 = m[:, 0, 0], m[:, 0, 1], m[:, 0, 2]
    m10, m11, m12 = m[:, 1, 0], m[:, 1, 1], m[:, 1, 2]
    m20, m21, m22 = m[:, 2, 0], m[:, 2, 1], m[:, 2, 2]
    tr = m00 + m11 + m22
    # One candidate per branch; each is exact where its pivot is the largest.
    cands = np.stack(
        [
            np.stack([1 + m00 - m11 - m22, m01 + m10, m02 + m20, m21 - m12], -1),
            np.stack([m01 + m10, 1 - m00 + m11 - m22, m12 + m21, m02 - m20], -1),
            np.stack([m02 + m20, m12 + m21, 1 - m00 - m11 + m22, m10 - m01], -1),
            np.stack([m21 - m12, m02 - m20, m10 - m01, 1 + tr], -1),
        ],
        1,
    )
    k = np.argmax(np.stack([m00, m11, m22, tr], -1), axis=-1)
    out = cands[np.arange(m.shape[0]), k]
    out = quat_canonical(quat_normalize(out)).reshape(*lead, 4)
    if is_t:
        return torch.as_tensor(out, dtype=R.dtype, device=R.device)
    return out.astype(Rn.dtype if np.issubdtype(Rn.dtype, np.floating) else np.float64)


def quat_multiply(a, b):
    """Hamilton product ``a * b`` (rotation ``b`` first, then ``a``); XYZW in and out."""
    _check_last(a, 4, "a")
    _check_last(b, 4, "b")
    ax, ay, az, aw = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bx, by, bz, bw = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return _stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        -1,
        a,
    )


def quat_conjugate(q):
    """Inverse of a unit quaternion (XYZW)."""
    _check_last(q, 4, "q")
    sign = q.new_tensor([-1.0, -1.0, -1.0, 1.0]) if _is_torch(q) else np.array([-1.0, -1.0, -1.0, 1.0])
    return q * sign


def axis_angle_to_quat(axis, angle_rad):
    """Quaternion (XYZW) of a rotation by ``angle_rad`` about ``axis``.

    Args:
        axis: (..., 3) rotation axis (need not be unit).
        angle_rad: (...) rotation angle in radians.
    """
    axis = np.asarray(axis, dtype=np.float64)
    angle = np.asarray(angle_rad, dtype=np.float64)
    n = axis / np.maximum(np.linalg.norm(axis, axis=-1, keepdims=True), 1e-12)
    half = angle[..., None] / 2.0
    return np.concatenate([n * np.sin(half), np.cos(half)], axis=-1)


def rotation_about(axis, angle_rad) -> np.ndarray:
    """(3, 3) rotation matrix about ``axis`` by ``angle_rad`` (NumPy)."""
    return quat_to_matrix(axis_angle_to_quat(axis, angle_rad))


def matrix_to_rotvec(R) -> np.ndarray:
    """Rotation vector (axis * angle, radians) of (..., 3, 3) rotations (NumPy)."""
    q = matrix_to_quat(np.asarray(R, dtype=np.float64))
    vec = q[..., :3]
    s = np.linalg.norm(vec, axis=-1, keepdims=True)
    angle = 2.0 * np.arctan2(s, q[..., 3:4])
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.where(s > 1e-12, vec / np.maximum(s, 1e-300) * angle, 2.0 * vec)
    return out


def rotvec_to_matrix(rotvec) -> np.ndarray:
    """(..., 3, 3) rotation from rotation vectors (..., 3), radians (NumPy)."""
    rotvec = np.asarray(rotvec, dtype=np.float64)
    angle = np.linalg.norm(rotvec, axis=-1)
    return quat_to_matrix(axis_angle_to_quat(np.where(angle[..., None] > 1e-12, rotvec, [0.0, 0.0, 1.0]), angle))


def make_transform(R, t):
    """Build ``(..., 4, 4)`` transforms from rotations (..., 3, 3) and translations (..., 3)."""
    if _is_torch(R):
        lead = R.shape[:-2]
        T = torch.zeros(*lead, 4, 4, dtype=R.dtype, device=R.device)
        T[..., :3, :3] = R
        T[..., :3, 3] = t
        T[..., 3, 3] = 1.0
        return T
    R = np.asarray(R, dtype=np.float64)
    t = np.asarray(t, dtype=np.float64)
    lead = np.broadcast_shapes(R.shape[:-2], t.shape[:-1])
    T = np.zeros((*lead, 4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = t
    T[..., 3, 3] = 1.0
    return T


def pose_to_transform(q, t):
    """``T_a_b`` (..., 4, 4) from a quaternion (..., 4) XYZW and a translation (..., 3) in metres."""
    return make_transform(quat_to_matrix(q), t)


def transform_to_pose(T):
    """Split ``T_a_b`` (..., 4, 4) into ``(q (..., 4) XYZW with w >= 0, t (..., 3) metres)``."""
    return matrix_to_quat(T[..., :3, :3]), T[..., :3, 3]


def invert_transform(T):
    """Inverse of rigid transforms (..., 4, 4): ``T_b_a`` from ``T_a_b``."""
    R = T[..., :3, :3]
    t = T[..., :3, 3:4]
    Rt = R.transpose(-1, -2) if _is_torch(T) else np.swapaxes(R, -1, -2)
    return make_transform(Rt, (-(Rt @ t))[..., 0])


def transform_points(T, points):
    """Apply ``T_a_b`` (..., 4, 4) to points (..., N, 3) in frame b; returns points in frame a."""
    _check_last(points, 3, "points")
    R = T[..., :3, :3]
    t = T[..., None, :3, 3]
    Rt = R.transpose(-1, -2) if _is_torch(T) else np.swapaxes(R, -1, -2)
    return points @ Rt + t


def look_at_rotation(forward, up_hint=(0.0, -1.0, 0.0)) -> np.ndarray:
    """Rotation ``R_world_cam`` of an optical frame whose +z points along ``forward``.

    The optical frame is x right, y down, z forward (REP 103 ``_optical`` frames). The
    image "up" (-y) is chosen as close as possible to ``up_hint``; a hint parallel to
    ``forward`` falls back to another axis instead of producing NaNs.

    Args:
        forward: (..., 3) viewing direction in the world frame.
        up_hint: (3,) or (..., 3) preferred "image up" direction in the world frame.

    Returns:
        (..., 3, 3) rotation whose columns are the camera x, y, z axes in world coordinates.
    """
    f = np.asarray(forward, dtype=np.float64)
    f = f / np.linalg.norm(f, axis=-1, keepdims=True)
    up = np.broadcast_to(np.asarray(up_hint, dtype=np.float64), f.shape).copy()
    parallel = np.abs(np.sum(up * f, axis=-1)) > 0.999
    up[parallel] = np.array([1.0, 0.0, 0.0]) if f.ndim == 1 else np.array([1.0, 0.0, 0.0])
    still = np.abs(np.sum(up * f, axis=-1)) > 0.999
    up[still] = np.array([0.0, 0.0, 1.0])
    y = -(up - np.sum(up * f, axis=-1, keepdims=True) * f)
    y = y / np.linalg.norm(y, axis=-1, keepdims=True)
    x = np.cross(y, f)
    return np.stack([x, y, f], axis=-1)


def euler_xyz_from_matrix(R) -> np.ndarray:
    """Extrinsic x-y-z (``R = Rz @ Ry @ Rx``) Euler angles in radians, (..., 3).

    This is SciPy's ``Rotation.as_euler('xyz')`` and ROS/tf's roll-pitch-yaw; the paper's
    per-axis rotation errors compare these angles.
    """
    R = np.asarray(R, dtype=np.float64)
    sy = np.clip(-R[..., 2, 0], -1.0, 1.0)
    pitch = np.arcsin(sy)
    gimbal = np.abs(sy) > 1.0 - 1e-9
    roll = np.where(gimbal, 0.0, np.arctan2(R[..., 2, 1], R[..., 2, 2]))
    yaw = np.where(
        gimbal,
        np.arctan2(-R[..., 0, 1], R[..., 1, 1]) * 1.0,
        np.arctan2(R[..., 1, 0], R[..., 0, 0]),
    )
    return np.stack([roll, pitch, yaw], axis=-1)


def matrix_from_euler_xyz(angles_rad) -> np.ndarray:
    """Inverse of :func:`euler_xyz_from_matrix`: (..., 3) roll, pitch, yaw -> (..., 3, 3)."""
    a = np.asarray(angles_rad, dtype=np.float64)
    Rx = rotation_about([1.0, 0.0, 0.0], a[..., 0])
    Ry = rotation_about([0.0, 1.0, 0.0], a[..., 1])
    Rz = rotation_about([0.0, 0.0, 1.0], a[..., 2])
    return Rz @ Ry @ Rx


def random_rotations(n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` rotation matrices (n, 3, 3) uniform on SO(3) (uniform unit quaternions)."""
    q = rng.normal(size=(n, 4))
    return quat_to_matrix(quat_normalize(q))


def sphere_directions(n: int) -> np.ndarray:
    """``n`` unit vectors (n, 3) spread evenly over the sphere (the Fibonacci lattice: each covers an equal area)."""
    i = np.arange(n) + 0.5
    z = 1.0 - 2.0 * i / n
    r = np.sqrt(1.0 - z * z)
    phi = np.pi * (1.0 + 5.0**0.5) * i
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1)


def viewing_rotations(n: int) -> np.ndarray:
    """``n`` rotations ``R_cam_obj`` (n, 3, 3) whose cameras look at the object from ``sphere_directions(n)``:
    ``R^T (0, 0, 1)`` (the optical axis in the object frame) spans the sphere evenly; the turn about
    the axis is :func:`look_at_rotation`'s (every turn is ``Rz(a) R``)."""
    return np.swapaxes(look_at_rotation(sphere_directions(n)), -1, -2)


def geodesic_angle(R_a, R_b):
    """Angle in radians of ``R_a^T R_b`` for (..., 3, 3) rotations, in [0, pi].

    ``atan2(sin, cos)`` from the skew and the trace of ``R_a^T R_b``: exact to rounding at every
    angle, where ``arccos`` of the trace alone turns a rounding error of 1e-16 near 0 into 1e-8 rad.
    """
    if _is_torch(R_a):
        A = R_a.transpose(-1, -2) @ R_b
        w = torch.stack([A[..., 2, 1] - A[..., 1, 2], A[..., 0, 2] - A[..., 2, 0], A[..., 1, 0] - A[..., 0, 1]], dim=-1)
        return torch.atan2(w.norm(dim=-1) / 2, (A.diagonal(dim1=-2, dim2=-1).sum(-1) - 1) / 2)
    A = np.swapaxes(R_a, -1, -2) @ R_b
    w = np.stack([A[..., 2, 1] - A[..., 1, 2], A[..., 0, 2] - A[..., 2, 0], A[..., 1, 0] - A[..., 0, 1]], axis=-1)
    return np.arctan2(np.linalg.norm(w, axis=-1) / 2, (np.trace(A, axis1=-2, axis2=-1) - 1.0) / 2)
