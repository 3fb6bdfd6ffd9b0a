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
        max_faces: decimate meshes with more triangles than this.
        margin_px: pixels rasterised around the projected box.
    """

    softness_px: float = 0.15
    depth_softness: float = 0.005
    outside_decay: float = 10.0
    max_faces: int = 300
    margin_px: int = 2


def decimated(vertices: np.ndarray, faces: np.ndarray, face_classes: np.ndarray, max_faces: int):
    """``(vertices, faces, face_classes)`` with at most ``max_faces`` triangles.

    Quadric decimation (trimesh / fast-simplification); each new face takes the class of the
    original face nearest to its centroid.
    """
    if len(faces) <= max_faces:
        return vertices, faces, face_classes
    import trimesh
    from scipy.spatial import cKDTree

    mesh = trimesh.Trimesh(vertices, faces, process=False)
    small = mesh.simplify_quadric_decimation(face_count=max_faces)
    _, nearest = cKDTree(mesh.triangles_center).query(small.triangles_center)
    return np.asarray(small.vertices), np.asarray(small.faces), np.asarray(face_classes)[nearest]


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
        onehot = self.class_onehot[keep].to(dtype)
        py, px = torch.meshgrid(torch.arange(hb, dtype=dtype), torch.arange(wb, dtype=dtype), indexing="ij")
        p = torch.stack([px.reshape(-1), py.reshape(-1)], dim=-1)[None] + torch.stack([x0, y0], -1).to(dtype)[:, None]  # (B, P, 2)
        sgn = torch.sign(area2)[..., None]  # (B, F, 1)

        def edge(e0, e1):
            """Signed distance (B, F, P) of the pixels to the line e0 -> e1, positive on the inside."""
            d = e1 - e0
            cross = d[..., None, 0] * (p[:, None, :, 1] - e0[..., None, 1]) - d[..., None, 1] * (p[:, None, :, 0] - e0[..., None, 0])
            return sgn * cross / d.norm(dim=-1).clamp_min(1e-9)[..., None]

        e_bc, e_ca, e_ab = edge(b, c), edge(c, a), edge(a, b)
        dist = torch.minimum(torch.minimum(e_bc, e_ca), e_ab)  # (B, F, P) inside > 0
        # Barycentrics from the edge functions, clamped to the triangle so that a triangle's depth
        # at a pixel outside it is its nearest point's, not an extrapolation.
        lens = torch.stack([(c - b).norm(dim=-1), (a - c).norm(dim=-1), (b - a).norm(dim=-1)], dim=-1)  # (B, F, 3)
        denom = area2.abs()[..., None].clamp_min(1e-9)
        lam = torch.stack([e_bc * lens[..., 0:1], e_ca * lens[..., 1:2], e_ab * lens[..., 2:3]], dim=-1) / denom[..., None]  # (B, F, P, 3)
        lam = lam.clamp_min(0)
        lam = lam / lam.sum(-1, keepdim=True).clamp_min(1e-9)
        izp = (lam * iz[:, :, None, :]).sum(-1)  # (B, F, P)
        neg = torch.finfo(dtype).min / 4
        seen = facing[..., None]
        if sigma > 0:
            cov = torch.sigmoid(dist / sigma)
            # Depth may only decide between triangles that cover the pixel: outside a triangle its
            # weight also falls quadratically with the distance, so a nearer neighbour does not
            # win pixels past the edge they share (a triangle 1 px away is e^-80 behind).
            log_w = F.logsigmoid(dist / sigma) - cfg.outside_decay * torch.relu(-dist / sigma) ** 2
        else:
            cov = (dist > 0).to(dtype)
            log_w = torch.where(dist > 0, torch.zeros_like(dist), torch.full_like(dist, neg))
        cov = torch.where(seen, cov, torch.zeros_like(cov))
        log_w = torch.where(seen, log_w, torch.full_like(log_w, neg))
        # Foreground: the sum of the coverages, so two triangles meeting at an edge cover it fully
        # (a union 1 - prod(1 - D) would leave a seam); overlaps (concave parts) clamp at 1.
        fg = cov.sum(1).clamp_max(1.0)  # (B, P)
        if gamma > 0:
            w = torch.softmax(log_w + izp / gamma, dim=1)  # (B, F, P) the soft z-buffer
        else:  # the hard z-buffer: the nearest triangle under the pixel centre
            w = F.one_hot(torch.where(seen & (dist > 0), izp, torch.full_like(izp, -1e9)).argmax(1), izp.shape[1]).transpose(1, 2).to(dtype)
        cls = torch.einsum("bfp,fc->bcp", w, onehot) * fg[:, None]  # (B, C-1, P)
        box = torch.cat([(1.0 - cls.sum(1, keepdim=True)).clamp_min(0.0), cls], dim=1).reshape(B, self.num_classes, hb, wb)
        for i in range(B):
            out[i, :, int(y0[i]) : int(y0[i]) + hb, int(x0[i]) : int(x0[i]) + wb] = box[i]
        return out
