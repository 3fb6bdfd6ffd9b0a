"""The exact generator: a differentiable soft rasteriser of the product's labelled mesh.

It renders what the learned decoder G(q, t) approximates, the surface-label image of the
product at a pose, as class probabilities at any level, differentiably in ``q`` and ``t``,
with no training. It serves two purposes: a generator for a new product in seconds instead
of an hour of decoder training, and the reference that tells how much the learned decoder
loses (the evaluation reports both).

Rasterisation (after SoftRas, Liu et al. 2019): the camera-facing triangles are projected
into the level's pixels; each covers pixel ``p`` with ``D = sigmoid(d(p) / softness_px)``,
``d`` the signed screen distance of ``p`` to the triangle (positive inside); the product
covers ``p`` with ``min(1, sum D)`` (front faces tile the silhouette, so the sum is exact at
the edges they share), and that foreground is shared among the classes of the covering
triangles by a softmax over their inverse depths at ``p`` (``depth_softness``): a soft
z-buffer. As both softnesses go to 0 this is the hard rasteriser: the pixel centre
takes the class of the nearest triangle under it, i.e. the ray cast of
:class:`~c2f_pose_ros.rendering.raycast.LabelRenderer`.

Cost: only the pixels in the projected box of the batch are rasterised, so it is
``B x (visible triangles) x (box pixels)`` per call; meshes above ``max_faces`` are decimated
(quadric decimation, keeping each face's class by nearest centroid).

Shapes: B = batch, F = triangles, P = pixels, C = classes (0 = background).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import quat_to_matrix


@dataclass(frozen=True)
class SoftRasterConfig:
    """How soft the exact generator is.

    Attributes:
        softness_px: edge softness (sigmoid scale) in output pixels; ~0.35 px matches the
            area-averaged labels of the levels, smaller is sharper.
        depth_softness: soft z-buffer temperature, in inverse metres (1/z); 0.005 separates
            surfaces ~1 cm apart at 0.45 m by a factor of e^10.
        outside_decay: extra quadratic fall-off of a triangle's depth weight outside it, in
            (distance / softness)^2, so that depth only decides between covering triangles.
        max_faces: decimate meshes with more triangles than this, to about this many (more
            where the decimated mesh would show over 1% of the labels wrong: :func:`decimated`).
        margin_px: pixels rasterised around the projected box.
        tile_px: with more than ``dense_max_faces`` visible triangles, the box is cut into tiles
            of this side and each tile is shaded only by the triangles near it.
    """

    softness_px: float = 0.15
    depth_softness: float = 0.005
    outside_decay: float = 10.0
    max_faces: int = 300
    margin_px: int = 2
    tile_px: int = 8
    dense_max_faces: int = 32


# The labels a decimated mesh may get wrong, as a share of the product's pixels over DECIMATION_VIEWS
# seeded views at DECIMATION_VIEW_PX (measured, 24 views at 160 px: the 6-class cup soup 2.1% at 300
# triangles, 1.5% at 450, its label / back-panel borders moved; a scan-noisy planar carton 0.3-0.4% at
# any budget from 64 up, the noise floor of the check itself).
DECIMATION_MISMATCH_TOL = 0.01
DECIMATION_VIEWS = 24
DECIMATION_VIEW_PX = 160


def label_views(vertices: np.ndarray, faces: np.ndarray, face_classes: np.ndarray, n: int = DECIMATION_VIEWS,
                px: int = DECIMATION_VIEW_PX, seed: int = 0, like: np.ndarray | None = None) -> np.ndarray:
    """(n, px, px) ray-cast class ids of a labelled mesh seen from ``n`` seeded directions, filling ~80%
    of the image.

    Args:
        like: (V', 3) vertices of another mesh whose views these must be (same centre and scale:
            a decimated mesh seen as its original is); default ``vertices``.
    """
    import trimesh

    from c2f_pose_ros.core.geometry import make_transform, random_rotations
    from c2f_pose_ros.rendering.raycast import MeshRaycaster

    mesh = trimesh.Trimesh(vertices, faces, process=False)
    ref = np.asarray(vertices if like is None else like)
    centre = (ref.min(0) + ref.max(0)) / 2
    radius = float(np.linalg.norm(ref - centre, axis=1).max())
    z = 0.45
    f = 0.4 * px * z / radius
    cam = PinholeCamera(px, px, f, f, px / 2, px / 2)
    caster = MeshRaycaster(mesh)
    classes = np.asarray(face_classes)
    out = np.zeros((n, px, px), np.int64)
    for i, R in enumerate(random_rotations(n, np.random.default_rng(seed))):
        hits = caster.cast(make_transform(R, np.array([0.0, 0.0, z]) - R @ centre), cam)
        out[i][hits.mask] = classes[hits.face[hits.mask]]
    return out


def decimated(vertices: np.ndarray, faces: np.ndarray, face_classes: np.ndarray, max_faces: int,
              tol: float = DECIMATION_MISMATCH_TOL):
    """``(vertices, faces, face_classes)`` with about ``max_faces`` triangles and the labels it shows kept.

    Two quadric decimations (fast-simplification) compete at each budget: the whole mesh, each
    new face taking the class of the original face nearest to its centroid (it does not see class
    borders, so it moves them, and a small class can vanish: the cup soup's lid mark, 2% of its
    surface, had no triangle left at 64); and each class region on its own with its border kept
    (no edge touching it collapses, so the borders stay exactly where they were, but a region
    whose border is finely divided cannot shrink far: a subdivided box). The budget is doubled,
    up to the full mesh, until one of them gives label images (:func:`label_views`) that differ
    from the full mesh's on at most ``tol`` of the product's pixels; the one with fewer triangles
    wins.
    """
    classes = np.asarray(face_classes)
    if len(faces) <= max_faces:
        return vertices, faces, classes
    reference = label_views(vertices, faces, classes)
    budget = max_faces
    while budget < len(faces):
        passing = []
        for v, f, c in (_decimate_whole(vertices, faces, classes, budget), _decimate_by_class(vertices, faces, classes, budget)):
            views = label_views(v, f, c, like=vertices)
            seen = np.logical_or(reference > 0, views > 0).sum()
            if len(f) < len(faces) and np.count_nonzero(views != reference) <= tol * max(seen, 1):
                passing.append((v, f, c))
        if passing:
            return min(passing, key=lambda m: len(m[1]))
        budget *= 2
    return vertices, faces, classes


def _decimate_whole(vertices, faces, classes, budget: int):
    """The whole mesh to ``budget`` triangles; each new face takes its nearest original face's class."""
    import fast_simplification
    from scipy.spatial import cKDTree

    v, f = fast_simplification.simplify(np.asarray(vertices, np.float64), np.asarray(faces, np.int32), target_count=budget)
    _, nearest = cKDTree(np.asarray(vertices)[np.asarray(faces)].mean(axis=1)).query(v[f].mean(axis=1))  # triangle centres
    return v, f, classes[nearest]


def _decimate_by_class(vertices, faces, classes, budget: int):
    """Each class region to its share of ``budget`` triangles, its border vertices kept in place."""
    import fast_simplification

    vs, fs, cs, offset = [], [], [], 0
    for c in np.unique(classes):
        used, inverse = np.unique(np.asarray(faces)[classes == c], return_inverse=True)
        v, f = np.asarray(vertices, np.float64)[used], inverse.reshape(-1, 3).astype(np.int32)
        share = max(round(budget * len(f) / len(faces)), 1)
        if len(f) > share:
            v, f = fast_simplification.simplify(v, f, target_count=share, preserve_border=True)
        vs.append(v)
        fs.append(np.asarray(f, np.int64) + offset)
        cs.append(np.full(len(f), c))
        offset += len(v)
    return np.concatenate(vs), np.concatenate(fs), np.concatenate(cs)


class SoftRasterizer(torch.nn.Module):
    """Class probabilities of a labelled mesh at poses, differentiable in (q, t).

    Args:
        vertices: (V, 3) mesh vertices in the object frame, metres.
        faces: (F, 3) vertex indices, counter-clockwise seen from outside (outward normals).
        face_classes: (F,) class id (>= 1) of each face.
        num_classes: classes including background.
    """

    def __init__(self, vertices, faces, face_classes, num_classes: int, config: SoftRasterConfig = SoftRasterConfig()) -> None:
        super().__init__()
        v, f, c = decimated(np.asarray(vertices, np.float64), np.asarray(faces, np.int64), np.asarray(face_classes, np.int64), config.max_faces)
        if c.min() < 1 or c.max() >= num_classes:
            raise ValueError(f"face classes must be in 1..{num_classes - 1}, got {c.min()}..{c.max()}")
        self.config = config
        self.num_classes = num_classes
        self.register_buffer("vertices", torch.tensor(v, dtype=torch.float32))
        self.register_buffer("faces", torch.tensor(f, dtype=torch.long))
        self.register_buffer("class_onehot", F.one_hot(torch.tensor(c), num_classes)[:, 1:].float())  # (F, C-1)
        # Face normals from the winding, turned outward as a whole (positive signed volume).
        tri = v[f]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        if np.einsum("ij,ij->", tri[:, 0], n) < 0:
            n = -n
        self.register_buffer("normals", torch.tensor(n / np.linalg.norm(n, axis=1, keepdims=True).clip(1e-12), dtype=torch.float32))

    def forward(self, q: torch.Tensor, t: torch.Tensor, camera: PinholeCamera, softness_px: float | None = None,
                depth_softness: float | None = None) -> torch.Tensor:
        """(B, C, H, W) class probabilities of the mesh at ``(q, t)`` in ``camera``.

        Args:
            q: (B, 4) XYZW (any norm); t: (B, 3) metres in the camera optical frame.
            softness_px, depth_softness: override the config's (e.g. near 0 for the hard limit).
        """
        cfg = self.config
        sigma = cfg.softness_px if softness_px is None else softness_px
        gamma = cfg.depth_softness if depth_softness is None else depth_softness
        B = q.shape[0]
        dtype = torch.float64 if q.dtype == torch.float64 else torch.float32
        R = quat_to_matrix(q.to(dtype))
        v_cam = self.vertices.to(dtype) @ R.transpose(-1, -2) + t.to(dtype)[:, None, :]  # (B, V, 3)
        z = v_cam[..., 2].clamp_min(1e-4)
        uv = torch.stack([camera.fx * v_cam[..., 0] / z + camera.cx, camera.fy * v_cam[..., 1] / z + camera.cy], dim=-1)  # (B, V, 2)
        H, W = camera.height, camera.width
        out = torch.zeros(B, self.num_classes, H, W, dtype=dtype, device=q.device)
        out[:, 0] = 1.0
        # One box per hypothesis, all of the batch's largest size (clipped to the image).
        with torch.no_grad():
            lo = uv.amin(1).floor() - cfg.margin_px  # (B, 2)
            hi = uv.amax(1).ceil() + cfg.margin_px
            vis = (hi[:, 0] >= 0) & (hi[:, 1] >= 0) & (lo[:, 0] <= W - 1) & (lo[:, 1] <= H - 1)
            if not bool(vis.any()):
                return out  # every hypothesis is outside the image
            size = (hi - lo + 1)[vis].amax(0).clamp_max(torch.tensor([W, H], dtype=dtype)).long()
            wb, hb = int(size[0]), int(size[1])
            x0 = lo[:, 0].clamp(0, W - wb).long()
            y0 = lo[:, 1].clamp(0, H - hb).long()
        tri = uv[:, self.faces]  # (B, F, 3, 2)
        iz = (1.0 / z)[:, self.faces]  # (B, F, 3) inverse depth at the corners
        a, b, c = tri[:, :, 0], tri[:, :, 1], tri[:, :, 2]
        area2 = (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])  # (B, F)
        # Back-face culling in 3D: a face is seen when its outward normal points at the camera.
        with torch.no_grad():
            n_cam = self.normals.to(dtype) @ R.transpose(-1, -2)  # (B, F, 3)
            facing = ((n_cam * v_cam[:, self.faces[:, 0]]).sum(-1) < 0) & (area2.abs() > 1e-9)
        keep = facing.any(0)
        if not bool(keep.any()):
            return out
        a, b, c, area2, iz, facing = a[:, keep], b[:, keep], c[:, keep], area2[:, keep], iz[:, keep], facing[:, keep]
        onehot = self.class_onehot[keep].to(dtype)  # (F, C-1)
        sgn = torch.sign(area2)
        py, px = torch.meshgrid(torch.arange(hb, dtype=dtype), torch.arange(wb, dtype=dtype), indexing="ij")
        origin = torch.stack([x0, y0], -1).to(dtype)  # (B, 2)
        ts = cfg.tile_px
        nF = a.shape[1]
        if nF <= cfg.dense_max_faces or hb * wb <= ts * ts:
            # Every visible triangle against every pixel of the box: (B, 1, F, P).
            pix = (torch.stack([px.reshape(-1), py.reshape(-1)], dim=-1)[None] + origin[:, None])[:, None]  # (B, 1, P, 2)
            g = lambda x: x[:, None]  # noqa: E731
            cls = self._shade(g(a), g(b), g(c), g(iz), g(sgn), g(facing), onehot[None, None], pix, sigma, gamma)  # (B, 1, C-1, P)
            cls = cls[:, 0].reshape(B, -1, hb, wb)
        else:
            # Tiles of ts x ts pixels, each against the triangles whose box (grown by the distance
            # where a triangle's weight vanishes) overlaps it: (B, T, K, P) with K << F.
            nty, ntx = -(-hb // ts), -(-wb // ts)
            ty, tx = torch.meshgrid(torch.arange(nty), torch.arange(ntx), indexing="ij")
            corner = torch.stack([tx.reshape(-1), ty.reshape(-1)], -1).to(dtype) * ts  # (T, 2) tile corners in box pixels
            with torch.no_grad():
                reach = 12.0 * max(sigma, 0.05) + 0.5
                tri_lo = torch.minimum(torch.minimum(a, b), c) - origin[:, None] - reach  # (B, F, 2)
                tri_hi = torch.maximum(torch.maximum(a, b), c) - origin[:, None] + reach
                over = ((tri_hi[:, None] >= corner[None, :, None]) & (tri_lo[:, None] <= corner[None, :, None] + ts - 1)).all(-1)  # (B, T, F)
                over &= facing[:, None]
                K = max(int(over.sum(-1).max()), 1)
                order = torch.argsort((~over).to(torch.int8), dim=-1, stable=True)[..., :K]  # (B, T, K) overlapping first
                valid = torch.gather(over, -1, order)
            bi = torch.arange(B)[:, None, None]
            lp = torch.stack(torch.meshgrid(torch.arange(ts, dtype=dtype), torch.arange(ts, dtype=dtype), indexing="ij")[::-1], -1).reshape(-1, 2)
            pix = origin[:, None, None] + corner[None, :, None] + lp[None, None]  # (B, T, P, 2)
            cls = self._shade(a[bi, order], b[bi, order], c[bi, order], iz[bi, order], sgn[bi, order], valid, onehot[order], pix, sigma, gamma)
            cls = cls.reshape(B, nty, ntx, -1, ts, ts).permute(0, 3, 1, 4, 2, 5).reshape(B, -1, nty * ts, ntx * ts)[:, :, :hb, :wb]
        box = torch.cat([(1.0 - cls.sum(1, keepdim=True)).clamp_min(0.0), cls], dim=1)
        for i in range(B):
            out[i, :, int(y0[i]) : int(y0[i]) + hb, int(x0[i]) : int(x0[i]) + wb] = box[i]
        return out

    def _shade(self, a, b, c, iz, sgn, valid, onehot, p, sigma: float, gamma: float) -> torch.Tensor:
        """Class probabilities (B, T, C-1, P) of pixels ``p`` (B, T, P, 2) under triangles (B, T, K, ...).

        ``a, b, c``: (B, T, K, 2) screen corners; ``iz``: (B, T, K, 3) their inverse depths; ``sgn``:
        (B, T, K) orientation; ``valid``: (B, T, K) triangles that count; ``onehot``: (B|1, T|1, K, C-1).
        """
        px, py = p[:, :, None, :, 0], p[:, :, None, :, 1]  # (B, T, 1, P)
        s = sgn[..., None]

        def edge(e0, e1):
            """Signed distance (B, T, K, P) of the pixels to the line e0 -> e1, positive on the inside."""
            d = e1 - e0
            cross = d[..., 0, None] * (py - e0[..., 1, None]) - d[..., 1, None] * (px - e0[..., 0, None])
            return s * cross / d.norm(dim=-1).clamp_min(1e-9)[..., None]

        e_bc, e_ca, e_ab = edge(b, c), edge(c, a), edge(a, b)
        dist = torch.minimum(torch.minimum(e_bc, e_ca), e_ab)  # inside > 0
        # Barycentrics from the edge functions, clamped to the triangle so that a triangle's depth
        # at a pixel outside it is its nearest point's, not an extrapolation.
        lens = torch.stack([(c - b).norm(dim=-1), (a - c).norm(dim=-1), (b - a).norm(dim=-1)], dim=-1)  # (B, T, K, 3)
        area2 = ((b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])).abs().clamp_min(1e-9)
        lam = torch.stack([e_bc * lens[..., 0:1], e_ca * lens[..., 1:2], e_ab * lens[..., 2:3]], dim=-1) / area2[..., None, None]  # (B, T, K, P, 3)
        lam = lam.clamp_min(0)
        lam = lam / lam.sum(-1, keepdim=True).clamp_min(1e-9)
        izp = (lam * iz[..., None, :]).sum(-1)  # (B, T, K, P)
        neg = torch.finfo(dist.dtype).min / 4
        seen = valid[..., None]
        if sigma > 0:
            cov = torch.sigmoid(dist / sigma)
            # Depth may only decide between triangles that cover the pixel: outside a triangle its
            # weight also falls quadratically with the distance, so a nearer neighbour does not
            # win pixels past the edge they share (a triangle 1 px away is e^-80 behind).
            log_w = F.logsigmoid(dist / sigma) - self.config.outside_decay * torch.relu(-dist / sigma) ** 2
        else:
            cov = (dist > 0).to(dist.dtype)
            log_w = torch.where(dist > 0, torch.zeros_like(dist), torch.full_like(dist, neg))
        cov = torch.where(seen, cov, torch.zeros_like(cov))
        log_w = torch.where(seen, log_w, torch.full_like(log_w, neg))
        # Foreground: the sum of the coverages, so two triangles meeting at an edge cover it fully
        # (a union 1 - prod(1 - D) would leave a seam); overlaps (concave parts) clamp at 1.
        fg = cov.sum(2).clamp_max(1.0)  # (B, T, P)
        if gamma > 0:
            w = torch.softmax(log_w + izp / gamma, dim=2)  # the soft z-buffer
        else:  # the hard z-buffer: the nearest triangle under the pixel centre
            w = F.one_hot(torch.where(seen & (dist > 0), izp, torch.full_like(izp, -1e9)).argmax(2), izp.shape[2]).movedim(-1, 2).to(dist.dtype)
        oh = onehot.expand(*w.shape[:3], onehot.shape[-1]).to(w.dtype)
        return torch.einsum("btkp,btkc->btcp", w, oh) * fg[:, :, None]
