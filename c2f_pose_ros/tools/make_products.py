"""Write the four shipped products' files from their parametric CAD (``c2f_make_products``)."""

from __future__ import annotations

import argparse
from pathlib import Path

from c2f_pose_ros.products import DATA_DIR
from c2f_pose_ros.products.builders import BUILDERS
from c2f_pose_ros.rendering.preview import label_sheet, save_rgb


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=Path, default=DATA_DIR, help="catalogue folder to write (default: the package's data)")
    ap.add_argument("--preview-dir", type=Path, default=None, help="also write <name>_labels.png label sheets here")
    ap.add_argument("names", nargs="*", default=list(BUILDERS), help="products to write (default: all)")
    args = ap.parse_args(argv)
    for name in args.names:
        if name not in BUILDERS:
            ap.error(f"unknown product {name!r}; choose from {list(BUILDERS)}")
        product = BUILDERS[name]()
        folder = product.save(args.out / name)
        print(f"{name}: {len(product.mesh.faces)} faces, {product.num_classes} classes -> {folder}")
        if args.preview_dir:
            args.preview_dir.mkdir(parents=True, exist_ok=True)
            save_rgb(args.preview_dir / f"{name}_labels.png", label_sheet(product))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
