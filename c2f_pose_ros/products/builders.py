"""Parametric CAD of the four shipped CSP-like products.

These functions are how the files under ``products/data`` were made
(``c2f_make_products`` rewrites them); at run time products are loaded from the files.
Every piece is convex, so faces are oriented outward from the piece's centroid, and caps
are fan-triangulated from their centroid so no triangle is a sliver.

Object frames (all products): origin at the bounding-box centre, **+y up** as the
product stands on a shelf, **+z out of the front** (towards the customer) where the
front is a planar face, x = y cross z.
"""

from __future__ import annotations

import numpy as np
import trimesh

from c2f_pose_ros.products.model import Product, SuctionSpec, SurfaceClass, Symmetry

# Display colours (RGB), the same role in every product where it applies.
RED, BLUE, GREEN, CYAN, MAGENTA, YELLOW, ORANGE = (
    (230, 40, 40),
    (40, 80, 230),
    (40, 180, 60),
    (40, 200, 210),
    (200, 50, 200),
    (240, 210, 40),
    (245, 140, 30),
)


# The classes of a product extruded from a triangle: its two caps and its three sides.
# The front carries the printed label; the other faces show the food through the film.
PRISM_CLASSES = (
    SurfaceClass(1, "front", RED, "label"),
    SurfaceClass(2, "back", BLUE, "film"),
    SurfaceClass(3, "bottom", GREEN, "film"),
    SurfaceClass(4, "left", CYAN, "film"),
    SurfaceClass(5, "right", MAGENTA, "film"),
)


# Silhouette bars (Product.min_silhouette_iou) of the products that need a stricter one than the estimator's 0.80
# (SILHOUETTE_MIN): below these, the published case (c) estimates on the shipped segmenters' masks were almost all
# wrong ones. Session 36 (docs/eval/segmenter/s36/README.md, gate.py), 51-frame sets 2024 / 7 / 99 / 11 / 13 with
# the first pass through one square (session 35's masks) and through three: estimates the bar would turn away,
# right (within 10 deg and 10 mm) / wrong (over 15 deg or 25 mm), rice ball at 0.90 1 / 10 and 2 / 8, sandwich at
# 0.86 0 / 6 and 0 / 4, cup soup at 0.84 0 / 4 and 0 / 3. The lunchbox keeps 0.80: any bar above it cost as many
# right estimates as wrong ones (0.84: 5 / 3 and 6 / 4).
SILHOUETTE_BARS = {"riceball": 0.90, "sandwich": 0.86, "cupsoup": 0.84}

# Products whose segmenter averages each view with its quarter turns (Product.segmenter_turns). Session 40
# (docs/eval/segmenter/s40/README.md, turns_probe*.txt), the shipped networks on the benchmark's 64 held-out frames,
# seeds 2024 / 7 / 11 / 13 / 99, without -> with: rice ball 0.862 / 0.882 / 0.886 / 0.911 / 0.865 -> 0.870 / 0.881 /
# 0.906 / 0.923 / 0.889 (+0.013), sandwich 0.883 / 0.870 / 0.896 / 0.877 / 0.861 -> 0.886 / 0.879 / 0.902 / 0.884 /
# 0.888 (+0.010, five of five); on top of the mirror, cup soup 0.914 / 0.915 / 0.892 / 0.894 / 0.928 -> 0.920 / 0.915 /
# 0.897 / 0.922 / 0.943 (+0.011, none lower), while the lunchbox's moved 0.894 / 0.893 / 0.848 / 0.864 / 0.905 ->
# 0.877 / 0.900 / 0.852 / 0.871 / 0.915 (+0.002 at 2.5 times the network time, the benchmark's set -0.017): not kept.
SEGMENTER_TURNS = ("riceball", "sandwich", "cupsoup")


class _MeshBuilder:
    """Accumulates convex pieces as triangles with a per-face role tag."""

    def __init__(self) -> None:
        self.tris: list[np.ndarray] = []
        self.tags: list[object] = []

    def add_piece(self, tris: np.ndarray, tags: list[object]) -> None:
        tris = np.asarray(tris, dtype=np.float64)
        centre = tris.reshape(-1, 3).mean(axis=0)
        n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
        inward = np.sum(n * (tris.mean(axis=1) - centre), axis=1) < 0
        tris[inward] = tris[inward][:, ::-1]
        self.tris.append(tris)
        self.tags.extend(tags)

    def loft(self, rings: list[np.ndarray], tag_side, tag_start, tag_end) -> None:
        """Add the convex solid through closed rings (each (N, 3), same N, same winding).

        ``tag_side(k, j)`` tags the quad between ring k and k+1 along edge j;
        ``tag_start``/``tag_end`` tag the caps on the first/last ring: a tag, or a function
        ``tag(j)`` of the cap's fan triangle j (centre, ring[j], ring[j + 1]).
        """
        tris: list[np.ndarray] = []
        tags: list[object] = []
        for k in range(len(rings) - 1):
            a, b = rings[k], rings[k + 1]
            n = len(a)
            for j in range(n):
                j2 = (j + 1) % n
                tris += [np.stack([a[j], a[j2], b[j2]]), np.stack([a[j], b[j2], b[j]])]
                tags += [tag_side(k, j)] * 2
        for ring, tag in ((rings[0], tag_start), (rings[-1], tag_end)):
            c = ring.mean(axis=0)
            n = len(ring)
            for j in range(n):
                tris.append(np.stack([c, ring[j], ring[(j + 1) % n]]))
                tags.append(tag(j) if callable(tag) else tag)
        self.add_piece(np.stack(tris), tags)

    def box(self, lo, hi, tag_of_axis) -> None:
        """Add an axis-aligned box; ``tag_of_axis(axis, sign)`` tags each face."""
        lo = np.asarray(lo, float)
        hi = np.asarray(hi, float)
        tris, tags = [], []
        for axis in range(3):
            for sign in (-1, 1):
                u, v = [a for a in range(3) if a != axis]
                corners = []
                for cu, cv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    p = lo.copy()
                    p[axis] = hi[axis] if sign > 0 else lo[axis]
                    p[u] = hi[u] if cu else lo[u]
                    p[v] = hi[v] if cv else lo[v]
                    corners.append(p)
                tris += [np.stack([corners[0], corners[1], corners[2]]), np.stack([corners[0], corners[2], corners[3]])]
                tags += [tag_of_axis(axis, sign)] * 2
        self.add_piece(np.stack(tris), tags)

    def mesh(self) -> tuple[trimesh.Trimesh, list[object]]:
        """The merged mesh, re-centred on its bounding box, and the face tags."""
        tris = np.concatenate(self.tris)
        mesh = trimesh.Trimesh(**trimesh.triangles.to_kwargs(tris), process=False)
        mesh.merge_vertices()
        mesh.apply_translation(-mesh.bounds.mean(axis=0))
        return mesh, list(self.tags)


def _prism_rings(poly_xy: np.ndarray, z0: float, z1: float) -> list[np.ndarray]:
    n = len(poly_xy)
    return [np.column_stack([poly_xy, np.full(n, z)]) for z in (z0, z1)]


def _rounded_polygon(corners: np.ndarray, radius: float, per_corner: int) -> tuple[np.ndarray, np.ndarray]:
    """Convex polygon with rounded corners (CCW); also returns which corner each point rounds."""
    pts, owner = [], []
    n = len(corners)
    for i in range(n):
        p_prev, p, p_next = corners[i - 1], corners[i], corners[(i + 1) % n]
        d1 = (p - p_prev) / np.linalg.norm(p - p_prev)
        d2 = (p_next - p) / np.linalg.norm(p_next - p)
        n1 = np.array([d1[1], -d1[0]])  # outward normals of a CCW polygon
        n2 = np.array([d2[1], -d2[0]])
        half = np.arccos(np.clip(np.dot(-d1, d2), -1, 1)) / 2
        centre = p - (n1 + n2) / np.linalg.norm(n1 + n2) * radius / np.sin(half)
        a0, a1 = np.arctan2(n1[1], n1[0]), np.arctan2(n2[1], n2[0])
        if a1 < a0:
            a1 += 2 * np.pi
        for a in np.linspace(a0, a1, per_corner):
            pts.append(centre + radius * np.array([np.cos(a), np.sin(a)]))
            owner.append(i)
    return np.array(pts), np.array(owner)


def _side_class_by_normal(edge_normals: np.ndarray, class_normals: dict[int, np.ndarray]) -> list[int]:
    ids = list(class_normals)
    N = np.stack([class_normals[i] / np.linalg.norm(class_normals[i]) for i in ids])
    return [ids[int(np.argmax(N @ n))] for n in edge_normals]


def build_sandwich() -> Product:
    """Triangular sandwich pack standing on its long side, with the film flap on the ridge.

    170 mm long side, 85 mm tall (a right-angled wedge cut from a square slice), 62 mm thick;
    the flap is a 50 x 14 x 5 mm fin on the apex ridge. 7 classes with background (Fig. 2).
    """
    W, H, D = 0.170, 0.085, 0.062
    tri = np.array([[-W / 2, -H / 2], [W / 2, -H / 2], [0.0, H / 2]])  # CCW: bottom, right, left edges
    edge_class = {0: 3, 1: 5, 2: 4}
    b = _MeshBuilder()
    b.loft(_prism_rings(tri, -D / 2, D / 2), lambda k, j: edge_class[j], 2, 1)
    b.box([-0.0025, H / 2 - 0.006, -0.025], [0.0025, H / 2 + 0.014, 0.025], lambda a, s: 6)
    mesh, tags = b.mesh()
    return Product(
        name="sandwich",
        mesh=mesh,
        face_labels=np.array(tags),
        classes=(*PRISM_CLASSES, SurfaceClass(6, "flap", YELLOW, "plastic")),
        front_class=1,
        resting_classes=(1, 2, 3, 4, 5),
        display_class=3,
        suction=SuctionSpec(graspable_classes=(1, 2, 3, 4, 5), edge_margin_m=0.012, mass_kg=0.18),
        description="Triangular sandwich pack (CSP-like), 170 x 85 x 62 mm, film flap on the ridge.",
        min_silhouette_iou=SILHOUETTE_BARS["sandwich"],
        segmenter_turns="sandwich" in SEGMENTER_TURNS,
    )


def build_riceball() -> Product:
    """Triangular rice ball (onigiri) in its film wrapper: rounded triangle 100 x 92 mm, 36 mm thick."""
    W, H, D, r = 0.100, 0.092, 0.036, 0.016
    corners = np.array([[-W / 2, -H / 2], [W / 2, -H / 2], [0.0, H / 2]])
    poly, _ = _rounded_polygon(corners, r, per_corner=10)
    poly = (poly - poly.mean(axis=0)) * np.array([W, H]) / np.ptp(poly, axis=0)  # outer size W x H
    edges = np.roll(poly, -1, axis=0) - poly
    normals = np.column_stack([edges[:, 1], -edges[:, 0]])
    side = _side_class_by_normal(normals, {3: np.array([0.0, -1.0]), 5: np.array([H, W / 2]), 4: np.array([-H, W / 2])})
    b = _MeshBuilder()
    b.loft(_prism_rings(poly, -D / 2, D / 2), lambda k, j: side[j], 2, 1)
    mesh, tags = b.mesh()
    return Product(
        name="riceball",
        mesh=mesh,
        face_labels=np.array(tags),
        classes=PRISM_CLASSES,
        front_class=1,
        resting_classes=(1, 2, 3),
        display_class=3,
        suction=SuctionSpec(graspable_classes=(1, 2), edge_margin_m=0.012, mass_kg=0.11),
        description="Triangular rice ball (onigiri) in film, 100 x 92 x 36 mm with 16 mm corner radius.",
        min_silhouette_iou=SILHOUETTE_BARS["riceball"],
        segmenter_turns="riceball" in SEGMENTER_TURNS,
    )


def build_cupsoup() -> Product:
    """Cup soup: a tapered paper cup (68 mm base, 90 mm rim, 80 mm tall) with a 94 mm foil lid.

    The side is printed all round, as real cups are, in three surface classes: the brand
    label (110 deg around +z, the front), the preparation/nutrition panel opposite it
    (110 deg around -z) and the plain side between them. The foil lid carries the printed
    "open here" mark of its pull tab, a 60 deg sector over the front. Any view of the side
    sees part of one of the two panels, and a view of the lid sees its mark, so the rotation
    about the cup axis is observable from every side (with the label alone, views with the
    label hidden left it free: 41% of an evaluation's frames failed there).
    """
    h, rb, rt, rl, tl, n = 0.080, 0.034, 0.045, 0.047, 0.003, 72
    az = np.linspace(0.0, 2 * np.pi, n, endpoint=False) + np.pi / n
    def ring(r, y):
        return np.column_stack([r * np.sin(az), np.full(n, y), r * np.cos(az)])

    def within(j, centre_rad, half_deg):  # is the edge/sector j centred within half_deg of centre_rad?
        return np.abs(np.angle(np.exp(1j * (az[j] + np.pi / n - centre_rad)))) < np.radians(half_deg)

    def side(k, j):
        return 3 if within(j, 0.0, 55) else 5 if within(j, np.pi, 55) else 4

    b = _MeshBuilder()
    b.loft([ring(rb, -h / 2), ring(rt, h / 2)], side, 2, 1)
    b.loft([ring(rl, h / 2 - 0.001), ring(rl, h / 2 + tl)], lambda k, j: 1, 1, lambda j: 6 if within(j, 0.0, 30) else 1)
    mesh, tags = b.mesh()
    return Product(
        name="cupsoup",
        mesh=mesh,
        face_labels=np.array(tags),
        classes=(
            SurfaceClass(1, "lid", YELLOW, "foil"),
            SurfaceClass(2, "bottom", GREEN, "paper"),
            SurfaceClass(3, "label", RED, "label"),
            SurfaceClass(4, "side", BLUE, "paper"),
            SurfaceClass(5, "back_panel", CYAN, "label"),
            SurfaceClass(6, "lid_mark", ORANGE, "label"),
        ),
        front_class=3,
        resting_classes=(2, 1),
        display_class=2,
        suction=SuctionSpec(graspable_classes=(1, 2, 3, 4, 5, 6), edge_margin_m=0.010, mass_kg=0.04),
        description="Cup soup: tapered cup 68/90 mm x 80 mm, foil lid with a printed tab mark, label and back panel.",
        min_silhouette_iou=SILHOUETTE_BARS["cupsoup"],
        segmenter_turns="cupsoup" in SEGMENTER_TURNS,
    )


def build_lunchbox() -> Product:
    """Lunchbox (bento): 190 x 45 x 140 mm tray under a 196 x 12 x 146 mm lid.

    The lid top carries the label (the front on the shelf); the box is 2-fold symmetric
    about its vertical axis (long and short sides look alike in pairs).
    """
    L, Hb, Wd, Ll, Hl, Wl = 0.190, 0.045, 0.140, 0.196, 0.012, 0.146
    b = _MeshBuilder()
    base_tags = {(0, -1): 4, (0, 1): 4, (2, -1): 3, (2, 1): 3, (1, -1): 5, (1, 1): 2}
    b.box([-L / 2, 0.0, -Wd / 2], [L / 2, Hb, Wd / 2], lambda a, s: base_tags[(a, s)])
    b.box([-Ll / 2, Hb - 0.002, -Wl / 2], [Ll / 2, Hb - 0.002 + Hl, Wl / 2], lambda a, s: 1 if (a, s) == (1, 1) else 2)
    mesh, tags = b.mesh()
    return Product(
        name="lunchbox",
        mesh=mesh,
        face_labels=np.array(tags),
        classes=(
            SurfaceClass(1, "lid", RED, "label"),
            SurfaceClass(2, "lid_rim", YELLOW, "plastic"),
            SurfaceClass(3, "long_side", BLUE, "film"),
            SurfaceClass(4, "short_side", CYAN, "film"),
            SurfaceClass(5, "bottom", GREEN, "plastic"),
        ),
        front_class=1,
        symmetries=(Symmetry("discrete", (0.0, 1.0, 0.0), 180.0),),
        resting_classes=(5, 1, 3),  # also stands on a long side (146 mm tall, 55 mm deep)
        display_class=5,
        suction=SuctionSpec(graspable_classes=(1, 3, 5), edge_margin_m=0.015, mass_kg=0.45),
        description="Lunchbox (bento) with lid, 196 x 55 x 146 mm overall; 2-fold symmetric about +y.",
    )


BUILDERS = {
    "sandwich": build_sandwich,
    "riceball": build_riceball,
    "cupsoup": build_cupsoup,
    "lunchbox": build_lunchbox,
}
