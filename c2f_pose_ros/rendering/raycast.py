"""Label, depth and surface rendering by ray casting (trimesh + embreex).

The BVH of each product is built once in the object frame; a pose moves the rays, not
the mesh. Only pixels inside the projection of the mesh's bounding box are cast, which
is what makes a 320x320 label image cost a few milliseconds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import invert_transform, transform_points
from c2f_pose_ros.products.model import Product


@dataclass(frozen=True)
class RayHits:
    """What the rays through an image hit.

    Attributes:
        face: (H, W) int32 face index, -1 where nothing was hit.
        depth_m: (H, W) float32 depth along the optical axis, 0 where nothing was hit.
        points_obj: (N, 3) hit points in the object frame for the N hit pixels (row-major
            order of ``face >= 0``).
    """

    face: np.ndarray
    depth_m: np.ndarray
    points_obj: np.ndarray

    @property
    def mask(self) -> np.ndarray:
        """(H, W) bool, True where the object was hit."""
        return self.face >= 0


class MeshRaycaster:
    """Casts camera rays at one mesh posed by ``T_cam_obj``."""

    def __init__(self, mesh: trimesh.Trimesh) -> None:
        self.mesh = mesh
        if trimesh.ray.has_embree:
            self._rays = trimesh.ray.ray_pyembree.RayMeshIntersector(mesh, scale_to_box=False)
        else:  # pragma: no cover - embreex is a pinned dependency
            self._rays = trimesh.ray.ray_triangle.RayMeshIntersector(mesh)
        self._corners = trimesh.bounds.corners(mesh.bounds)
        self._normals = np.asarray(mesh.face_normals, dtype=np.float64)
        self._plane_d = np.einsum("ij,ij->i", self._normals, mesh.triangles[:, 0])

    def pixel_box(self, T_cam_obj: np.ndarray, camera: PinholeCamera, margin_px: int = 1) -> tuple[int, int, int, int] | None:
        """``(u0, v0, u1, v1)`` (exclusive end) of the pixels the object can cover, or None if none.

        The whole image is returned when a bounding-box corner is behind the camera.
        """
        corners = transform_points(T_cam_obj, self._corners)
        if np.any(corners[:, 2] <= 1e-6):
            return (0, 0, camera.width, camera.height)
        uv = camera.project(corners)
        u0 = max(int(np.floor(uv[:, 0].min())) - margin_px, 0)
        v0 = max(int(np.floor(uv[:, 1].min())) - margin_px, 0)
        u1 = min(int(np.ceil(uv[:, 0].max())) + margin_px + 1, camera.width)
        v1 = min(int(np.ceil(uv[:, 1].max())) + margin_px + 1, camera.height)
        if u0 >= u1 or v0 >= v1:
            return None
        return (u0, v0, u1, v1)

    def cast(self, T_cam_obj: np.ndarray, camera: PinholeCamera) -> RayHits:
        """Cast one ray through every pixel centre that can see the object."""
        T_cam_obj = np.asarray(T_cam_obj, dtype=np.float64)
        if T_cam_obj.shape != (4, 4) or not np.all(np.isfinite(T_cam_obj)):
            raise ValueError(f"T_cam_obj must be a finite (4, 4) transform, got shape {T_cam_obj.shape}")
        face = np.full((camera.height, camera.width), -1, dtype=np.int32)
        depth = np.zeros((camera.height, camera.width), dtype=np.float32)
        box = self.pixel_box(T_cam_obj, camera)
        if box is None:
            return RayHits(face, depth, np.zeros((0, 3)))
        u0, v0, u1, v1 = box
        vv, uu = np.mgrid[v0:v1, u0:u1]
        dirs_cam = camera.pixel_rays(uu.ravel().astype(np.float64), vv.ravel().astype(np.float64))
        T_obj_cam = invert_transform(T_cam_obj)
        R = T_obj_cam[:3, :3]
        origin = T_obj_cam[:3, 3]
        dirs = dirs_cam @ R.T
        origins = np.broadcast_to(origin, dirs.shape)
        tri = self._rays.intersects_first(origins, dirs)
        hit = tri >= 0
        # Ray parameter s on the hit face's plane; with z = 1 camera rays, s is the depth.
        n = self._normals[tri[hit]]
        s = (self._plane_d[tri[hit]] - n @ origin) / np.einsum("ij,ij->i", n, dirs[hit])
        sub_face = np.full(tri.shape, -1, dtype=np.int32)
        sub_face[hit] = tri[hit]
        sub_depth = np.zeros(tri.shape, dtype=np.float32)
        sub_depth[hit] = s
        face[v0:v1, u0:u1] = sub_face.reshape(vv.shape)
        depth[v0:v1, u0:u1] = sub_depth.reshape(vv.shape)
        # All hits lie in the box, so the box's row-major order is the image's.
        return RayHits(face, depth, origin + dirs[hit] * s[:, None])


@dataclass(frozen=True)
class LabelRender:
    """A rendered surface-label image.

    Attributes:
        labels: (H, W) uint8 class ids, 0 = background.
        depth_m: (H, W) float32 depth along the optical axis in metres, 0 = background.
        face: (H, W) int32 face index, -1 = background.
    """

    labels: np.ndarray
    depth_m: np.ndarray
    face: np.ndarray


class LabelRenderer:
    """Renders a product's surface labels and depth for a pose and camera.

    Example:
        >>> r = LabelRenderer(load_product("sandwich"))
        >>> out = r.render(T_cam_obj, camera.square_view(320))
        >>> out.labels.shape
        (320, 320)
    """

    def __init__(self, product: Product) -> None:
        self.product = product
        self.caster = MeshRaycaster(product.mesh)
        # Face id -> class id lookup with a background entry at index -1.
        self._lut = np.concatenate([np.asarray(product.face_labels, dtype=np.uint8), [0]]).astype(np.uint8)

    def render(self, T_cam_obj: np.ndarray, camera: PinholeCamera) -> LabelRender:
        """Render labels and depth of the product at ``T_cam_obj`` seen by ``camera``."""
        hits = self.caster.cast(T_cam_obj, camera)
        return LabelRender(labels=self._lut[hits.face], depth_m=hits.depth_m, face=hits.face)

    def render_labels(self, T_cam_obj: np.ndarray, camera: PinholeCamera) -> np.ndarray:
        """(H, W) uint8 class ids only."""
        return self.render(T_cam_obj, camera).labels


def one_hot(labels: np.ndarray, num_classes: int) -> np.ndarray:
    """(..., H, W) integer class ids -> (..., C, H, W) float32 one-hot.

    Raises:
        ValueError: a label is outside ``[0, num_classes)``.
    """
    labels = np.asarray(labels)
    if labels.size and (labels.min() < 0 or labels.max() >= num_classes):
        raise ValueError(f"labels must be in [0, {num_classes}), got {labels.min()}..{labels.max()}")
    eye = np.eye(num_classes, dtype=np.float32)
    return np.moveaxis(eye[labels], -1, -3)


def colorize(labels: np.ndarray, palette: np.ndarray) -> np.ndarray:
    """(H, W) class ids -> (H, W, 3) uint8 RGB using ``palette`` (C, 3)."""
    return np.asarray(palette, dtype=np.uint8)[np.clip(labels, 0, len(palette) - 1)]
