"""Pose errors (the paper's per-axis errors, geodesic error, BOP's ADD, ADD-S, MSSD, MSPD) and label-image IoUs.

All poses are ``T_cam_obj`` (4, 4) in metres. Symmetries are given as a stack of
object-frame transforms ``S`` (K, 4, 4), identity included, such that the object
posed at ``T @ S[k]`` looks identical to the object posed at ``T``
(see :meth:`c2f_pose_ros.products.Product.symmetry_transforms`). Scores that honour
symmetries take the minimum over them, as BOP does (Hodan et al., ECCV 2020).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import euler_xyz_from_matrix, geodesic_angle, transform_points

_IDENTITY = np.eye(4)[None]


def class_ious(pred: np.ndarray, gt: np.ndarray, num_classes: int) -> tuple[np.ndarray, np.ndarray]:
    """``(ious, unions)``, each (num_classes - 1,), of the surface classes 1..C-1 of label images.

    Intersections and unions are summed over every pixel of ``pred`` and ``gt`` (any equal
    shapes: one image or a set); the IoU of a class with an empty union is 0 (select by ``unions``).
    """
    pred = np.asarray(pred, np.int64).ravel()
    gt = np.asarray(gt, np.int64).ravel()
    inter = np.bincount(gt[pred == gt], minlength=num_classes)[1:num_classes]
    unions = (np.bincount(pred, minlength=num_classes) + np.bincount(gt, minlength=num_classes))[1:num_classes] - inter
    return np.where(unions > 0, inter / np.maximum(unions, 1), 0.0), unions


def _syms(symmetries) -> np.ndarray:
    if symmetries is None:
        return _IDENTITY
    S = np.asarray(symmetries, dtype=np.float64)
    if S.ndim != 3 or S.shape[1:] != (4, 4):
        raise ValueError(f"symmetries must have shape (K, 4, 4), got {S.shape}")
    return S


def closest_symmetric_pose(T_est: np.ndarray, T_gt: np.ndarray, symmetries=None) -> np.ndarray:
    """The ground-truth pose ``T_gt @ S[k]`` nearest in rotation to ``T_est`` (4, 4)."""
    S = _syms(symmetries)
    cands = T_gt[None] @ S
    k = int(np.argmin(geodesic_angle(cands[:, :3, :3], np.broadcast_to(T_est[:3, :3], (len(S), 3, 3)))))
    return cands[k]


def rotation_error_deg(T_est: np.ndarray, T_gt: np.ndarray, symmetries=None) -> float:
    """Geodesic rotation error in degrees, minimised over the symmetries."""
    T = closest_symmetric_pose(T_est, T_gt, symmetries)
    return float(np.degrees(geodesic_angle(T_est[:3, :3], T[:3, :3])))


def per_axis_errors(T_est: np.ndarray, T_gt: np.ndarray, symmetries=None) -> dict[str, float]:
    """The paper's Table III errors: per-axis Euler-angle (deg) and translation (mm) errors.

    The rotation error ``R_est R_gt^T`` (in the camera frame) is converted to x-y-z Euler angles
    (roll, pitch, yaw about the camera's axes), each taken as its absolute value. Differencing the
    two poses' own Euler angles instead blows up near their gimbal lock (pitch near +-90 deg): a cup
    soup estimate 7.0 deg off scored 91 deg about x and 92 deg about z that way (session 8). The two
    agree for an error about one camera axis. With symmetries, the ground truth is first replaced
    by its symmetric equivalent closest to the estimate, so a rotation the product cannot show is
    not counted.

    Returns:
        ``{"rx_deg", "ry_deg", "rz_deg", "tx_mm", "ty_mm", "tz_mm"}``, all non-negative.
    """
    T = closest_symmetric_pose(T_est, T_gt, symmetries)
    d = np.abs(np.degrees(euler_xyz_from_matrix(T_est[:3, :3] @ T[:3, :3].T)))
    dt = np.abs(T_est[:3, 3] - T[:3, 3]) * 1000.0
    return {
        "rx_deg": float(d[0]),
        "ry_deg": float(d[1]),
        "rz_deg": float(d[2]),
        "tx_mm": float(dt[0]),
        "ty_mm": float(dt[1]),
        "tz_mm": float(dt[2]),
    }


def add(T_est: np.ndarray, T_gt: np.ndarray, points_obj: np.ndarray) -> float:
    """ADD: mean distance (m) between model points under both poses (Hinterstoisser 2012)."""
    pe = transform_points(T_est, points_obj)
    pg = transform_points(T_gt, points_obj)
    return float(np.linalg.norm(pe - pg, axis=-1).mean())


def add_s(T_est: np.ndarray, T_gt: np.ndarray, points_obj: np.ndarray) -> float:
    """ADD-S: mean distance (m) from each GT model point to the closest estimated one."""
    from scipy.spatial import cKDTree

    pe = transform_points(T_est, points_obj)
    pg = transform_points(T_gt, points_obj)
    d, _ = cKDTree(pe).query(pg, k=1)
    return float(d.mean())


def mssd(T_est: np.ndarray, T_gt: np.ndarray, points_obj: np.ndarray, symmetries=None) -> float:
    """MSSD: max vertex distance (m), minimised over the symmetries (BOP)."""
    S = _syms(symmetries)
    pe = transform_points(T_est, points_obj)
    best = np.inf
    for Sk in S:
        pg = transform_points(T_gt @ Sk, points_obj)
        best = min(best, float(np.linalg.norm(pe - pg, axis=-1).max()))
    return best


def mspd(T_est: np.ndarray, T_gt: np.ndarray, points_obj: np.ndarray, camera: PinholeCamera, symmetries=None) -> float:
    """MSPD: max projected vertex distance (px) in ``camera``, minimised over the symmetries (BOP)."""
    S = _syms(symmetries)
    ue = camera.project(transform_points(T_est, points_obj))
    best = np.inf
    for Sk in S:
        ug = camera.project(transform_points(T_gt @ Sk, points_obj))
        best = min(best, float(np.nanmax(np.linalg.norm(ue - ug, axis=-1))))
    return best


@dataclass(frozen=True)
class PoseScores:
    """Every error of one estimate (degrees, millimetres, pixels)."""

    rx_deg: float
    ry_deg: float
    rz_deg: float
    tx_mm: float
    ty_mm: float
    tz_mm: float
    rot_deg: float
    add_mm: float
    adds_mm: float
    mssd_mm: float
    mspd_px: float


def score_pose(
    T_est: np.ndarray,
    T_gt: np.ndarray,
    points_obj: np.ndarray,
    camera: PinholeCamera,
    symmetries=None,
) -> PoseScores:
    """All errors of one estimate against the ground truth (symmetry-aware where defined)."""
    axes = per_axis_errors(T_est, T_gt, symmetries)
    return PoseScores(
        **axes,
        rot_deg=rotation_error_deg(T_est, T_gt, symmetries),
        add_mm=add(T_est, T_gt, points_obj) * 1000.0,
        adds_mm=add_s(T_est, T_gt, points_obj) * 1000.0,
        mssd_mm=mssd(T_est, T_gt, points_obj, symmetries) * 1000.0,
        mspd_px=mspd(T_est, T_gt, points_obj, camera, symmetries),
    )
