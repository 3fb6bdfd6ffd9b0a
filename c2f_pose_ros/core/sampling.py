"""Random poses of a product in the picking area, as the camera sees them.

The picking area is a box in the camera optical frame (metres) over a table whose
upward normal, seen from the camera, is ``table_up_cam``. Half of a realistic test set
lies *resting*: a stable face of the product on the table and a random yaw about the
table normal, as products lie in a real cell; the rest are *free* (uniform on SO(3)),
which covers products held, tilted against others or lying on a tray's rim.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from c2f_pose_ros.core.geometry import look_at_rotation, make_transform, random_rotations, rotation_about


@dataclass(frozen=True)
class PickingArea:
    """Where products lie, in the camera optical frame.

    Attributes:
        x_range_m: lateral range of the object centre (camera x, right), metres.
        y_range_m: lateral range of the object centre (camera y, down), metres.
        z_range_m: depth range of the object centre (camera z, forward), metres.
        table_up_cam: unit upward table normal in the camera frame. The default is a
            camera looking down at the table, tilted 20 deg forward.
        resting_fraction: share of :meth:`sample` poses resting on a stable face.
    """

    x_range_m: tuple[float, float] = (-0.05, 0.05)
    y_range_m: tuple[float, float] = (-0.05, 0.05)
    z_range_m: tuple[float, float] = (0.38, 0.55)
    table_up_cam: tuple[float, float, float] = field(
        default=(0.0, -float(np.sin(np.radians(20.0))), -float(np.cos(np.radians(20.0))))
    )
    resting_fraction: float = 0.5

    def __post_init__(self) -> None:
        for name in ("x_range_m", "y_range_m", "z_range_m"):
            lo, hi = getattr(self, name)
            if not lo <= hi:
                raise ValueError(f"{name} must be (low, high) with low <= high, got {(lo, hi)}")
        if self.z_range_m[0] <= 0.05:
            raise ValueError(f"z_range_m must stay in front of the camera (> 0.05 m), got {self.z_range_m}")
        if not 0.0 <= self.resting_fraction <= 1.0:
            raise ValueError(f"resting_fraction must be in [0, 1], got {self.resting_fraction}")
        if abs(np.linalg.norm(self.table_up_cam) - 1.0) > 1e-6:
            raise ValueError(f"table_up_cam must be a unit vector, got {self.table_up_cam}")

    def sample_translations(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """(n, 3) object centres uniform in the box, metres."""
        lo = np.array([self.x_range_m[0], self.y_range_m[0], self.z_range_m[0]])
        hi = np.array([self.x_range_m[1], self.y_range_m[1], self.z_range_m[1]])
        return lo + (hi - lo) * rng.random((n, 3))

    def sample_free(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """(n, 4, 4) ``T_cam_obj`` with rotations uniform on SO(3)."""
        return make_transform(random_rotations(n, rng), self.sample_translations(n, rng))

    def sample_resting(self, n: int, rng: np.random.Generator, resting_normals_obj) -> np.ndarray:
        """(n, 4, 4) ``T_cam_obj`` resting on a random stable face with a random yaw.

        Args:
            resting_normals_obj: (K, 3) outward object-frame normals of the faces the product
                can rest on (the face that touches the table points down).
        """
        normals = np.asarray(resting_normals_obj, dtype=np.float64).reshape(-1, 3)
        if len(normals) == 0:
            raise ValueError("the product declares no resting faces")
        up = np.asarray(self.table_up_cam, dtype=np.float64)
        out = np.empty((n, 4, 4))
        t = self.sample_translations(n, rng)
        for i in range(n):
            nrm = normals[rng.integers(len(normals))]
            nrm = nrm / np.linalg.norm(nrm)
            # look_at_rotation(-n)^T maps -n to +z, so the resting normal points down (-z).
            R_rest_obj = look_at_rotation(-nrm).T
            yaw = rotation_about([0.0, 0.0, 1.0], rng.uniform(0.0, 2.0 * np.pi))
            # R_cam_table: the table frame's +z is the table's up normal.
            R_cam_table = look_at_rotation(up)
            out[i] = make_transform(R_cam_table @ yaw @ R_rest_obj, t[i])
        return out

    def sample(self, n: int, rng: np.random.Generator, resting_normals_obj=None) -> np.ndarray:
        """(n, 4, 4) ``T_cam_obj``: ``resting_fraction`` resting, the rest free (first resting)."""
        n_rest = int(round(n * self.resting_fraction)) if resting_normals_obj is not None else 0
        parts = []
        if n_rest:
            parts.append(self.sample_resting(n_rest, rng, resting_normals_obj))
        if n - n_rest:
            parts.append(self.sample_free(n - n_rest, rng))
        return np.concatenate(parts, axis=0)
