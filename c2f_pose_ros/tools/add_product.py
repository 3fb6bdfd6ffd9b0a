"""Add a product from your own mesh (``c2f_add_product``).

Reads OBJ, PLY, STL, OFF or glTF/GLB (anything ``trimesh.load`` reads as triangles;
a multi-mesh scene is concatenated), converts units to metres, moves the origin to the
bounding-box centre, labels the surfaces (from a sidecar file with one class id per face,
or automatically from the face normals), detects symmetries, and writes the product
folder plus a label preview sheet to check by eye.

The product is usable at once: pose_node's default ``generator:=auto`` renders it with the exact
generator when it has no trained decoder. ``--train-decoder-min`` / ``--train-segmenter-min``
also train its decoder and segmenter into the product folder (progress bars, time budgets,
checkpoints that ``c2f_train_decoder --resume`` / ``c2f_train_segmenter --resume`` continue).
Photos of the product's faces in ``<folder>/look/<class id>.png`` give the segmenter's training
images the product's real print.

Example:
    c2f_add_product --mesh cracker_box.obj --name cracker_box --units mm --out ~/products
    export C2F_PRODUCT_PATH=~/products
    c2f_add_product --mesh cracker_box.obj --name cracker_box --out ~/products --train-segmenter-min 30
"""

from __future__ import annotations

import argparse
import re
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import trimesh

from c2f_pose_ros.products.builders import BLUE, CYAN, GREEN, MAGENTA, ORANGE, RED, YELLOW
from c2f_pose_ros.products.labeling import auto_labels, detect_symmetries, read_sidecar_labels
from c2f_pose_ros.products.model import Product, SuctionSpec, SurfaceClass, Symmetry
from c2f_pose_ros.rendering.preview import label_sheet, save_rgb

UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
PALETTE = (RED, BLUE, GREEN, CYAN, MAGENTA, YELLOW, ORANGE, (120, 120, 120), (150, 90, 40), (90, 160, 255), (255, 150, 200), (0, 120, 120))


def load_mesh(path: Path, units: str = "auto") -> trimesh.Trimesh:
    """Load ``path`` as one triangle mesh in metres, origin at the bounding-box centre.

    ``units="auto"`` takes millimetres when the largest extent exceeds 3 (a grocery item
    is never 3 m long) and metres otherwise.

    Raises:
        ValueError: nothing triangular in the file, or unknown units.
    """
    loaded = trimesh.load(path, force="mesh", process=False)
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise ValueError(f"{path}: no triangle mesh found")
    mesh = trimesh.Trimesh(loaded.vertices, loaded.faces, process=True, validate=True)
    if units == "auto":
        units = "mm" if mesh.extents.max() > 3.0 else "m"
    if units not in UNITS:
        raise ValueError(f"unknown units {units!r}; use one of {list(UNITS)} or 'auto'")
    mesh.apply_scale(UNITS[units])
    mesh.apply_translation(-mesh.bounds.mean(axis=0))
    return mesh


def product_from_mesh(
    mesh: trimesh.Trimesh,
    name: str,
    labels: np.ndarray | None = None,
    max_classes: int = 8,
    front_class: int | None = None,
    symmetries: list[dict] | None = None,
    edge_margin_m: float = 0.012,
    mass_kg: float = 0.2,
) -> Product:
    """Build a :class:`Product` from a metric, centred mesh (labels automatic when None)."""
    if not re.fullmatch(r"[a-z0-9_]+", name):
        raise ValueError(f"product name must be lower-case letters, digits and '_', got {name!r}")
    labels = auto_labels(mesh, max_classes=max_classes) if labels is None else np.asarray(labels, dtype=np.int64)
    k = int(labels.max())
    classes = tuple(SurfaceClass(i, f"surface_{i}", PALETTE[(i - 1) % len(PALETTE)]) for i in range(1, k + 1))
    syms = detect_symmetries(mesh, labels) if symmetries is None else symmetries
    areas = np.bincount(labels, weights=mesh.area_faces, minlength=k + 1)
    # Flat classes (90% of their area within 15 deg of the mean normal, so a scan's noisy small
    # triangles do not disqualify a flat lid; a 60 deg sector of a can's side has ~50%) are
    # graspable and can rest on a table.
    flat = []
    for c in range(1, k + 1):
        n, a = mesh.face_normals[labels == c], mesh.area_faces[labels == c]
        mean = (n * a[:, None]).sum(0)
        mean /= max(np.linalg.norm(mean), 1e-12)
        if a[n @ mean > np.cos(np.radians(15))].sum() >= 0.9 * a.sum():
            flat.append(c)
    front = int(front_class) if front_class is not None else int(np.argmax(areas[1:]) + 1)
    return Product(
        name=name,
        mesh=mesh,
        face_labels=labels,
        classes=classes,
        front_class=front,
        symmetries=tuple(Symmetry(s["kind"], tuple(s["axis"]), float(s["angle_deg"])) for s in syms),
        resting_classes=tuple(flat),
        suction=SuctionSpec(graspable_classes=tuple(flat), edge_margin_m=edge_margin_m, mass_kg=mass_kg),
        description=f"added from a user mesh by c2f_add_product ({len(mesh.faces)} faces)",
    )


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mesh", type=Path, required=True, help="OBJ/PLY/STL/OFF/glTF/GLB mesh")
    ap.add_argument("--name", required=True, help="product id (lower-case, digits, _)")
    ap.add_argument("--out", type=Path, default=Path("products"), help="catalogue folder; the product goes to OUT/NAME")
    ap.add_argument("--units", default="auto", help="units of the mesh: m, cm, mm or auto (default)")
    ap.add_argument("--labels", type=Path, default=None, help="sidecar text file: one class id (>=1) per face, in face order")
    ap.add_argument("--max-classes", type=int, default=8, help="most surface classes for automatic labels")
    ap.add_argument("--front", type=int, default=None, help="class id of the front face (default: the largest class)")
    ap.add_argument("--no-symmetry", action="store_true", help="do not detect symmetries")
    ap.add_argument("--edge-margin-m", type=float, default=0.012, help="suction edge margin, metres")
    ap.add_argument("--mass-kg", type=float, default=0.2, help="product mass for the payload, kg")
    ap.add_argument("--generator", default="auto", choices=("auto", "learned", "exact"),
                    help="the G(q, t) pose_node uses for it (auto: learned once trained, exact until then)")
    ap.add_argument("--train-decoder-min", type=float, default=0.0, help="also train its decoder for this many minutes (0: no)")
    ap.add_argument("--train-segmenter-min", type=float, default=0.0, help="also train its segmenter for this many minutes (0: no)")
    args = ap.parse_args(argv)
    try:
        if args.labels is not None:
            # Sidecar labels refer to the file's own face order: keep it (no processing).
            raw = trimesh.load(args.mesh, force="mesh", process=False)
            mesh = trimesh.Trimesh(raw.vertices, raw.faces, process=False)
            units = args.units if args.units != "auto" else ("mm" if mesh.extents.max() > 3.0 else "m")
            mesh.apply_scale(UNITS[units])
            mesh.apply_translation(-mesh.bounds.mean(axis=0))
            labels = read_sidecar_labels(args.labels, len(mesh.faces))
        else:
            mesh = load_mesh(args.mesh, args.units)
            labels = None
        product = product_from_mesh(
            mesh,
            args.name,
            labels=labels,
            max_classes=args.max_classes,
            front_class=args.front,
            symmetries=[] if args.no_symmetry else None,
            edge_margin_m=args.edge_margin_m,
            mass_kg=args.mass_kg,
        )
    except (ValueError, KeyError, OSError) as exc:
        ap.exit(2, f"c2f_add_product: error: {exc}\n")
    product = replace(product, generator=args.generator)
    folder = product.save(args.out / args.name)
    save_rgb(folder / "labels_preview.png", label_sheet(product))
    print(f"wrote {folder}: {len(product.mesh.faces)} faces, {product.num_classes - 1} surface classes, "
          f"front class {product.front_class}, symmetries {[s.kind + ' ' + str(s.angle_deg) for s in product.symmetries]}")
    print(f"check the labels in {folder / 'labels_preview.png'}; edit {folder / 'product.yaml'} to rename classes")
    progress = sys.stderr.isatty()
    if args.train_decoder_min > 0:
        from c2f_pose_ros.models.decoder_training import train_decoder

        path = train_decoder(str(folder), folder / f"{product.name}_crop.pt", budget_s=args.train_decoder_min * 60, progress=progress,
                             command=f"c2f_add_product --train-decoder-min {args.train_decoder_min}")
        print(f"decoder: {path} (pose_node finds it in the product folder)")
    if args.train_segmenter_min > 0:
        from c2f_pose_ros.models.segnet_training import train_segmenter

        path = train_segmenter(str(folder), folder / f"{product.name}_segnet.pt", args.train_segmenter_min * 60, progress=progress,
                               command=f"c2f_add_product --train-segmenter-min {args.train_segmenter_min}")
        print(f"segmenter: {path} (segmentation_node finds it in the product folder)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
