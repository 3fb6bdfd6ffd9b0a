"""Scan-like example meshes made independently of the product code (``c2f_example_meshes``).

Writes ``carton.obj`` (a 210 x 158 x 72 mm box) and ``soup_can.obj`` (a 67 mm x 101 mm
cylinder, 48 sides): trimesh primitives in millimetres, as scans usually are, subdivided and
with Gaussian vertex noise (0.2 / 0.15 mm std) like a scanner's, then adds each with
``c2f_add_product`` (automatic labels, symmetries, preview sheet) into ``OUT/<name>/``. They are
the onboarding examples the evaluation scores with the exact generator (README, "The exact
generator against the learned decoder"); the seed makes them the same on every machine.

Example:
    c2f_example_meshes --out runs/onboard
    c2f_evaluate --products runs/onboard/carton runs/onboard/soup_can --cases gt --generators exact
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import trimesh

from c2f_pose_ros.tools import add_product


def example_meshes(seed: int = 0) -> dict[str, trimesh.Trimesh]:
    """The example meshes by name, in millimetres."""
    rng = np.random.default_rng(seed)
    carton = trimesh.creation.box(extents=(210.0, 158.0, 72.0))
    for _ in range(3):
        carton = carton.subdivide()
    carton.vertices += rng.normal(0.0, 0.2, carton.vertices.shape)
    can = trimesh.creation.cylinder(radius=33.5, height=101.0, sections=48)
    can = can.subdivide()
    can.vertices += rng.normal(0.0, 0.15, can.vertices.shape)
    # Stand the can on +y (the catalogue's up), as a user would model it.
    can.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1.0, 0.0, 0.0]))
    return {"carton": carton, "soup_can": can}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, required=True, help="folder for the meshes and the product folders")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for name, mesh in example_meshes(args.seed).items():
        path = args.out / f"{name}.obj"
        mesh.export(path)
        code = add_product.main(["--mesh", str(path), "--name", name, "--units", "mm", "--out", str(args.out)])
        if code:
            return code
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
