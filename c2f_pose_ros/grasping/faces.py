"""Face analysis for suction grasping: which planar faces are visible, how wide, and where to grasp.

Pure functions on a product, its pose ``T_cam_obj`` and the camera. A *face* is a planar
patch of one surface class (coplanar triangles of that class). The paper grasps the widest
visible face along its normal; here every candidate is also checked for what a suction cup
needs, and rejected with a reason:

* ``not graspable``: its class is not in the product's ``suction.graspable_classes``;
* ``facing the table``: its normal points down (it cannot be reached from above);
* ``too steep``: its normal is more than ``max_tilt_deg`` from the table's up direction;
* ``too small``: no point of it lies ``cup_radius + edge_margin`` inside its outline;
* ``hidden``: fewer than ``min_visible_px`` pixels of it are visible.

The suction point is the point of the face's shrunk outline nearest to the projection of the
centre of mass, so the cup stays near the centre of mass and off the edges.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from shapely.geometry import Point, Polygon
from shapely.ops import nearest_points, unary_union

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import look_at_rotation
from c2f_pose_ros.products.model import Product
from c2f_pose_ros.rendering.raycast import MeshRaycaster


@dataclass(frozen=True)
class Face:
    """A planar patch of one class, in the object frame.

    Attributes:
        class_id: surface class.
        normal_obj: (3,) outward unit normal.
        origin_obj: (3,) a point of the plane (the patch's area-weighted centroid), metres.
        axes_obj: (2, 3) orthonormal in-plane axes (u, v) with u x v = normal.
        outline: the patch's outline in (u, v) plane coordinates, metres (shapely Polygon).
        area_m2: patch area.
        faces: mesh face indices of the patch.
    """

    class_id: int
    normal_obj: np.ndarray
    origin_obj: np.ndarray
    axes_obj: np.ndarray
    outline: Polygon
    area_m2: float
    faces: tuple[int, ...]


@dataclass(frozen=True)
class FaceCandidate:
    """A face judged for grasping in the current view (camera frame)."""

    face: Face
    visible_px: int
    projected_area_m2: float
    normal_cam: np.ndarray
    tilt_deg: float
    reason: str  # "" when graspable
    suction_point_obj: np.ndarray | None = None
    suction_point_cam: np.ndarray | None = None

    @property
    def ok(self) -> bool:
        return not self.reason


def _plane_axes(n: np.ndarray) -> np.ndarray:
    R = look_at_rotation(n)  # columns x, y, z with z = n
    return np.stack([R[:, 0], R[:, 1]])


_FACES: dict[int, tuple[Product, tuple[Face, ...]]] = {}


def _faces_cached(product: Product) -> tuple[Face, ...]:
    hit = _FACES.get(id(product))
    if hit is not None and hit[0] is product:
        return hit[1]
    faces = _compute_faces(product)
    _FACES[id(product)] = (product, faces)
    return faces


def _compute_faces(product: Product) -> tuple[Face, ...]:
    mesh = product.mesh
    out = []
    for cid in np.unique(product.face_labels):
        sel = np.nonzero(product.face_labels == cid)[0]
        keys = np.round(mesh.face_normals[sel], 3)
        offsets = np.round(np.einsum("ij,ij->i", mesh.face_normals[sel], mesh.triangles_center[sel]), 4)
        groups: dict[tuple, list[int]] = {}
        for f, k, d in zip(sel, map(tuple, keys), offsets):
            groups.setdefault((*k, d), []).append(int(f))
        for faces in groups.values():
            faces_a = np.array(faces)
            areas = mesh.area_faces[faces_a]
            n = mesh.face_normals[faces_a].mean(axis=0)
            n /= np.linalg.norm(n)
            origin = (mesh.triangles_center[faces_a] * areas[:, None]).sum(0) / areas.sum()
            axes = _plane_axes(n)
            tris2d = [(mesh.triangles[f] - origin) @ axes.T for f in faces_a]
            outline = unary_union([Polygon(t).buffer(1e-7) for t in tris2d]).buffer(-1e-7)
            if outline.geom_type != "Polygon":
                outline = max(outline.geoms, key=lambda g: g.area)
            out.append(Face(int(cid), n, origin, axes, outline, float(areas.sum()), tuple(faces)))
    return tuple(out)


def planar_faces(product: Product, min_area_m2: float = 1e-5) -> list[Face]:
    """The product's planar patches (one per coplanar group of each class), largest first."""
    faces = _faces_cached(product)
    return sorted((f for f in faces if f.area_m2 >= min_area_m2), key=lambda f: -f.area_m2)


def suction_candidates(face: Face, com_obj: np.ndarray, inset_m: float) -> list[np.ndarray]:
    """Object-frame points on ``face`` at least ``inset_m`` inside its outline, nearest the centre of mass first.

    The first is the point nearest the projected centre of mass; the others (the shrunk
    outline's centroid and corners) are the fall-backs a planner tries when the first one
    does not work (a tilted tool whose flange would touch the table).
    """
    inner = face.outline.buffer(-inset_m)
    if inner.is_empty:
        return []
    if inner.geom_type != "Polygon":
        inner = max(inner.geoms, key=lambda g: g.area)
    com_uv = face.axes_obj @ (np.asarray(com_obj) - face.origin_obj)
    p = Point(*com_uv)
    first = p if inner.contains(p) else nearest_points(inner, p)[0]
    pts = [np.array([first.x, first.y]), np.array(inner.centroid.coords[0])]
    pts += [np.array(c) for c in inner.exterior.coords[:-1]]
    pts.sort(key=lambda uv: float(np.linalg.norm(uv - com_uv)))
    return [face.origin_obj + face.axes_obj.T @ uv for uv in pts]


def suction_point(face: Face, com_obj: np.ndarray, inset_m: float) -> np.ndarray | None:
    """Object-frame point on ``face`` nearest the centre of mass, ``inset_m`` inside its outline; None if none."""
    pts = suction_candidates(face, com_obj, inset_m)
    return pts[0] if pts else None


def analyze_faces(
    product: Product,
    T_cam_obj: np.ndarray,
    camera: PinholeCamera,
    table_up_cam: np.ndarray,
    cup_radius_m: float = 0.01,
    max_tilt_deg: float = 60.0,
    min_visible_px: int = 30,
) -> list[FaceCandidate]:
    """Judge every planar face of the product in this view; widest visible graspable first.

    Args:
        table_up_cam: (3,) unit up direction of the table in the camera frame.
        cup_radius_m: suction cup radius; with the product's edge margin it sets the inset.
        max_tilt_deg: most angle between a face's normal and the table's up direction.
        min_visible_px: fewer visible pixels: the face is hidden.

    Returns:
        Candidates sorted: graspable ones by projected visible area (widest first), then the rejected.
    """
    up = np.asarray(table_up_cam, dtype=np.float64)
    up /= np.linalg.norm(up)
    hits = MeshRaycaster(product.mesh).cast(T_cam_obj, camera)
    counts = np.bincount(hits.face[hits.mask], minlength=len(product.mesh.faces))
    R = T_cam_obj[:3, :3]
    com = product.center_of_mass_m
    inset = cup_radius_m + product.suction.edge_margin_m
    out = []
    for face in planar_faces(product):
        visible = int(counts[list(face.faces)].sum())
        n_cam = R @ face.normal_obj
        # Pixel footprint at the face's depth converts pixels to metres^2 on the image plane.
        p_cam = R @ face.origin_obj + T_cam_obj[:3, 3]
        px_area = (p_cam[2] / camera.fx) * (p_cam[2] / camera.fy)
        tilt = float(np.degrees(np.arccos(np.clip(n_cam @ up, -1.0, 1.0))))
        reason = ""
        point = None
        if face.class_id not in product.suction.graspable_classes:
            reason = "not graspable"
        elif n_cam @ up < -1e-3:  # a vertical face (0 up to rounding) is not facing the table
            reason = "facing the table"
        elif tilt > max_tilt_deg:
            reason = "too steep"
        elif visible < min_visible_px:
            reason = "hidden"
        else:
            point = suction_point(face, com, inset)
            if point is None:
                reason = "too small"
        out.append(
            FaceCandidate(
                face=face,
                visible_px=visible,
                projected_area_m2=visible * px_area,
                normal_cam=n_cam,
                tilt_deg=tilt,
                reason=reason,
                suction_point_obj=point,
                suction_point_cam=None if point is None else R @ point + T_cam_obj[:3, 3],
            )
        )
    out.sort(key=lambda c: (not c.ok, -c.projected_area_m2))
    return out


def widest_graspable_face(candidates: list[FaceCandidate]) -> FaceCandidate | None:
    """The first graspable candidate of :func:`analyze_faces`, or None."""
    return next((c for c in candidates if c.ok), None)
