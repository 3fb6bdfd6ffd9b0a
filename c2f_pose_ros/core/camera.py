"""The pinhole camera: intrinsics, projection, crops and rescaling.

Pixel convention (OpenCV and ``sensor_msgs/CameraInfo``): the centre of pixel ``(u, v)``
(column, row) sits at the continuous coordinate ``(u, v)``; the image spans
``[-0.5, width - 0.5]``. Projection of a point ``(X, Y, Z)`` in the camera optical frame
(x right, y down, z forward, metres) is ``u = fx X / Z + cx``, ``v = fy Y / Z + cy``.

Resizing an image by ``s`` maps a continuous coordinate ``u`` to ``s (u + 0.5) - 0.5``,
so ``fx' = s fx`` and ``cx' = s (cx + 0.5) - 0.5``; cropping at ``(x0, y0)`` shifts
``cx' = cx - x0``. Both are exact, which is what lets the estimator work on a square
320x320 view of a 640x480 camera and report the pose in the native camera.

ROS knows this module in one place only, :meth:`PinholeCamera.from_camera_info`, which
takes any object with CameraInfo's fields (duck-typed, so no ROS import here).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np


@dataclass(frozen=True)
class PinholeCamera:
    """An undistorted pinhole camera.

    Attributes:
        width: image width in pixels.
        height: image height in pixels.
        fx, fy: focal lengths in pixels.
        cx, cy: principal point in pixels (pixel-centre convention above).
    """

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    def __post_init__(self) -> None:
        if self.width <= 0 or self.height <= 0:
            raise ValueError(f"camera size must be positive, got {self.width}x{self.height}")
        if not (self.fx > 0 and self.fy > 0 and np.isfinite(self.fx) and np.isfinite(self.fy)):
            raise ValueError(f"focal lengths must be positive and finite, got fx={self.fx}, fy={self.fy}")
        if not (np.isfinite(self.cx) and np.isfinite(self.cy)):
            raise ValueError(f"principal point must be finite, got cx={self.cx}, cy={self.cy}")

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_K(cls, K, width: int, height: int) -> PinholeCamera:
        """Build from a 3x3 intrinsic matrix (row-major sequence of 9 or a 3x3 array)."""
        K = np.asarray(K, dtype=np.float64).reshape(3, 3)
        if abs(K[0, 1]) > 1e-9:
            raise ValueError(f"skewed intrinsics are not supported (K[0,1]={K[0, 1]})")
        return cls(int(width), int(height), float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2]))

    @classmethod
    def from_camera_info(cls, info, distortion_tol: float = 1e-6) -> PinholeCamera:
        """Build from a ``sensor_msgs/CameraInfo`` (or anything with its fields).

        Uses ``k`` (the raw camera). A non-zero distortion ``d`` is refused: the pipeline
        works on rectified images (publish ``image_rect`` or set ``d`` to zeros), and a
        silently wrong model would give a silently wrong pose.

        Raises:
            ValueError: zero size, a degenerate K, or non-zero distortion.
        """
        d = np.asarray(list(getattr(info, "d", []) or []), dtype=np.float64)
        if d.size and np.max(np.abs(d)) > distortion_tol:
            raise ValueError(
                f"camera_info has non-zero distortion {d.tolist()}; feed rectified images "
                "with zero distortion (e.g. image_proc's image_rect)"
            )
        k = list(info.k)
        if len(k) != 9:
            raise ValueError(f"camera_info.k must have 9 entries, got {len(k)}")
        return cls.from_K(k, int(info.width), int(info.height))

    @classmethod
    def realsense_d435_color(cls, width: int = 640, height: int = 480) -> PinholeCamera:
        """Nominal intrinsics of a RealSense D435(i) colour stream (69 x 42 deg FOV at 16:9).

        The 640x480 mode's typical factory calibration is ``fx = fy ~ 615``; other sizes are
        scaled from 1280x720 (``fx ~ 910``) as the sensor does.
        """
        if width * 3 == height * 4:
            return cls(640, 480, 615.0, 615.0, 319.5, 239.5).resized(width, height)
        if width * 9 == height * 16:
            return cls(1280, 720, 910.0, 910.0, 639.5, 359.5).resized(width, height)
        raise ValueError(f"no nominal D435 colour mode of {width}x{height}; use 4:3 or 16:9")

    # ------------------------------------------------------------------ derived cameras
    @property
    def K(self) -> np.ndarray:
        """(3, 3) intrinsic matrix."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def resized(self, width: int, height: int) -> PinholeCamera:
        """The camera of this image resized to ``width`` x ``height`` (per-axis scale)."""
        sx = width / self.width
        sy = height / self.height
        return PinholeCamera(
            int(width),
            int(height),
            self.fx * sx,
            self.fy * sy,
            sx * (self.cx + 0.5) - 0.5,
            sy * (self.cy + 0.5) - 0.5,
        )

    def cropped(self, x0: int, y0: int, width: int, height: int) -> PinholeCamera:
        """The camera of the sub-image ``[y0:y0+height, x0:x0+width]`` (may extend past the border)."""
        return PinholeCamera(int(width), int(height), self.fx, self.fy, self.cx - x0, self.cy - y0)

    def square_crop_box(self) -> tuple[int, int, int]:
        """``(x0, y0, side)`` of the centred square crop of this image."""
        side = min(self.width, self.height)
        return (self.width - side) // 2, (self.height - side) // 2, side

    def square_view(self, size: int) -> PinholeCamera:
        """The camera of the centred square crop resized to ``size`` x ``size``.

        This is the view the decoder levels (20..320 px) and the segmenter work in; the
        same crop applied to the image is :func:`c2f_pose_ros.core.camera.square_view_image`.
        """
        x0, y0, side = self.square_crop_box()
        return self.cropped(x0, y0, side, side).resized(size, size)

    # ------------------------------------------------------------------ projection
    def project(self, points_cam) -> np.ndarray:
        """Project (..., 3) points in the camera optical frame (metres) to (..., 2) pixels (u, v).

        Points at or behind the camera get NaN.
        """
        p = np.asarray(points_cam, dtype=np.float64)
        if p.shape[-1] != 3:
            raise ValueError(f"points must have shape (..., 3), got {p.shape}")
        z = p[..., 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.where(z > 0, self.fx * p[..., 0] / z + self.cx, np.nan)
            v = np.where(z > 0, self.fy * p[..., 1] / z + self.cy, np.nan)
        return np.stack([u, v], axis=-1)

    def pixel_rays(self, u=None, v=None) -> np.ndarray:
        """Ray directions (..., 3) with ``z = 1`` through pixel coordinates.

        With no arguments, returns the (height, width, 3) grid for every pixel centre.
        """
        if u is None:
            v, u = np.meshgrid(np.arange(self.height, dtype=np.float64), np.arange(self.width, dtype=np.float64), indexing="ij")
        u = np.asarray(u, dtype=np.float64)
        v = np.asarray(v, dtype=np.float64)
        return np.stack([(u - self.cx) / self.fx, (v - self.cy) / self.fy, np.ones_like(u)], axis=-1)

    def with_size(self, width: int, height: int) -> PinholeCamera:
        """Same intrinsics, another canvas size (no rescale); used for padded canvases."""
        return replace(self, width=int(width), height=int(height))


def square_view_image(image: np.ndarray, size: int, interpolation: str = "area") -> np.ndarray:
    """Crop the centred square of an image and resize it to ``size`` x ``size``.

    The pixel geometry matches :meth:`PinholeCamera.square_view` exactly. Label images
    must use ``interpolation="nearest"`` so class ids are not blended.

    Args:
        image: (H, W) or (H, W, C) array.
        size: output side in pixels.
        interpolation: ``"area"`` (images), ``"linear"`` or ``"nearest"`` (labels).
    """
    import cv2

    if image.ndim not in (2, 3):
        raise ValueError(f"image must be (H, W) or (H, W, C), got {image.shape}")
    h, w = image.shape[:2]
    side = min(h, w)
    x0, y0 = (w - side) // 2, (h - side) // 2
    crop = image[y0 : y0 + side, x0 : x0 + side]
    if side == size:
        return np.ascontiguousarray(crop)
    flags = {"area": cv2.INTER_AREA, "linear": cv2.INTER_LINEAR, "nearest": cv2.INTER_NEAREST}[interpolation]
    if interpolation == "nearest":
        # cv2's INTER_NEAREST samples floor(x * side / size); sample pixel centres instead so the
        # labels follow the same geometry as the intrinsics.
        idx = np.clip(np.floor((np.arange(size) + 0.5) * side / size).astype(int), 0, side - 1)
        return np.ascontiguousarray(crop[idx][:, idx])
    return cv2.resize(crop, (size, size), interpolation=flags)
