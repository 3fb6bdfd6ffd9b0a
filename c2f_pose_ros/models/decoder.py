"""The pose decoder G(q, t): label images at the five levels 20/40/80/160/320 px from a pose.

Three generators behind one interface (:class:`PoseDecoder`):

* ``"crop"`` (our default): the network learns only the *appearance* of the product as an
  object-centred crop (8/16/32/64/128 px) from the allocentric rotation (as a flattened
  rotation matrix, so ``q`` and ``-q`` give one image) and the distance; the exact warp
  of :mod:`c2f_pose_ros.models.warp` places the crop into the square view. x, y and, above
  all, depth come from geometry instead of from the network.
* ``"paper"``: Fig. 3 and Sec. III-C of the paper: FC layers, reshape, conv blocks of four
  3x3 convs (ReLU after the first three), unpooling, the first FC output concatenated to
  each resolution's features, full-frame outputs at 20..320 px.
* ``"exact"``: no network: the differentiable soft rasteriser of the product's labelled mesh
  (:mod:`c2f_pose_ros.models.exact`); needs no training and is the reference the learned
  decoders are measured against.

Both output class *probabilities* (softmax over C classes, channel 0 = background) in the
square view of the configured camera: ``G(q, t, level) -> (B, C, N, N)``. As in the paper,
level l's image is the ground truth *downsampled* (area-averaged) from 320 px, so its
argmax is compared with the area-downsampled label image (:func:`downsample_labels`).
"""

from __future__ import annotations

import copy
from dataclasses import asdict, dataclass
from typing import NamedTuple

import cv2
import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, quat_to_matrix, rotvec_to_matrix
from c2f_pose_ros.models.warp import allocentric, crop_camera, warp_crops
from c2f_pose_ros.rendering.raycast import LabelRenderer, one_hot

LEVELS_PX = (20, 40, 80, 160, 320)
ARCHITECTURES = ("crop", "paper", "exact")


@dataclass(frozen=True)
class DecoderConfig:
    """Everything that shapes a decoder; saved beside its weights.

    Attributes:
        product: product name the decoder was trained for.
        num_classes: label classes including background.
        architecture: ``"crop"`` (default), ``"paper"`` or ``"exact"`` (no weights).
        diameter_m: product diameter (sets the crop camera).
        camera: the native camera as ``[width, height, fx, fy, cx, cy]``; levels are its square views.
        levels_px: output sides of the levels.
        crop_px: crop side per level (crop architecture).
        fill: share of the crop side the product diameter spans.
        distance_range_m: (near, far) distances the decoder is trained for.
        channels: conv channels per level (crop: 4x4 seed then one per level).
        fc_dim: width of the FC layers.
        half_turn_axis: crop architecture: an object-frame axis about which a half turn leaves the
            labelled appearance unchanged (a product symmetry), or empty. Given, the network sees the
            rotation through features invariant under that half turn (:func:`half_turn_features`), so
            it learns half the rotations and its images are exactly symmetric.
    """

    product: str
    num_classes: int
    architecture: str = "crop"
    diameter_m: float = 0.2
    camera: tuple[float, ...] = (640, 480, 615.0, 615.0, 319.5, 239.5)
    levels_px: tuple[int, ...] = LEVELS_PX
    crop_px: tuple[int, ...] = (8, 16, 32, 64, 128)
    fill: float = 0.95
    distance_range_m: tuple[float, float] = (0.36, 0.58)
    channels: tuple[int, ...] = (256, 128, 96, 64, 32, 16)
    fc_dim: int = 512
    half_turn_axis: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        if self.half_turn_axis and (len(self.half_turn_axis) != 3 or not np.linalg.norm(self.half_turn_axis) > 0):
            raise ValueError(f"half_turn_axis must be empty or a non-zero 3-vector, got {self.half_turn_axis}")
        if self.architecture not in ARCHITECTURES:
            raise ValueError(f"architecture must be one of {ARCHITECTURES}, got {self.architecture!r}")
        if len(self.levels_px) != len(self.crop_px):
            raise ValueError("levels_px and crop_px must have one entry per level")
        if any(b != 2 * a for a, b in zip(self.crop_px, self.crop_px[1:])) or self.crop_px[0] % 2:
            raise ValueError(f"crop_px must double from level to level from an even size, got {self.crop_px}")

    @property
    def native_camera(self) -> PinholeCamera:
        w, h, fx, fy, cx, cy = self.camera
        return PinholeCamera(int(w), int(h), fx, fy, cx, cy)

    def level_camera(self, level: int) -> PinholeCamera:
        """The square-view camera of a level (index into ``levels_px``)."""
        return self.native_camera.square_view(self.levels_px[level])

    def to_dict(self) -> dict:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, d: dict) -> DecoderConfig:
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in d.items()})


def downsample_labels(labels, num_classes: int, size: int):
    """Area-downsample (..., H, W) integer labels to (..., size, size) by majority (argmax of pooled one-hot).

    This is how a destination image (a segmenter's mask at 320 px) becomes level ``size``.
    """
    lab = np.asarray(labels)
    if lab.shape[-1] == size:
        return lab
    k = lab.shape[-1] // size
    if lab.ndim == 2 and lab.shape == (k * size, k * size) and k > 1:
        # One image, an integer factor: only the blocks that hold the product are pooled (the rest stay
        # background), the same result at a fraction of the cost (a 320 px mask is mostly background).
        rows, cols = np.nonzero(lab.any(axis=1))[0], np.nonzero(lab.any(axis=0))[0]
        out = np.zeros((size, size), dtype=lab.dtype)
        if len(rows):
            r0, r1, c0, c1 = rows[0] // k, rows[-1] // k + 1, cols[0] // k, cols[-1] // k + 1
            out[r0:r1, c0:c1] = _majority(lab[r0 * k : r1 * k, c0 * k : c1 * k], num_classes, (r1 - r0, c1 - c0))
        return out
    return _majority(lab, num_classes, (size, size))


def _majority(lab, num_classes: int, out_hw: tuple[int, int]):
    """(..., h, w) = ``out_hw`` majority class of the (..., H, W) integer labels ``lab`` over the area each
    output pixel covers (argmax of the pooled one-hot; ties: the lower id)."""
    oh = torch.from_numpy(one_hot(lab, num_classes))
    pooled = F.adaptive_avg_pool2d(oh.reshape(-1, *oh.shape[-3:]), out_hw)
    return pooled.max(-3).indices.reshape(*oh.shape[:-3], *out_hw).numpy().astype(lab.dtype)


def half_turn_features(R: torch.Tensor, axis) -> torch.Tensor:
    """(B, 9) features of rotations ``R`` (B, 3, 3) that a half turn about the object-frame ``axis`` (3,) leaves unchanged.

    With ``a`` the unit axis and ``u`` a unit vector normal to it: ``R a`` (3) and the upper triangle of
    ``(R u)(R u)^T`` (6). The half turn keeps ``a`` and negates ``u``, so both are invariant; and they
    determine ``R`` up to that turn (``R u`` up to its sign, ``R (a x u)`` from the two), continuously:
    the rotations modulo the symmetry, in as many numbers as the flattened matrix.
    """
    a = torch.as_tensor(axis, dtype=R.dtype, device=R.device)
    a = a / a.norm()
    helper = torch.zeros_like(a)
    helper[int(torch.argmin(a.abs()))] = 1.0
    u = torch.linalg.cross(a, helper)
    u = u / u.norm()
    Ra, Ru = R @ a, R @ u
    i, j = torch.triu_indices(3, 3)
    return torch.cat([Ra, (Ru[:, :, None] * Ru[:, None, :])[:, i, j]], dim=-1)


def _he_init(module: nn.Module) -> None:
    for m in module.modules():
        if isinstance(m, (nn.Conv2d, nn.Linear)):
            nn.init.kaiming_normal_(m.weight, nonlinearity="relu")
            nn.init.zeros_(m.bias)


class CropDecoder(nn.Module):
    """Object-centred crops (logits) at every level from (R_allo, distance)."""

    def __init__(self, cfg: DecoderConfig) -> None:
        super().__init__()
        self.cfg = cfg
        ch = cfg.channels
        self.seed_px = cfg.crop_px[0] // 2
        self.fc = nn.Sequential(nn.Linear(10, cfg.fc_dim), nn.ReLU(), nn.Linear(cfg.fc_dim, cfg.fc_dim), nn.ReLU(), nn.Linear(cfg.fc_dim, ch[0] * self.seed_px**2), nn.ReLU())
        self.blocks = nn.ModuleList()
        self.heads = nn.ModuleList()
        for i in range(len(cfg.crop_px)):
            cin, cout = ch[i], ch[i + 1]
            self.blocks.append(nn.Sequential(nn.Conv2d(cin + 1, cout, 3, padding=1), nn.ReLU(), nn.Conv2d(cout, cout, 3, padding=1), nn.ReLU()))
            self.heads.append(nn.Conv2d(cout, cfg.num_classes, 1))
        _he_init(self)
        for h in self.heads:  # start from "mostly background" so early training does not collapse
            nn.init.normal_(h.weight, std=1e-3)
            h.bias.data[0] = 2.0

    def encode(self, R_allo: torch.Tensor, distance_m: torch.Tensor) -> torch.Tensor:
        """(B, 10) network input: the rotation's 9 numbers (flattened, or :func:`half_turn_features`), the distance."""
        near, far = self.cfg.distance_range_m
        d = (distance_m - (near + far) / 2) / ((far - near) / 2)
        rot = half_turn_features(R_allo, self.cfg.half_turn_axis) if self.cfg.half_turn_axis else R_allo.reshape(-1, 9)
        return torch.cat([rot, d.reshape(-1, 1)], dim=-1)

    def forward(self, R_allo: torch.Tensor, distance_m: torch.Tensor, max_level: int | None = None,
                finest_batch: int | None = None) -> list[torch.Tensor]:
        """Crop logits ``[(B, C, S_l, S_l) for l in 0..max_level]``; with ``finest_batch`` n, the finest level's
        only for the first n poses, (n, C, S, S) (training: that level costs most, :attr:`TrainConfig.finest_batch`)."""
        x = self.encode(R_allo, distance_m)
        d = x[:, 9:10]
        h = self.fc(x).view(-1, self.cfg.channels[0], self.seed_px, self.seed_px)
        outs = []
        last = len(self.blocks) - 1 if max_level is None else max_level
        for i, (block, head) in enumerate(zip(self.blocks, self.heads)):
            if i == last and finest_batch is not None:
                h, d = h[:finest_batch], d[:finest_batch]
            h = block[1:](self._up_conv(block[0], h, d))
            outs.append(head(h))
            if i == last:
                break
        return outs

    @staticmethod
    def _up_conv(conv: nn.Conv2d, h: torch.Tensor, d: torch.Tensor) -> torch.Tensor:
        """``conv`` (3x3, padding 1) of ``h`` (B, cin, S, S) upsampled 2x (nearest) with the distance ``d`` (B, 1)
        appended as a constant channel: (B, cout, 2S, 2S). The same function as convolving that concatenation
        (equal to float rounding), computed without building either:

        * nearest upsampling then a 3x3 convolution is a stride-2 transposed convolution of ``h`` whose 4x4
          kernel is the 3x3 one with its taps summed per output phase (:data:`_UP_TAPS`): each output pixel
          sees 2x2 input pixels instead of 3x3 upsampled ones, 0.44x the multiply-adds and no upsampled
          tensor. Lunchbox training step (batch 16, 192 px crop, fp32, 2 threads, Zen 3) 1.85 -> 1.38 s
          (``docs/eval/decoder/s28/up_conv.py``).
        * the distance channel's part is d times the convolution of an all-ones (zero-padded) image, one
          (cout, 2S, 2S) map, so the big convolution runs on cin channels instead of cin + 1 (an odd count
          that costs oneDNN up to a third more).
        """
        w = conv.weight  # (cout, cin + 1, 3, 3)
        taps = _UP_TAPS.to(w.dtype)
        w_up = torch.einsum("ur,oirc,vc->iouv", taps, w[:, :-1], taps)  # (cin, cout, 4, 4)
        y = F.conv_transpose2d(h, w_up.to(h.dtype), conv.bias.to(h.dtype), stride=2, padding=1)
        ones = torch.ones(1, 1, *y.shape[-2:], dtype=y.dtype, device=y.device)
        m = F.conv2d(ones, w[:, -1:].to(y.dtype), padding=1)  # (1, cout, 2S, 2S)
        return y + d[:, :, None, None].to(y.dtype) * m


# Per axis, which of a 3x3 kernel's taps (columns) fall on each of the 4x4 transposed kernel's taps (rows) when a
# nearest 2x upsampling precedes the 3x3 convolution (CropDecoder._up_conv): an even output pixel's window holds the
# input pixels (i - 1, i, i), an odd one's (i, i, i + 1).
_UP_TAPS = torch.tensor([[0.0, 0.0, 1.0], [0.0, 1.0, 1.0], [1.0, 1.0, 0.0], [1.0, 0.0, 0.0]])


class PaperDecoder(nn.Module):
    """The paper's decoder (Fig. 3, Sec. III-C): full-frame class logits at 20..320 px from (q, t)."""

    def __init__(self, cfg: DecoderConfig) -> None:
        super().__init__()
        self.cfg = cfg
        ch = cfg.channels[1:]  # one width per level
        self.fc1 = nn.Sequential(nn.Linear(7, 64), nn.ReLU())
        self.fc2 = nn.Sequential(nn.Linear(64, cfg.fc_dim), nn.ReLU(), nn.Linear(cfg.fc_dim, 16 * 20 * 20), nn.ReLU())
        self.blocks = nn.ModuleList()
        cin = 16
        for i in range(len(cfg.levels_px)):
            f = ch[i]
            self.blocks.append(
                nn.ModuleList(
                    [
                        nn.Conv2d(cin + 64, f, 3, padding=1),
                        nn.Conv2d(f, f, 3, padding=1),
                        nn.Conv2d(f, f, 3, padding=1),
                        nn.Conv2d(f, cfg.num_classes, 3, padding=1),  # the 4th conv: no ReLU, the level's image
                    ]
                )
            )
            cin = f
        _he_init(self)

    def forward(self, q: torch.Tensor, t: torch.Tensor, max_level: int | None = None) -> list[torch.Tensor]:
        near, far = self.cfg.distance_range_m
        t_n = torch.cat([t[:, :2] / 0.1, ((t[:, 2:] - (near + far) / 2) / ((far - near) / 2))], dim=1)
        e = self.fc1(torch.cat([q, t_n], dim=1))
        h = self.fc2(e).view(-1, 16, 20, 20)
        outs = []
        last = len(self.blocks) - 1 if max_level is None else max_level
        for i, convs in enumerate(self.blocks):
            if i > 0:
                h = F.interpolate(h, scale_factor=2, mode="nearest")  # unpooling
            h = torch.cat([h, e[:, :, None, None].expand(-1, -1, *h.shape[-2:]).to(h.dtype)], dim=1)
            for conv in convs[:3]:
                h = F.relu(conv(h))
            outs.append(convs[3](h))
            if i == last:
                break
        return outs


# The exact generator renders each level at (at least) this size and area-pools it to the level (16/8/4/2/1x
# at 20..320 px), so that its output is the area-downsampled label image the targets are, not a few point
# samples per pixel. Held-out face IoU at 20/40/80/160/320 px against the 1280 px truth (32 poses, session
# 18, ``docs/eval/exact/s18/exact_levels.py``), 2x below 320 px -> this: rice ball 0.657 / 0.891 / 0.966 /
# 0.983 / 0.988 -> 0.985 / 0.990 / 0.992 / 0.983 / 0.988, cup soup 0.519 / 0.802 / 0.930 -> 0.988 / 0.981
# / 0.979 at the three coarse levels (the learned decoders: 0.93-0.97).
EXACT_RENDER_PX = 320
# Its object-centred crops (what its linearisations and the codebook hold) are ray cast at this many times their
# side (but at least 2x, and otherwise at most the finest crop's side) and area-pooled.
EXACT_CROP_SUPERSAMPLE = 8
# ... and blurred by a Gaussian of this sigma (crop pixels), which widens the basins of the search as a learned
# decoder's soft crops do; the finest crop is not blurred, nor the 320 px level, where the estimator renders G
# itself (``exact_direct_levels``). Session 18, 25 ground-truth sandwich frames (0 -> 0.5 px): mean rotation errors 0.87 / 0.62 / 0.25 ->
# 0.42 / 0.54 / 0.17 deg, tz 1.41 -> 0.93 mm (four frames 3.9-8.6 deg off -> under 3.5); 1 px: 0.84 / 0.58 / 0.17
# deg, one frame 11 deg off.
EXACT_CROP_BLUR_PX = 0.5

# Learned levels below this size are the next finer crop warped at 2x and area-pooled; from it up,
# a level's own crop is warped directly. Held-out face IoU at 160 px (48 poses): sandwich 0.947 vs
# 0.945 own crop, lunchbox 0.902 vs 0.902, at about half the cost (the 160 px level then runs the
# network to the 96/64 px crop instead of the 192/128 px one); at 20/40/80 px the own crop loses
# 0.07/0.03/0.01 (sandwich), so they keep the finer one. The estimator trades that for speed
# (:meth:`PoseDecoder.with_finer_crop_below`, ``EstimatorConfig.finer_crop_below_px``).
FINER_CROP_BELOW_PX = 160


class CropLinearization(NamedTuple):
    """The crops of one source level, linearised around one pose per hypothesis: the crop decoder's logits (the exact
    generator's probabilities: :attr:`PoseDecoder.linear_in_probs`).

    A pose's allocentric rotation ``R`` is split, relative to the linearisation point's ``R_allo``, into
    a turn about the viewing ray and the rest: ``R R_allo^T = Rz(turn) B``. The turn is exact (it
    rotates the crop, :func:`~c2f_pose_ros.models.warp.warp_crops`); the rest is linear,
    ``logits(B R_allo) ~ logits + b_x J_0 + b_y J_1`` with ``(b_x, b_y) = vee(skew(B))`` (radians, to
    first order the turn about the crop camera's x and y axes). The distance is left out: it changes
    only the perspective inside the crop (the warp does the scale), so the caller linearises again
    when it has moved far. The slopes are secants over one step (:meth:`PoseDecoder.linearize`).
    Between re-linearisations only the softmax and the exact warp run.

    A chord (the estimator's tracking updates) moves a point without a new slope: the logits are taken at the new
    point, the slopes kept from ``slopes_R_allo``.

    Attributes:
        level: the crop level linearised (the source level of the image level it serves).
        R_allo: (B, 3, 3) allocentric rotations of the linearisation points.
        distance_m: (B,) their distances.
        logits: (B, C, S, S) the crops' logits there (exact).
        jacobian: (B, 2, C, S, S) d logits / d(b_x, b_y), per radian.
        slopes_R_allo: (B, 3, 3) the allocentric rotations where ``jacobian`` was taken (None: ``R_allo``).
    """

    level: int
    R_allo: torch.Tensor
    distance_m: torch.Tensor
    logits: torch.Tensor
    jacobian: torch.Tensor
    slopes_R_allo: torch.Tensor | None = None

    @property
    def slopes_at(self) -> torch.Tensor:
        """(B, 3, 3) the allocentric rotations where the slopes were taken."""
        return self.R_allo if self.slopes_R_allo is None else self.slopes_R_allo

    def _tensors(self) -> tuple[torch.Tensor, ...]:
        return self.R_allo, self.distance_m, self.logits, self.jacobian, self.slopes_at

    def select(self, idx: torch.Tensor) -> CropLinearization:
        """The hypotheses ``idx`` (a LongTensor) only."""
        return CropLinearization(self.level, *(x[idx] for x in self._tensors()))

    def updated(self, idx: torch.Tensor, new: CropLinearization) -> CropLinearization:
        """A copy with hypotheses ``idx`` replaced by ``new``'s (in that order)."""
        out = [x.clone() for x in self._tensors()]
        for x, y in zip(out, new._tensors()):
            x[idx] = y
        return CropLinearization(self.level, *out)

    def offset(self, R_allo: torch.Tensor, idx: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """``(turn, b)`` of the allocentric rotations ``R_allo`` (B, 3, 3) from the linearisation points (those
        of hypotheses ``idx`` only, if given): the (B,) turn about the viewing ray and the (B, 2)
        ``(b_x, b_y)`` of the linear part, radians."""
        return rotation_offset(R_allo, self.R_allo if idx is None else self.R_allo[idx])


def rotation_offset(R_allo: torch.Tensor, R0_allo: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """``(turn, b)`` of allocentric rotations ``R_allo`` (B, 3, 3) from ``R0_allo`` (B, 3, 3): ``R R0^T = Rz(turn) B``,
    the (B,) turn about the viewing ray and the (B, 2) ``(b_x, b_y)`` of the rest (radians, first order:
    :class:`CropLinearization`)."""
    A = R_allo @ R0_allo.transpose(-1, -2).to(R_allo.dtype)
    turn = torch.atan2(A[:, 1, 0] - A[:, 0, 1], A[:, 0, 0] + A[:, 1, 1])
    c, s = torch.cos(turn), torch.sin(turn)
    # B = Rz(-turn) A: rows 0 and 1 of A turned back, row 2 as it is; b = vee of B's skew part.
    B_02 = c * A[:, 0, 2] + s * A[:, 1, 2]
    B_12 = c * A[:, 1, 2] - s * A[:, 0, 2]
    return turn, 0.5 * torch.stack([A[:, 2, 1] - B_12, B_02 - A[:, 2, 0]], dim=-1)



class PoseDecoder(nn.Module):
    """G(q, t): the paper's interface over either architecture.

    ``forward(q, t, level)`` returns (B, C, N, N) class probabilities in the square view of
    level ``level`` (N = ``levels_px[level]``), differentiable in ``q`` (B, 4) XYZW (any
    norm; normalised inside) and ``t`` (B, 3) metres in the camera optical frame.
    """

    def __init__(self, cfg: DecoderConfig, product=None) -> None:
        """``product``: the :class:`~c2f_pose_ros.products.Product` (default: ``cfg.product`` from the catalogue)."""
        super().__init__()
        self.cfg = cfg
        self._product = product
        self._renderer = None  # the exact generator's ray caster (its crops), made when first needed
        self._cams = [cfg.level_camera(i) for i in range(len(cfg.levels_px))]
        if cfg.architecture == "exact":
            from c2f_pose_ros.models.exact import SoftRasterizer

            p = self.product
            self.net = SoftRasterizer(p.mesh.vertices, p.mesh.faces, p.face_labels, cfg.num_classes)
            # The exact footprint's sphere: every vertex of the decimated mesh (its render) and of the whole one (its crops).
            self._radius_m = float(max(self.net.vertices.norm(dim=-1).max(), np.linalg.norm(p.mesh.vertices, axis=1).max()))
        else:
            self.net = CropDecoder(cfg) if cfg.architecture == "crop" else PaperDecoder(cfg)
        self.finer_crop_below_px = FINER_CROP_BELOW_PX
        self.coarser_crop_from_px: int | None = None  # with_finer_crop_below
        # The exact generator's render of each level, area-pooled by its factor (EXACT_RENDER_PX).
        self._supersample = [max(1, EXACT_RENDER_PX // n) for n in cfg.levels_px]
        self._fine_cams = [cfg.native_camera.square_view(n * k) for n, k in zip(cfg.levels_px, self._supersample)]

    @property
    def product(self):
        """The product this generator renders."""
        if self._product is None:
            from c2f_pose_ros.products import load_product

            self._product = load_product(self.cfg.product)
        return self._product

    def forward(self, q: torch.Tensor, t: torch.Tensor, level: int, window: tuple[int, int, int, int] | None = None) -> torch.Tensor:
        """(B, C, N, N) class probabilities of level ``level``; with ``window = (x0, y0, x1, y1)`` (pixels of
        that level, half-open) only that part of the image, (B, C, y1 - y0, x1 - x0), computed alone
        (the estimator's window around the product: :meth:`footprint`)."""
        if q.ndim != 2 or q.shape[-1] != 4 or t.shape != (q.shape[0], 3):
            raise ValueError(f"q must be (B, 4) and t (B, 3), got {tuple(q.shape)} and {tuple(t.shape)}")
        n = self.cfg.levels_px[level]
        x0, y0, x1, y1 = window if window is not None else (0, 0, n, n)
        if not (0 <= x0 < x1 <= n and 0 <= y0 < y1 <= n):
            raise ValueError(f"window {window} is not a non-empty box inside the {n} px level")
        if self.cfg.architecture == "exact":
            cam = self._fine_cams[level]
            k = self._supersample[level]
            if window is not None:  # that window of the level, at the supersampled scale
                cam = cam.cropped(k * x0, k * y0, k * (x1 - x0), k * (y1 - y0))
            with torch.autocast(q.device.type, enabled=False):  # vertex positions need float32
                img = self.net(q.float(), t.float(), cam)
            return F.avg_pool2d(img, k) if k > 1 else img
        if self.cfg.architecture == "paper":
            return torch.softmax(self.net(q, t, max_level=level)[level].float(), dim=1)[..., y0:y1, x0:x1]
        R_allo = allocentric(quat_to_matrix(q), t)
        return self._place(self.crops(R_allo, t.norm(dim=-1), self.source_level(level)), t, level, window)

    def _place(self, crops: torch.Tensor, t: torch.Tensor, level: int, window, turn_rad: torch.Tensor | None = None) -> torch.Tensor:
        """The learned decoder's image of level ``level`` (window) from the source level's crops (B, C, S, S)
        (class probabilities) of the centres ``t``, turned by ``turn_rad`` (:func:`warp_crops`). Below
        ``finer_crop_below_px`` the next finer crop is warped at twice the size and area-pooled: the output is
        then the area-downsampled label image, as the paper's targets are."""
        src, cam = self.source(level, window)
        img = warp_crops(crops, t, cam, self.cfg.diameter_m, self.cfg.fill, turn_rad)
        return F.avg_pool2d(img, 2) if src > level else img

    @torch.no_grad()
    def linearize(self, q: torch.Tensor, t: torch.Tensor, level: int, step_rad: float) -> CropLinearization:
        """The crops that level ``level`` warps, linearised around poses ``q`` (B, 4), ``t`` (B, 3) metres
        (crop architecture; :class:`CropLinearization`): one batched forward pass of 3B poses, the
        rotation stepped ``step_rad`` about the crop camera's x and y axes, forward differences.

        Raises:
            ValueError: not the crop architecture (the others have no crops to linearise).
        """
        return self.linearize_crops(allocentric(quat_to_matrix(q.float()), t.float()), t.float().norm(dim=-1), self.source_level(level), step_rad)

    @torch.no_grad()
    def linearize_crops(self, R_allo: torch.Tensor, distance_m: torch.Tensor, crop_level: int, step_rad: float) -> CropLinearization:
        """The crops of ``crop_level`` linearised around allocentric rotations ``R_allo`` (B, 3, 3) at distances
        ``distance_m`` (B,) (:meth:`linearize`, given the crop camera's pose instead of the camera's).

        Raises:
            ValueError: the paper architecture (it has no crops to linearise).
        """
        R0, d0 = R_allo.float(), distance_m.float()
        # The network's smooth logits: forward differences. The exact generator's crops change only where an edge
        # crosses a pixel, which a forward step sees on one side of the point alone: central differences.
        central = self.linear_in_probs
        axes = np.concatenate([np.eye(3)[:2], -np.eye(3)[:2]]) if central else np.eye(3)[:2]
        turns = torch.tensor(rotvec_to_matrix(axes * step_rad), dtype=torch.float32)  # (2 or 4, 3, 3)
        L = self.crop_logits(torch.cat([R0, *(turn @ R0 for turn in turns)]), d0.repeat(1 + len(turns)), crop_level)
        L = L.unflatten(0, (1 + len(turns), len(R0)))
        J = (L[1:3] - L[3:5]) / (2.0 * step_rad) if central else (L[1:] - L[0]) / float(step_rad)  # (2, B, C, S, S)
        return CropLinearization(crop_level, R0, d0, L[0], J.transpose(0, 1).contiguous())

    @torch.no_grad()
    def crop_logits(self, R_allo: torch.Tensor, distance_m: torch.Tensor, crop_level: int) -> torch.Tensor:
        """(B, C, S, S) float32 logits of the crops of ``crop_level`` at allocentric rotations ``R_allo`` (B, 3, 3) and
        distances ``distance_m`` (B,): what a linearisation is linear in (:meth:`crop_probs` maps them to the crops
        :meth:`crops` gives). The crop network's logits; the exact generator's ray-cast crops themselves
        (``linear_in_probs``).

        Raises:
            ValueError: the paper architecture (it has no crops).
        """
        if self.cfg.architecture == "exact":
            return self.crops(R_allo, distance_m, crop_level)
        if self.cfg.architecture != "crop":
            raise ValueError("the paper architecture has no crops to linearise")
        return self.net(R_allo.float(), distance_m.float(), max_level=crop_level)[crop_level].float()

    def forward_linearized(self, lin: CropLinearization, q: torch.Tensor, t: torch.Tensor, level: int,
                           window: tuple[int, int, int, int] | None = None) -> torch.Tensor:
        """:meth:`forward` with the crops from ``lin`` (:meth:`linearize` of the same level; one entry per
        hypothesis) instead of the network: exact where ``(q, t)`` is a linearisation point, and
        differentiable in ``q`` and ``t`` (through the exact turn, the linear model and the exact warp)."""
        if lin.level != self.source_level(level):
            raise ValueError(f"the linearisation is of crop level {lin.level}, level {level} warps {self.source_level(level)}")
        turn, b = lin.offset(allocentric(quat_to_matrix(q), t))
        logits = lin.logits + torch.einsum("bk,bkchw->bchw", b.to(lin.jacobian.dtype), lin.jacobian)
        return self._place(self.crop_probs(logits), t, level, window, turn)

    @property
    def trained_distances_m(self) -> tuple[float, float] | None:
        """(near, far) distances from the camera, metres, the network was trained for (``cfg.distance_range_m``;
        beyond them its images are extrapolated), or None for the exact generator, which renders any distance."""
        return None if self.cfg.architecture == "exact" else tuple(self.cfg.distance_range_m)

    @property
    def linear_in_probs(self) -> bool:
        """Whether its linearisations (:class:`CropLinearization`) are linear in the crops' probabilities rather than
        in their logits: the exact generator's, whose ray-cast crops are area coverages (an edge moving within a
        pixel changes its coverage linearly; measured on the rice ball's 32 and 64 px crops half a step from the
        point in six directions: the linear model's crops 0.48x and 0.64x as far from the true ones as the
        point's are, a linear model in log(P) 1.19x and 1.29x). The network's logits go through a softmax."""
        return self.cfg.architecture == "exact"

    def crop_probs(self, x: torch.Tensor) -> torch.Tensor:
        """(B, C, S, S) class probabilities of crops from the (B, C, S, S) values a linearisation is linear in
        (:meth:`crop_logits`): a softmax of the network's logits; the exact generator's probabilities clamped at
        0 and renormalised."""
        if not self.linear_in_probs:
            return torch.softmax(x, dim=1)
        x = x.clamp_min(0.0)
        return x / x.sum(dim=1, keepdim=True).clamp_min(1e-6)

    def with_finer_crop_below(self, px: int, coarser_from_px: int | None = None) -> PoseDecoder:
        """This decoder (the same network and weights, shared) with the levels below ``px`` warping the next
        finer crop and the others their own (``FINER_CROP_BELOW_PX`` by default): a cheaper, coarser
        image where the own crop is smaller. ``coarser_from_px``: the levels of that size and up warp the
        next coarser crop instead (sampled at twice its pixel size by the exact warp: a blurrier image from
        half the network), so such a level shares the crops, and a linearisation, with the one below."""
        out = copy.copy(self)
        out.finer_crop_below_px = px
        out.coarser_crop_from_px = coarser_from_px
        return out

    def source_level(self, level: int) -> int:
        """The level whose crop the learned decoder warps to make level ``level``'s image: its own, the next
        finer one (at twice the size, then area-pooled) or the next coarser one (``with_finer_crop_below``)."""
        if self.coarser_crop_from_px is not None and self.cfg.levels_px[level] >= self.coarser_crop_from_px and level > 0:
            return level - 1
        fine = self.cfg.levels_px[level] < self.finer_crop_below_px and level + 1 < len(self._cams)
        return level + 1 if fine else level

    def source(self, level: int, window: tuple[int, int, int, int] | None = None) -> tuple[int, PinholeCamera]:
        """``(source level, camera)``: the crop level warped for level ``level`` and the camera it is warped
        into (a finer source's square view, where area-pooling by 2 gives the level's image; else the level's
        own; with ``window``, that window of level ``level`` at that camera's scale)."""
        src = self.source_level(level)
        k = 2 if src > level else 1
        cam = self._cams[src if src > level else level]
        if window is None:
            return src, cam
        x0, y0, x1, y1 = window
        return src, cam.cropped(k * x0, k * y0, k * (x1 - x0), k * (y1 - y0))

    @torch.no_grad()
    def footprint(self, t: torch.Tensor, level: int) -> tuple[int, int, int, int]:
        """``(x0, y0, x1, y1)``: the pixel box of level ``level`` (half-open, clipped to the image) outside
        which G(q, t) is exactly background, for every rotation and each of the centres ``t`` (B, 3) metres.

        Eq. 1 skips background/background pixels, so the loss over this box and the target's
        foreground is the full image's loss, at the cost of the box alone. The bound is a sphere
        around ``t`` whose tangent cone holds everything G can draw: the crop's square (one crop
        pixel grown for the bilinear sampling) for the crop architecture, the mesh (plus the soft
        rasteriser's margin) for the exact one; the paper architecture's output has no bound (the
        whole image). The sphere's box in the image is exact: its extreme columns (rows) are the
        planes through the camera's y (x) axis tangent to it.
        """
        n = self.cfg.levels_px[level]
        if self.cfg.architecture == "paper":
            return 0, 0, n, n
        # NumPy on the few centres: the estimator asks for this in every iteration.
        t = t.detach().cpu().double().numpy().reshape(-1, 3)
        dist = np.maximum(np.linalg.norm(t, axis=-1), 1e-6)
        if self.cfg.architecture == "crop":
            S = self.cfg.crop_px[self.source_level(level)]
            tan_a = 2**0.5 * (S + 1) * self.cfg.diameter_m / (2 * self.cfg.fill * S * dist)  # the crop square's corner
            radius = dist * np.sin(np.arctan(tan_a))
            margin = 1
        else:
            radius = np.full_like(dist, self._radius_m)
            margin = 1 + self.net.config.margin_px
        cam = self._cams[level]
        box = []
        for axis, f, c in ((0, cam.fx, cam.cx), (1, cam.fy, cam.cy)):
            lateral, z = t[:, axis], t[:, 2]
            reach = np.hypot(lateral, z)
            half = np.arcsin(np.minimum(radius / reach, 1.0))
            lo_a, hi_a = np.arctan2(lateral, z) - half, np.arctan2(lateral, z) + half
            if (radius >= reach).any() or (lo_a <= -np.pi / 2).any() or (hi_a >= np.pi / 2).any():
                return 0, 0, n, n  # a centre at or behind the camera plane: no bound
            box.append((int(np.floor(f * np.tan(lo_a).min() + c)) - margin, int(np.ceil(f * np.tan(hi_a).max() + c)) + margin + 1))
        (u0, u1), (v0, v1) = box
        x0, y0, x1, y1 = max(u0, 0), max(v0, 0), min(u1, n), min(v1, n)
        return (x0, y0, x1, y1) if x0 < x1 and y0 < y1 else (0, 0, 1, 1)  # off the image: one (background) pixel

    def crops(self, R_allo: torch.Tensor, distance_m: torch.Tensor, level: int) -> torch.Tensor:
        """(B, C, S, S) class probabilities of the object-centred crop of ``level`` (S = ``crop_px[level]``).

        The product at allocentric rotation ``R_allo`` (B, 3, 3) and distance ``distance_m`` (B,)
        seen by the virtual crop camera (:func:`~c2f_pose_ros.models.warp.crop_camera`); what the
        crop architecture learns and the exact one renders (not the paper architecture's).
        """
        if self.cfg.architecture == "crop":
            return torch.softmax(self.net(R_allo, distance_m, max_level=level)[level].float(), dim=1)
        if self.cfg.architecture == "paper":
            raise ValueError("the paper architecture renders full frames, not object-centred crops")
        # Ray cast at up to EXACT_CROP_SUPERSAMPLE x (at least 2x, else at most the finest crop's side, as the learned
        # crops' training targets are) and area-pooled: a point-sampled 16 px crop aliases every class edge. The
        # coarser levels' crops are blurred (EXACT_CROP_BLUR_PX), the finest one is not.
        S = self.cfg.crop_px[level]
        side = min(S * EXACT_CROP_SUPERSAMPLE, max(self.cfg.crop_px[-1], 2 * S))
        labels = crop_label_renders(self.renderer, R_allo.detach().double().cpu().numpy(), distance_m.detach().double().cpu().numpy(),
                                    self.cfg, side)
        P = F.avg_pool2d(torch.from_numpy(one_hot(labels, self.cfg.num_classes)), side // S).numpy()
        if EXACT_CROP_BLUR_PX > 0 and level < len(self.cfg.crop_px) - 1:
            P = np.stack([cv2.GaussianBlur(c.transpose(1, 2, 0), (0, 0), EXACT_CROP_BLUR_PX, borderType=cv2.BORDER_REPLICATE)
                          .transpose(2, 0, 1) for c in P])
        return torch.from_numpy(np.ascontiguousarray(P))

    @property
    def renderer(self):
        """The ray-cast :class:`~c2f_pose_ros.rendering.raycast.LabelRenderer` of the product's whole labelled mesh
        (the exact generator's crops)."""
        if self._renderer is None:
            self._renderer = LabelRenderer(self.product)
        return self._renderer


def crop_label_renders(renderer, R_allo: np.ndarray, distance_m: np.ndarray, cfg: DecoderConfig, side_px: int) -> np.ndarray:
    """(B, side_px, side_px) uint8 ray-cast class ids of the object-centred crops at allocentric rotations ``R_allo``
    (B, 3, 3) and distances ``distance_m`` (B,): the product at ``(0, 0, d)`` seen by the virtual crop camera
    (:func:`~c2f_pose_ros.models.warp.crop_camera`) of ``side_px`` pixels. What the crop decoder is trained on
    and the exact generator's crops are (area-pooled to a level's side); ``renderer`` a
    :class:`~c2f_pose_ros.rendering.raycast.LabelRenderer`."""
    out = np.empty((len(R_allo), side_px, side_px), np.uint8)
    for i, (R, d) in enumerate(zip(R_allo, distance_m)):
        out[i] = renderer.render_labels(make_transform(R, [0.0, 0.0, float(d)]), crop_camera(float(d), side_px, cfg.diameter_m, cfg.fill))
    return out


def exact_decoder(product) -> PoseDecoder:
    """The exact generator of ``product`` (a :class:`~c2f_pose_ros.products.Product` or its name), ready to use."""
    from c2f_pose_ros.models.decoder_training import decoder_config_for
    from c2f_pose_ros.products import load_product

    p = load_product(product) if isinstance(product, str) else product
    return PoseDecoder(decoder_config_for(p, "exact"), product=p).eval()
