"""Surface labels for a user's mesh: from a sidecar file, or automatic from face normals.

Automatic labels cluster the area-weighted face normals on the sphere (k-means seeded by
farthest points), then merge clusters whose mean normals are closer than
``merge_angle_deg``. A box gives its 6 faces; a cylinder gives lid, bottom and side
sectors; coplanar facets always share a class. Class ids are ordered by area, largest
first.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from c2f_pose_ros.core.geometry import rotation_about


def read_sidecar_labels(path: str | Path, num_faces: int) -> np.ndarray:
    """Read one integer class id (>= 1) per face from a text file (``#`` comments allowed).

    Raises:
        ValueError: wrong count or ids < 1, with the numbers in the message.
    """
    labels = np.loadtxt(path, dtype=np.int64, ndmin=1, comments="#", delimiter=None)
    if labels.shape != (num_faces,):
        raise ValueError(f"{path}: {labels.size} labels for a mesh of {num_faces} faces")
    if labels.min() < 1:
        raise ValueError(f"{path}: class ids must be >= 1 (0 is background), got min {labels.min()}")
    # Re-number to 1..K in order of first appearance so ids are contiguous.
    _, inv = np.unique(labels, return_inverse=True)
    return inv.astype(np.int64) + 1


def auto_labels(mesh: trimesh.Trimesh, max_classes: int = 8, merge_angle_deg: float = 30.0, iterations: int = 30,
                smooth_angle_deg: float = 20.0, smooth_rounds: int = 3) -> np.ndarray:
    """(F,) class ids 1..K from the face normals of ``mesh`` (K <= max_classes), largest area first.

    Scanned meshes have noisy normals, which would fray the borders between classes into slivers:
    the normals are first averaged with their neighbours' across edges flatter than
    ``smooth_angle_deg`` (so real edges stay sharp), ``smooth_rounds`` times, and after clustering
    a face whose smooth-edge neighbours mostly agree on another class joins it.
    """
    if max_classes < 1:
        raise ValueError(f"max_classes must be >= 1, got {max_classes}")
    N = np.asarray(mesh.face_normals, dtype=np.float64)
    A = np.asarray(mesh.area_faces, dtype=np.float64)
    if len(N) == 0:
        raise ValueError("the mesh has no faces")
    smooth = mesh.face_adjacency[mesh.face_adjacency_angles < np.radians(smooth_angle_deg)]
    for _ in range(smooth_rounds):
        S = N * A[:, None]
        np.add.at(S, smooth[:, 0], N[smooth[:, 1]] * A[smooth[:, 1], None])
        np.add.at(S, smooth[:, 1], N[smooth[:, 0]] * A[smooth[:, 0], None])
        N = S / np.maximum(np.linalg.norm(S, axis=1, keepdims=True), 1e-12)
    # Farthest-point seeds on the sphere, starting from the largest face.
    seeds = [int(np.argmax(A))]
    for _ in range(max_classes - 1):
        d = np.min(1.0 - N @ N[seeds].T, axis=1)
        seeds.append(int(np.argmax(d * (A > 0))))
    C = N[seeds].copy()
    for _ in range(iterations):
        assign = np.argmax(N @ C.T, axis=1)
        newC = np.zeros_like(C)
        np.add.at(newC, assign, N * A[:, None])
        norms = np.linalg.norm(newC, axis=1, keepdims=True)
        C = np.where(norms > 1e-12, newC / np.maximum(norms, 1e-12), C)
    assign = np.argmax(N @ C.T, axis=1)
    # Merge clusters whose mean normals are within merge_angle_deg.
    cos_merge = np.cos(np.radians(merge_angle_deg))
    parent = list(range(len(C)))

    def root(i: int) -> int:
        while parent[i] != i:
            i = parent[i]
        return i

    for i in range(len(C)):
        for j in range(i + 1, len(C)):
            if C[i] @ C[j] > cos_merge:
                parent[root(j)] = root(i)
    assign = np.array([root(a) for a in assign])
    # Slivers: a face joins the class most of its smooth-edge neighbours share (by area).
    for _ in range(smooth_rounds):
        votes = np.zeros((len(N), len(C)))
        np.add.at(votes, (smooth[:, 0], assign[smooth[:, 1]]), A[smooth[:, 1]])
        np.add.at(votes, (smooth[:, 1], assign[smooth[:, 0]]), A[smooth[:, 0]])
        total = votes.sum(axis=1)
        best = np.argmax(votes, axis=1)
        flip = (best != assign) & (votes[np.arange(len(N)), best] > 0.5 * total)
        if not flip.any():
            break
        assign = np.where(flip, best, assign)
    # Coplanar facets share a class: take the area-majority class of each facet.
    for facet in mesh.facets:
        vals, counts = np.unique(assign[facet], return_counts=True)
        assign[facet] = vals[np.argmax(counts)]
    ids, inv = np.unique(assign, return_inverse=True)
    area = np.bincount(inv, weights=A)
    order = np.argsort(-area)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return rank[inv].astype(np.int64) + 1


def detect_symmetries(mesh: trimesh.Trimesh, labels: np.ndarray, tol_frac: float = 0.01, n_points: int = 3000, seed: int = 0) -> list[dict]:
    """Symmetries of the *labelled* mesh about the object axes through the origin.

    A rotation is a symmetry when every sampled surface point lands within
    ``tol_frac`` x diameter of a surface point of the same class. All tested angles
    (60, 72, 90, 120, 180 deg) passing means a continuous symmetry.

    Returns:
        ``[{"kind": ..., "axis": [...], "angle_deg": ...}]`` as in ``product.yaml``.
    """
    from scipy.spatial import cKDTree

    pts, fid = trimesh.sample.sample_surface_even(mesh, n_points, seed=seed)
    lab = np.asarray(labels)[fid]
    # Tolerance: the requested share of the diagonal plus the sampling's own point spacing.
    spacing = float(np.sqrt(mesh.area / n_points))
    tol = tol_frac * float(np.linalg.norm(mesh.extents)) + 2.0 * spacing
    trees = {c: cKDTree(pts[lab == c]) for c in np.unique(lab)}
    out = []
    for axis in np.eye(3):
        ok = []
        for angle in (180.0, 120.0, 90.0, 72.0, 60.0):
            R = rotation_about(axis, np.radians(angle))
            moved = pts @ R.T
            good = all(np.quantile(trees[c].query(moved[lab == c], k=1)[0], 0.99) < tol for c in trees)
            ok.append((angle, good))
        passing = [a for a, g in ok if g]
        if len(passing) == len(ok):
            out.append({"kind": "continuous", "axis": axis.tolist(), "angle_deg": 5.0})
        elif passing:
            out.append({"kind": "discrete", "axis": axis.tolist(), "angle_deg": float(min(passing))})
    return out
