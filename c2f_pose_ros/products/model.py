"""The product model: a labelled mesh and what the pipeline needs to know about it.

A product is a folder of plain files (see ``README.md``, "Products"):

* ``mesh.ply``: triangle mesh in **metres**, object frame at the centre of the
  bounding box; face colours are the class display colours, so any viewer shows the
  surface classes. Loads with plain ``trimesh.load("mesh.ply")``.
* ``face_labels.txt``: one surface class id per face, in face order (0 is reserved for
  background and never used by a face).
* ``product.yaml``: classes (id, name, colour), the front class, symmetries, resting
  faces, dimensions and grasp metadata.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import trimesh
import yaml

from c2f_pose_ros.core.geometry import make_transform, rotation_about

MESH_FILE = "mesh.ply"
LABELS_FILE = "face_labels.txt"
META_FILE = "product.yaml"
APPEARANCES = ("label", "film", "foil", "paper", "plastic", "any")
# Share of the surface a reflection must map onto the surface (within MIRROR_TOLERANCE_M) and into the same
# class for Product.mirror_keeps_classes: the cup soup's printed sectors are one 5 deg facet off symmetric
# (0.977), the sandwich's and rice ball's mirrors swap their left and right faces (at most 0.70).
MIRROR_CLASS_AGREEMENT = 0.95
MIRROR_TOLERANCE_M = 5e-4


@dataclass(frozen=True)
class SurfaceClass:
    """One surface class: id (1..), name, display colour (RGB 0..255) and appearance.

    ``appearance`` says what the surface looks like on a real product, so synthetic images give
    it a plausible texture: ``label`` (printed label, barcode), ``film`` (transparent film over the
    food), ``foil`` (metallic lid), ``paper`` (printed paper or card), ``plastic`` (plain moulded
    plastic) or ``any``.
    """

    id: int
    name: str
    color: tuple[int, int, int]
    appearance: str = "any"

    def __post_init__(self) -> None:
        if self.appearance not in APPEARANCES:
            raise ValueError(f"class {self.name!r}: appearance must be one of {APPEARANCES}, got {self.appearance!r}")


@dataclass(frozen=True)
class Symmetry:
    """A symmetry of the product's labelled appearance about an object-frame axis through the origin.

    ``kind == "discrete"``: rotations by multiples of ``angle_deg``.
    ``kind == "continuous"``: any angle, discretised every ``angle_deg`` for the metrics.
    """

    kind: str
    axis: tuple[float, float, float]
    angle_deg: float

    def __post_init__(self) -> None:
        if self.kind not in ("discrete", "continuous"):
            raise ValueError(f"symmetry kind must be 'discrete' or 'continuous', got {self.kind!r}")
        if not 0 < self.angle_deg <= 360:
            raise ValueError(f"symmetry angle_deg must be in (0, 360], got {self.angle_deg}")


@dataclass(frozen=True)
class SuctionSpec:
    """Grasp metadata for a suction cup."""

    graspable_classes: tuple[int, ...]
    edge_margin_m: float = 0.012
    mass_kg: float = 0.2


@dataclass(frozen=True)
class Product:
    """A labelled product mesh and its metadata.

    Attributes:
        name: product id, e.g. ``"sandwich"``.
        mesh: the trimesh (metres, object frame at the bounding-box centre).
        face_labels: (F,) int surface class id per face (>= 1).
        classes: surface classes, ids 1..C-1; class 0 is background.
        front_class: class id of the front (label/barcode) face.
        symmetries: symmetries of the labelled appearance.
        resting_classes: classes the product can stably rest on.
        display_class: the resting class it stands on when displayed on the shelf, front facing
            the aisle (0: the first resting class perpendicular to the front, else the one opposite it).
        suction: grasp metadata.
        description: free text.
        generator: the pose decoder G(q, t) to use for it: ``"auto"`` (the learned decoder where
            weights exist, else the exact generator), ``"learned"`` or ``"exact"``; pose_node's
            ``generator`` parameter overrides it unless that is ``auto``.
        min_silhouette_iou: the silhouette IoU (a fit's outline against the mask) below which an estimate
            of this product is flagged and not published, where it needs a stricter bar than the estimator's
            default (``estimation.estimator.SILHOUETTE_MIN``): a shape whose partly hidden views a wrong
            depth can still match (the rice ball's rounded outline). None: the default. The estimator's
            ``silhouette_min`` and pose_node's ``min_silhouette_iou`` override it when set.
        segmenter_turns: the segmenter averages each of its views with the view's quarter turns
            (:class:`~c2f_pose_ros.models.segnet.Segmenter`'s ``turns``): sound for any product, set where
            it was measured to raise the shipped network's held-out IoU (``builders.SEGMENTER_TURNS``).
        root: folder the product was loaded from (None when built in memory).
    """

    name: str
    mesh: trimesh.Trimesh
    face_labels: np.ndarray
    classes: tuple[SurfaceClass, ...]
    front_class: int
    symmetries: tuple[Symmetry, ...] = ()
    resting_classes: tuple[int, ...] = ()
    display_class: int = 0
    suction: SuctionSpec = field(default_factory=lambda: SuctionSpec(graspable_classes=()))
    description: str = ""
    generator: str = "auto"
    min_silhouette_iou: float | None = None
    segmenter_turns: bool = False
    root: Path | None = None

    def __post_init__(self) -> None:
        labels = np.asarray(self.face_labels)
        if labels.shape != (len(self.mesh.faces),):
            raise ValueError(
                f"product {self.name!r}: {labels.shape[0] if labels.ndim else 0} face labels for "
                f"{len(self.mesh.faces)} faces"
            )
        ids = [c.id for c in self.classes]
        if ids != list(range(1, len(ids) + 1)):
            raise ValueError(f"product {self.name!r}: class ids must be 1..{len(ids)} in order, got {ids}")
        if labels.min() < 1 or labels.max() > len(ids):
            raise ValueError(f"product {self.name!r}: face labels must be in 1..{len(ids)}, got {labels.min()}..{labels.max()}")
        for cid in (self.front_class, *self.resting_classes, *self.suction.graspable_classes):
            if cid not in ids:
                raise ValueError(f"product {self.name!r}: unknown class id {cid}")
        if self.generator not in ("auto", "learned", "exact"):
            raise ValueError(f"product {self.name!r}: generator must be auto, learned or exact, got {self.generator!r}")
        if self.min_silhouette_iou is not None and not 0.0 <= self.min_silhouette_iou <= 1.0:
            raise ValueError(f"product {self.name!r}: min_silhouette_iou must be in [0, 1], got {self.min_silhouette_iou}")
        if not isinstance(self.segmenter_turns, bool):
            raise ValueError(f"product {self.name!r}: segmenter_turns must be true or false, got {self.segmenter_turns!r}")
        if self.display_class and self.display_class not in self.resting_classes:
            raise ValueError(f"product {self.name!r}: display_class {self.display_class} is not a resting class {self.resting_classes}")

    @property
    def display_rest_class(self) -> int:
        """The resting class the product stands on when displayed (see ``display_class``); 0 if it has none."""
        if self.display_class:
            return self.display_class
        front = self.support_normal(self.front_class)
        dots = [(c, float(self.support_normal(c) @ front)) for c in self.resting_classes if c != self.front_class]
        side = [c for c, d in dots if abs(d) < 0.2]
        opposite = [c for c, d in dots if d < -0.9]
        return (side or opposite or [0])[0]

    # ------------------------------------------------------------------ classes
    @property
    def num_classes(self) -> int:
        """Number of label classes including background (class 0)."""
        return len(self.classes) + 1

    @property
    def class_names(self) -> list[str]:
        """Names indexed by class id, ``"background"`` first."""
        return ["background"] + [c.name for c in self.classes]

    @cached_property
    def palette(self) -> np.ndarray:
        """(C, 3) uint8 display colour per class id; background black."""
        return np.array([(0, 0, 0)] + [c.color for c in self.classes], dtype=np.uint8)

    def class_id(self, name: str) -> int:
        """Class id of a class name. Raises KeyError for an unknown name."""
        for c in self.classes:
            if c.name == name:
                return c.id
        raise KeyError(f"product {self.name!r} has no class {name!r}; it has {self.class_names[1:]}")

    # ------------------------------------------------------------------ geometry
    @cached_property
    def diameter_m(self) -> float:
        """Largest distance between two vertices (BOP's object diameter), metres."""
        from scipy.spatial.distance import pdist

        hull = self.mesh.convex_hull.vertices
        return float(pdist(hull).max())

    @cached_property
    def extents_m(self) -> np.ndarray:
        """(3,) bounding-box size along the object axes, metres."""
        return np.asarray(self.mesh.extents, dtype=np.float64)

    @cached_property
    def class_normals(self) -> np.ndarray:
        """(C, 3) area-weighted mean outward normal of each class (row 0 is zeros), object frame."""
        out = np.zeros((self.num_classes, 3))
        areas = self.mesh.area_faces
        np.add.at(out, self.face_labels, self.mesh.face_normals * areas[:, None])
        norms = np.linalg.norm(out, axis=1, keepdims=True)
        return np.where(norms > 1e-12, out / np.maximum(norms, 1e-12), 0.0)

    @cached_property
    def class_areas_m2(self) -> np.ndarray:
        """(C,) surface area per class id, m^2 (row 0 is 0)."""
        out = np.zeros(self.num_classes)
        np.add.at(out, self.face_labels, self.mesh.area_faces)
        return out

    @property
    def center_of_mass_m(self) -> np.ndarray:
        """(3,) centre of mass (uniform density; the centroid for a non-watertight mesh), object frame."""
        m = self.mesh
        return np.asarray(m.center_mass if m.is_volume else m.centroid, dtype=np.float64)

    @cached_property
    def support_normals(self) -> np.ndarray:
        """(C, 3) :meth:`support_normal` of every class id (row 0 is zeros), object frame."""
        out = np.zeros((self.num_classes, 3))
        for c in self.classes:
            sel = np.nonzero(self.face_labels == c.id)[0]
            normals = self.mesh.face_normals[sel]
            keys = np.round(normals, 4)
            uniq, inv = np.unique(keys, axis=0, return_inverse=True)
            area = np.bincount(inv.ravel(), weights=self.mesh.area_faces[sel])
            n = normals[inv.ravel() == int(np.argmax(area))].mean(axis=0)
            out[c.id] = n / np.linalg.norm(n)
        return out

    def support_normal(self, class_id: int) -> np.ndarray:
        """(3,) outward normal of the largest planar patch of a class, object frame.

        Unlike the class mean, this is the normal of a real face: what touches a table
        when the product rests on that class, or what a suction cup seals on.
        """
        return self.support_normals[class_id].copy()

    @property
    def resting_normals(self) -> np.ndarray:
        """(K, 3) outward support normals of the resting classes, object frame: one per class (its
        largest patch), the poses the samplers rest the product on (a released product may come to
        rest on any of a class's patches: :func:`~c2f_pose_ros.grasping.faces.resting_faces`)."""
        return np.array([self.support_normal(c) for c in self.resting_classes]).reshape(-1, 3)

    def sample_points(self, n: int = 2000, seed: int = 0) -> np.ndarray:
        """(n, 3) points on the surface (metres, object frame), for ADD/ADD-S; deterministic."""
        pts, _ = trimesh.sample.sample_surface_even(self.mesh, n, seed=seed)
        if len(pts) < n:  # sample_surface_even may return fewer; top up uniformly.
            extra, _ = trimesh.sample.sample_surface(self.mesh, n - len(pts), seed=seed)
            pts = np.concatenate([pts, extra])
        return np.asarray(pts)

    @cached_property
    def mirror_keeps_classes(self) -> bool:
        """Whether the product is its own mirror image class for class: the reflection through one of the
        object frame's coordinate planes maps :data:`MIRROR_CLASS_AGREEMENT` of 2000 surface points onto the
        surface and into their own class. Then the mirror image of a view of the product is a view of it
        (in another pose) with the same labels, and the segmenter averages each view with its mirror
        (:class:`~c2f_pose_ros.models.segnet.Segmenter`'s ``mirror``). True for the cup soup and lunchbox;
        the sandwich's and rice ball's mirrors swap their left and right faces, which carry different prints.
        """
        points, faces = trimesh.sample.sample_surface(self.mesh, 2000, seed=0)
        query = trimesh.proximity.ProximityQuery(self.mesh)
        for axis in range(3):
            mirrored = points.copy()
            mirrored[:, axis] *= -1.0
            _, dist, tri = query.on_surface(mirrored)
            kept = (dist < MIRROR_TOLERANCE_M) & (self.face_labels[tri] == self.face_labels[faces])
            if kept.mean() >= MIRROR_CLASS_AGREEMENT:
                return True
        return False

    def symmetry_transforms(self, continuous_step_deg: float | None = None) -> np.ndarray:
        """(K, 4, 4) object-frame symmetry transforms, identity first.

        Discrete symmetries contribute their multiples; continuous ones are discretised
        every ``continuous_step_deg`` (default: each symmetry's own ``angle_deg``).
        Combinations of several symmetries are composed.
        """
        mats = [np.eye(3)]
        for s in self.symmetries:
            step = s.angle_deg if (s.kind == "discrete" or continuous_step_deg is None) else continuous_step_deg
            k = max(1, int(round(360.0 / step)))
            rots = [rotation_about(s.axis, np.radians(step * i)) for i in range(k)]
            mats = [r @ m for m in mats for r in rots]
        uniq: list[np.ndarray] = []
        for m in mats:
            if not any(np.allclose(m, u, atol=1e-9) for u in uniq):
                uniq.append(m)
        return make_transform(np.stack(uniq), np.zeros((len(uniq), 3)))

    # ------------------------------------------------------------------ files
    def metadata(self) -> dict:
        """The ``product.yaml`` content of this product."""
        return {
            "name": self.name,
            "description": self.description,
            "units": "metres",
            "frame": "origin at the bounding-box centre",
            "classes": [{"id": c.id, "name": c.name, "color": list(c.color), "appearance": c.appearance} for c in self.classes],
            "front_class": self.front_class,
            "symmetries": [{"kind": s.kind, "axis": list(s.axis), "angle_deg": s.angle_deg} for s in self.symmetries],
            "resting_classes": list(self.resting_classes),
            **({"display_class": self.display_class} if self.display_class else {}),
            **({"generator": self.generator} if self.generator != "auto" else {}),
            **({"min_silhouette_iou": self.min_silhouette_iou} if self.min_silhouette_iou is not None else {}),
            **({"segmenter_turns": True} if self.segmenter_turns else {}),
            "dimensions_m": [round(float(v), 6) for v in self.extents_m],
            "suction": {
                "graspable_classes": list(self.suction.graspable_classes),
                "edge_margin_m": self.suction.edge_margin_m,
                "mass_kg": self.suction.mass_kg,
            },
        }

    def save(self, folder: str | Path) -> Path:
        """Write ``mesh.ply``, ``face_labels.txt`` and ``product.yaml`` into ``folder``."""
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        mesh = self.mesh.copy()
        colors = np.concatenate([self.palette[self.face_labels], np.full((len(mesh.faces), 1), 255, np.uint8)], axis=1)
        mesh.visual = trimesh.visual.ColorVisuals(mesh, face_colors=colors)
        mesh.export(folder / MESH_FILE, file_type="ply", encoding="binary")
        np.savetxt(folder / LABELS_FILE, self.face_labels.astype(int), fmt="%d", header=f"surface class id per face of {MESH_FILE}")
        with open(folder / META_FILE, "w", encoding="utf-8") as f:
            yaml.safe_dump(self.metadata(), f, sort_keys=False, default_flow_style=None, width=100)
        return folder


def load_product_folder(folder: str | Path) -> Product:
    """Load a product from its folder (``mesh.ply``, ``face_labels.txt``, ``product.yaml``).

    Raises:
        FileNotFoundError: a file is missing.
        ValueError: the files disagree (face count, class ids).
    """
    folder = Path(folder)
    for name in (MESH_FILE, LABELS_FILE, META_FILE):
        if not (folder / name).is_file():
            raise FileNotFoundError(f"product folder {folder} has no {name}")
    # process=False keeps the face order that face_labels.txt refers to.
    mesh = trimesh.load(folder / MESH_FILE, process=False, force="mesh")
    labels = np.loadtxt(folder / LABELS_FILE, dtype=np.int64, ndmin=1)
    with open(folder / META_FILE, encoding="utf-8") as f:
        meta = yaml.safe_load(f)
    classes = tuple(
        SurfaceClass(int(c["id"]), str(c["name"]), tuple(int(v) for v in c["color"]), str(c.get("appearance", "any"))) for c in meta["classes"]
    )
    sym = tuple(Symmetry(s["kind"], tuple(float(v) for v in s["axis"]), float(s["angle_deg"])) for s in meta.get("symmetries", []))
    suction = meta.get("suction", {})
    return Product(
        name=str(meta["name"]),
        mesh=mesh,
        face_labels=labels,
        classes=classes,
        front_class=int(meta["front_class"]),
        symmetries=sym,
        resting_classes=tuple(int(v) for v in meta.get("resting_classes", [])),
        display_class=int(meta.get("display_class", 0)),
        suction=SuctionSpec(
            graspable_classes=tuple(int(v) for v in suction.get("graspable_classes", [])),
            edge_margin_m=float(suction.get("edge_margin_m", 0.012)),
            mass_kg=float(suction.get("mass_kg", 0.2)),
        ),
        description=str(meta.get("description", "")),
        generator=str(meta.get("generator", "auto")),
        min_silhouette_iou=None if meta.get("min_silhouette_iou") is None else float(meta["min_silhouette_iou"]),
        segmenter_turns=meta.get("segmenter_turns", False),
        root=folder,
    )
