"""Face analysis for suction grasping: which faces are visible, how wide, and where to grasp.

Pure functions on a product, its pose ``T_cam_obj`` and the camera. A *face* is a planar
patch of one surface class (coplanar triangles of that class) or, on a curved class (a cup's
printed side, where no planar patch can hold a cup), a *curved patch*: the tangent plane of one
facet strip, with the class region around it as its outline and the strip as where the cup may
sit. Whether a cup really seals is decided by :func:`cup_contact` on the mesh itself: rays
along the cup axis through its centre and rim must all land on graspable surface whose rim
points the lip can reach (tilted at most so far, bent at most ``compliance``). The paper grasps
the widest visible face along its normal; here every candidate is also checked for what a
suction cup needs, and rejected with a reason:

* ``not graspable``: its class is not in the product's ``suction.graspable_classes``;
* ``facing the table``: its normal points down (it cannot be reached from above), by more than
  ``level_tol_deg`` below the horizontal: a side face turned down less than that is approached
  level, the cup taking up the difference;
* ``too steep``: its normal is more than ``max_tilt_deg`` from the table's up direction (a side
  face approached level counts 90 degrees);
* ``too small``: no point of it lies ``cup_radius + edge_margin`` inside its outline;
* ``too curved``: there are such points, but at none would the cup's lip meet the surface;
* ``hidden``: fewer than ``min_visible_px`` pixels of it are visible.

The suction point is the point of the face's shrunk outline nearest to the projection of the
centre of mass, so the cup stays near the centre of mass and off the edges.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
import trimesh
from shapely.geometry import Point, Polygon
from shapely.ops import nearest_points

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import look_at_rotation, make_transform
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
        contact: curved patches only: the part of the outline where the plane touches the
            surface (the seed strip, uv); suction points are kept on it. None for planar faces.
        border_obj: curved patches only: (K, 2, 3) the class's border edges (to other classes or
            open), from which suction points keep the inset in 3D.
    """

    class_id: int
    normal_obj: np.ndarray
    origin_obj: np.ndarray
    axes_obj: np.ndarray
    outline: Polygon
    area_m2: float
    faces: tuple[int, ...]
    contact: Polygon | None = None
    border_obj: np.ndarray | None = None

    @property
    def curved(self) -> bool:
        return self.contact is not None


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


CURVED_CLASS_FRACTION = 0.25  # a class whose largest planar patch is smaller than this share of it is curved
PATCH_SPACING_DEG = 10.0  # curved patches: about this angle between the normals of two seeds of one class
PATCH_REACH_DEG = 60.0  # curved patches: the outline takes the class's triangles within this angle of the seed
_STRIP_STEP_M = 0.002  # curved patches: spacing of the suction points tried along the contact strip


def _outline(mesh, faces_a: np.ndarray, origin: np.ndarray, axes: np.ndarray) -> Polygon:
    tris2d = (mesh.triangles[np.asarray(faces_a, dtype=np.int64)] - origin) @ axes.T  # (F, 3, 2)
    # Grown by 0.1 um so that touching triangles merge, and shrunk back (mitred: the corners stay corners).
    grown = shapely.buffer(shapely.polygons(shapely.linearrings(tris2d)), 1e-7, join_style="mitre")
    outline = shapely.union_all(grown).buffer(-1e-7, join_style="mitre")
    if outline.geom_type != "Polygon":
        outline = max(outline.geoms, key=lambda g: g.area)
    return outline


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
        planar = []
        for faces in groups.values():
            faces_a = np.array(faces)
            areas = mesh.area_faces[faces_a]
            n = mesh.face_normals[faces_a].mean(axis=0)
            n /= np.linalg.norm(n)
            origin = (mesh.triangles_center[faces_a] * areas[:, None]).sum(0) / areas.sum()
            axes = _plane_axes(n)
            planar.append(Face(int(cid), n, origin, axes, _outline(mesh, faces_a, origin, axes), float(areas.sum()), tuple(faces)))
        out += planar
        if max(f.area_m2 for f in planar) < CURVED_CLASS_FRACTION * product.class_areas_m2[cid]:
            out += _curved_patches(product, int(cid), sel, planar)
    return tuple(out)


def _class_border(product: Product, cid: int, sel: np.ndarray) -> np.ndarray:
    """(K, 2, 3) the edges between class ``cid``'s triangles (``sel``) and other classes, and its open edges."""
    mesh, labels = product.mesh, product.face_labels
    adj = mesh.face_adjacency
    between = (labels[adj[:, 0]] != labels[adj[:, 1]]) & ((labels[adj[:, 0]] == cid) | (labels[adj[:, 1]] == cid))
    once = trimesh.grouping.group_rows(mesh.edges_sorted, require_count=1)  # edges of one triangle only
    open_edges = mesh.edges_sorted[once][np.isin(mesh.edges_face[once], sel)]
    return mesh.vertices[np.vstack([mesh.face_adjacency_edges[between], open_edges.reshape(-1, 2)])]


def _curved_patches(product: Product, cid: int, sel: np.ndarray, strips: list[Face]) -> list[Face]:
    """Tangent-plane patches of a curved class, seeded at its planar strips ``PATCH_SPACING_DEG`` apart.

    Seeds are taken nearest the class's mean normal first (a printed panel's centre). Each
    patch's outline is the class region within ``PATCH_REACH_DEG`` of the seed projected onto
    the seed plane (for the edge margin); its contact is the seed strip (where the cup may sit).
    """
    mesh = product.mesh
    mean_n = product.class_normals[cid]
    border = _class_border(product, cid, sel)
    seeds: list[Face] = []
    for strip in sorted(strips, key=lambda f: -float(f.normal_obj @ mean_n)):
        if all(np.degrees(np.arccos(np.clip(strip.normal_obj @ s.normal_obj, -1, 1))) >= 0.9 * PATCH_SPACING_DEG for s in seeds):
            seeds.append(strip)
    out = []
    for seed in seeds:
        near = sel[mesh.face_normals[sel] @ seed.normal_obj >= np.cos(np.radians(PATCH_REACH_DEG))]
        outline = _outline(mesh, near, seed.origin_obj, seed.axes_obj)
        if not outline.contains(Point(0.0, 0.0)):  # the region around the seed is not one piece with it
            continue
        out.append(Face(cid, seed.normal_obj, seed.origin_obj, seed.axes_obj, outline,
                        float(mesh.area_faces[near].sum()), tuple(int(f) for f in near), contact=seed.outline,
                        border_obj=border))
    return out


def planar_faces(product: Product, min_area_m2: float = 1e-5) -> list[Face]:
    """The product's planar patches (one per coplanar group of each class), largest first."""
    return sorted((f for f in _faces_cached(product) if f.area_m2 >= min_area_m2 and not f.curved), key=lambda f: -f.area_m2)


def resting_faces(product: Product) -> list[Face]:
    """The planar patches a released product can come to rest on, largest first.

    Each patch of a resting class at least half the area of the class's largest and on the outside
    of the product: its plane within 15 mm of the product's extreme point along its normal (a lid rim
    holds the lunchbox's long sides 3 mm off the table, the flap the sandwich's sides 12 mm; the
    underside of the cup soup's lid flange, 79 mm in, is no face to rest on). A class may have
    several (the lunchbox's two long sides), and the product rests as stably on either, so this, not
    :attr:`~c2f_pose_ros.products.model.Product.resting_normals` (one per class, where the samplers
    rest products), is where a released product comes to rest.
    """
    vertices = product.mesh.vertices
    planar = planar_faces(product)
    out = []
    for c in product.resting_classes:
        patches = [f for f in planar if f.class_id == c]
        if patches:
            big = patches[0].area_m2  # largest first
            out += [f for f in patches if f.area_m2 >= 0.5 * big and f.origin_obj @ f.normal_obj >= (vertices @ f.normal_obj).max() - 0.015]
    return sorted(out, key=lambda f: -f.area_m2)


def lowest_resting_face(product: Product, R_base_obj: np.ndarray) -> Face:
    """Of :func:`resting_faces`, the one whose normal points most nearly down at rotation ``R_base_obj`` (3, 3)."""
    faces = resting_faces(product)
    return faces[int(np.argmin([(R_base_obj @ f.normal_obj)[2] for f in faces]))]


def suction_faces(product: Product, min_area_m2: float = 1e-5) -> list[Face]:
    """Every face a cup may be tried on: the planar patches and the curved classes' patches, largest first."""
    return sorted((f for f in _faces_cached(product) if f.area_m2 >= min_area_m2), key=lambda f: -f.area_m2)


def suction_candidates(face: Face, com_obj: np.ndarray, inset_m: float) -> list[np.ndarray]:
    """Object-frame points on ``face`` at least ``inset_m`` inside its outline, nearest the centre of mass first.

    The first is the point nearest the projected centre of mass; the others (the shrunk
    outline's centroid and corners) are the fall-backs a planner tries when the first one
    does not work (a tilted tool whose flange would touch the table). On a curved patch the
    points lie along its contact strip, ``inset_m`` in 3D from the class's border.
    """
    com_uv = face.axes_obj @ (np.asarray(com_obj) - face.origin_obj)
    if face.curved:
        pts = _strip_points(face, inset_m)
    else:
        inner = face.outline.buffer(-inset_m)
        if inner.is_empty:
            return []
        if inner.geom_type != "Polygon":
            inner = max(inner.geoms, key=lambda g: g.area)
        p = Point(*com_uv)
        first = p if inner.contains(p) else nearest_points(inner, p)[0]
        pts = [np.array([first.x, first.y]), np.array(inner.centroid.coords[0])]
        pts += [np.array(c) for c in inner.exterior.coords[:-1]]
    pts.sort(key=lambda uv: float(np.linalg.norm(uv - com_uv)))
    return [face.origin_obj + face.axes_obj.T @ uv for uv in pts]


def _strip_points(face: Face, inset_m: float) -> list[np.ndarray]:
    """uv points every ``_STRIP_STEP_M`` along the middle of a curved patch's contact strip, ``inset_m`` from the border."""
    box = np.asarray(face.contact.minimum_rotated_rectangle.exterior.coords)[:4]
    sides = np.diff(np.vstack([box, box[:1]]), axis=0)
    k = int(np.argmax(np.linalg.norm(sides, axis=1)))
    a, b = (box[k] + box[(k + 3) % 4]) / 2, (box[(k + 1) % 4] + box[(k + 2) % 4]) / 2  # ends of the middle line
    n = max(int(np.linalg.norm(b - a) / _STRIP_STEP_M), 1) + 1
    uv = a + np.linspace(0.0, 1.0, n)[:, None] * (b - a)
    xyz = face.origin_obj + uv @ face.axes_obj
    seg = face.border_obj
    d = seg[:, 1] - seg[:, 0]
    t = np.clip(np.einsum("pkj,kj->pk", xyz[:, None] - seg[None, :, 0], d) / np.maximum((d * d).sum(-1), 1e-18), 0.0, 1.0)
    dist = np.linalg.norm(xyz[:, None] - (seg[None, :, 0] + t[..., None] * d[None]), axis=-1).min(axis=1)
    return [u for u, ok in zip(uv, dist >= inset_m) if ok]


def suction_point(face: Face, com_obj: np.ndarray, inset_m: float) -> np.ndarray | None:
    """Object-frame point on ``face`` nearest the centre of mass, ``inset_m`` inside its outline; None if none."""
    pts = suction_candidates(face, com_obj, inset_m)
    return pts[0] if pts else None


# ---------------------------------------------------------------------- the cup on the mesh
RIM_RAYS = 16
_RAY_BACKOFF_M = 0.05


@dataclass(frozen=True)
class CupContact:
    """Where a suction cup's centre and rim meet the product's surface, along the cup axis.

    Attributes:
        classes: (1 + RIM_RAYS,) class id under the centre and each rim point (0: off the product).
        press_m: how far the cup tip is past the surface at its centre (negative: short of it), metres.
        tilt_deg: angle between the cup axis and the normal of the plane fitted to the rim's hits
            (how far the lip must tilt).
        warp_m: largest distance of a rim hit from that plane (how far the lip must bend), metres.
        gap_m: least distance along the axis from the tip's plane to the surface over every ray
            that hits (where the lip first touches; negative: already pressed there; inf: none), metres.
    """

    classes: np.ndarray
    press_m: float
    tilt_deg: float
    warp_m: float
    gap_m: float = np.inf

    def problem(self, graspable_classes, compliance_m: float, max_tilt_deg: float,
                press_range_m: tuple[float, float] | None = None) -> str:
        """Why the cup would not seal ("" if it would).

        Args:
            graspable_classes: classes a cup seals on.
            compliance_m: how far the lip bends to meet a warped surface.
            max_tilt_deg: how far the lip tilts (bellows) to meet a surface at an angle.
            press_range_m: (least, most) press at the centre; None: not checked (planning).
        """
        if np.any(self.classes == 0):
            return "rim off the product"
        if not np.all(np.isin(self.classes, tuple(graspable_classes))):
            return "rim on a surface that is not graspable"
        if self.tilt_deg > max_tilt_deg:
            return f"surface {self.tilt_deg:.0f} deg to the cup axis"
        if self.warp_m > compliance_m:
            return f"surface warps {self.warp_m * 1000:.1f} mm under the rim"
        if press_range_m is not None and not press_range_m[0] <= self.press_m <= press_range_m[1]:
            return f"pressed {self.press_m * 1000:.1f} mm"
        return ""


def cup_contact(product: Product, T_obj_tcp: np.ndarray, cup_radius_m: float) -> CupContact:
    """Cast rays along the cup axis (``T_obj_tcp``'s z) through its centre and ``RIM_RAYS`` rim points.

    Rays start ``5 cm`` behind the tip, so a cup pressed into the surface still finds it.
    """
    R, p = T_obj_tcp[:3, :3], T_obj_tcp[:3, 3]
    z = R[:, 2]
    a = np.linspace(0.0, 2 * np.pi, RIM_RAYS, endpoint=False)
    offsets = np.vstack([np.zeros(3), cup_radius_m * (np.cos(a)[:, None] * R[:, 0] + np.sin(a)[:, None] * R[:, 1])])
    origins = p + offsets - z * _RAY_BACKOFF_M
    locs, idx_ray, idx_tri = product.mesh.ray.intersects_location(origins, np.tile(z, (len(origins), 1)), multiple_hits=False)
    classes = np.zeros(len(origins), dtype=np.int64)
    dist = np.full(len(origins), np.nan)
    classes[idx_ray] = product.face_labels[idx_tri]
    dist[idx_ray] = (locs - origins[idx_ray]) @ z
    press = _RAY_BACKOFF_M - dist[0] if np.isfinite(dist[0]) else -np.inf
    rim = origins[1:] + z * dist[1:, None]
    if np.all(np.isfinite(dist[1:])):
        centred = rim - rim.mean(axis=0)
        normal = np.linalg.svd(centred)[2][2]
        tilt = float(np.degrees(np.arccos(min(abs(float(normal @ z)), 1.0))))
        warp = float(np.max(np.abs(centred @ normal)))
    else:
        tilt, warp = 90.0, np.inf
    hit = np.isfinite(dist)
    gap = float(np.min(dist[hit]) - _RAY_BACKOFF_M) if np.any(hit) else np.inf
    return CupContact(classes, float(press), tilt, warp, gap)


_SEALING: dict[tuple, tuple[Face, list[np.ndarray]]] = {}


def sealing_points(product: Product, face: Face, cup_radius_m: float, compliance_m: float,
                   max_tilt_deg: float) -> list[np.ndarray]:
    """The :func:`suction_candidates` of ``face`` where a cup square to it would seal (:func:`cup_contact`).

    Inset by the cup radius plus the product's edge margin; cached per face and cup.
    """
    key = (id(face), cup_radius_m, compliance_m, max_tilt_deg)
    hit = _SEALING.get(key)
    if hit is not None and hit[0] is face:
        return hit[1]
    inset = cup_radius_m + product.suction.edge_margin_m
    R = look_at_rotation(-face.normal_obj)
    out = [p for p in suction_candidates(face, product.center_of_mass_m, inset)
           if not cup_contact(product, make_transform(R, p), cup_radius_m).problem(
               product.suction.graspable_classes, compliance_m, max_tilt_deg)]
    _SEALING[key] = (face, out)
    return out


def analyze_faces(
    product: Product,
    T_cam_obj: np.ndarray,
    camera: PinholeCamera,
    table_up_cam: np.ndarray,
    cup_radius_m: float = 0.01,
    max_tilt_deg: float = 60.0,
    min_visible_px: int = 30,
    compliance_m: float = 0.001,
    seal_tilt_deg: float = 6.0,
    level_tol_deg: float = 0.0,
) -> list[FaceCandidate]:
    """Judge every face of the product (:func:`suction_faces`) in this view; widest visible graspable first.

    Args:
        table_up_cam: (3,) unit up direction of the table in the camera frame.
        cup_radius_m: suction cup radius; with the product's edge margin it sets the inset.
        max_tilt_deg: most angle between a face's normal and the table's up direction.
        min_visible_px: fewer visible pixels: the face is hidden.
        compliance_m / seal_tilt_deg: how far the cup's lip may bend / tilt to seal (:meth:`CupContact.problem`).
        level_tol_deg: most angle below the horizontal at which a face's normal still counts as a side face,
            approached with the tool level (0: only faces whose normal points up, or horizontal up to rounding).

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
    for face in suction_faces(product):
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
        elif n_cam @ up < min(-1e-3, -np.sin(np.radians(level_tol_deg))):  # a vertical face (0 up to rounding) is not facing the table
            reason = "facing the table"
        elif min(tilt, 90.0) > max_tilt_deg:  # a side face turned a little down is approached level
            reason = "too steep"
        elif visible < min_visible_px:
            reason = "hidden"
        else:
            points = sealing_points(product, face, cup_radius_m, compliance_m, seal_tilt_deg)
            point = points[0] if points else None
            if point is None:
                reason = "too curved" if suction_point(face, com, inset) is not None else "too small"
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
