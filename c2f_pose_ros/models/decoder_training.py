"""Training data, loss, evaluation and the training loop of the pose decoder.

Targets are rendered on the fly by the ray-cast renderer: for the crop architecture,
object-centred crops from the virtual camera (finest level rendered, coarser levels by
2x2 average pooling, i.e. soft area-coverage targets); for the paper architecture, the
full square view at 320 px pooled down to 160..20, as in the paper.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.core.metrics import class_ious
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.models.checkpoint import load_checkpoint, save_checkpoint
from c2f_pose_ros.models.decoder import DecoderConfig, PoseDecoder, crop_label_renders, downsample_labels
from c2f_pose_ros.models.precision import use_bf16
from c2f_pose_ros.models.training import LoopConfig, RunState, resumed_config, run_budgeted
from c2f_pose_ros.models.warp import allocentric
from c2f_pose_ros.products import Product, load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer, one_hot


def default_area(cfg: DecoderConfig) -> PickingArea:
    """The picking area the decoder trains on: its distance range, laterally inside the view."""
    near, far = cfg.distance_range_m
    return PickingArea(x_range_m=(-0.06, 0.06), y_range_m=(-0.06, 0.06), z_range_m=(near + 0.01, far - 0.02))


def crop_sizes_for(diameter_m: float, cfg: DecoderConfig) -> tuple[int, ...]:
    """Crop sides per level so the finest crop is never coarser than the 320 px image at mid range.

    The product spans ``D f / z`` px at the top level; the crop must hold that at ``fill``,
    rounded up to a multiple of 32 (the crop doubles five times from a seed).
    """
    near, far = cfg.distance_range_m
    f_top = cfg.native_camera.square_view(cfg.levels_px[-1]).fx
    need = diameter_m * f_top / ((near + far) / 2) / cfg.fill
    return crop_sides(int(32 * max(2, math.ceil(need / 32))), len(cfg.levels_px))


def crop_sides(top_px: int, levels: int = 5) -> tuple[int, ...]:
    """Crop sides per level from the finest one's ``top_px`` (halved per level; a multiple of ``2 ** levels``)."""
    if top_px <= 0 or top_px % (1 << levels):
        raise ValueError(f"the finest crop side must be a positive multiple of {1 << levels}, got {top_px}")
    return tuple(top_px >> k for k in reversed(range(levels)))


def half_turn_axis_of(product: Product) -> tuple[float, ...]:
    """The axis of the product's first symmetry that includes a half turn (a discrete one whose angle divides
    180 deg, or a continuous one), or ``()``: what the crop decoder's input is made invariant under."""
    for s in product.symmetries:
        if s.kind == "continuous" or abs(180.0 / s.angle_deg - round(180.0 / s.angle_deg)) < 1e-6:
            return tuple(float(v) for v in s.axis)
    return ()


def decoder_config_for(product: Product, architecture: str = "crop", **overrides) -> DecoderConfig:
    """The default :class:`DecoderConfig` of a product (crop sides from its diameter; a crop decoder's input
    invariant under the product's half-turn symmetry, :func:`half_turn_axis_of`)."""
    if architecture == "crop":
        overrides.setdefault("half_turn_axis", half_turn_axis_of(product))
    base = DecoderConfig(product=product.name, num_classes=product.num_classes, architecture=architecture, diameter_m=round(product.diameter_m, 6), **overrides)
    if "crop_px" in overrides:
        return base
    crops = crop_sizes_for(base.diameter_m, base)
    # Keep the FC layer's output (seed channels x seed area) at most that of a 6x6 seed of 256
    # channels, so large products do not get a larger (slower, heavier) FC layer.
    seed = crops[0] // 2
    ch = base.channels
    if "channels" not in overrides and seed > 6:
        ch = (int(ch[0] * 36 / seed**2), *ch[1:])
    return replace(base, crop_px=crops, channels=ch)


class DecoderData:
    """Renders (q, t, targets) batches for a decoder config."""

    def __init__(self, product: Product, cfg: DecoderConfig, area: PickingArea | None = None) -> None:
        self.product, self.cfg = product, cfg
        self.area = area or default_area(cfg)
        self.renderer = LabelRenderer(product)

    def poses(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """(n, 4, 4) ``T_cam_obj``: half resting, half free, as the test sets."""
        return self.area.sample(n, rng, self.product.resting_normals)

    def targets(self, T: np.ndarray, max_level: int | None = None) -> list[np.ndarray]:
        """Per-level soft targets ``[(n, C, N_l, N_l) float32 for l in 0..max_level]`` (None: every level) for
        poses ``T`` (n, 4, 4): the next finer level's side is rendered (the finest level's own) and area-pooled,
        so a progressively grown run's coarse phase renders 96 px crops, not the 192 px it does not train on."""
        cfg = self.cfg
        C = cfg.num_classes
        last = len(cfg.levels_px) - 1
        top = last if max_level is None else max_level
        render = min(top + 1, last)
        if cfg.architecture == "crop":
            R_allo = allocentric(torch.as_tensor(T[:, :3, :3]), torch.as_tensor(T[:, :3, 3])).numpy()
            finest = crop_label_renders(self.renderer, R_allo, np.linalg.norm(T[:, :3, 3], axis=1), cfg, cfg.crop_px[render])
        else:
            cam = cfg.level_camera(render)
            finest = [self.renderer.render_labels(Ti, cam) for Ti in T]
        levels = [torch.from_numpy(one_hot(np.stack(finest), C))]
        sizes = cfg.crop_px if cfg.architecture == "crop" else cfg.levels_px
        for s in reversed(sizes[: top + 1]):
            if s != levels[0].shape[-1]:
                levels.insert(0, F.adaptive_avg_pool2d(levels[0], s) if levels[0].shape[-1] % s else F.avg_pool2d(levels[0], levels[0].shape[-1] // s))
        return [lv.numpy() for lv in levels[: top + 1]]

    def batch(self, n: int, rng: np.random.Generator, max_level: int | None = None):
        """``(q (n, 4), t (n, 3), R_allo (n, 3, 3), dist (n,), targets)`` as torch tensors, the targets of levels
        ``0..max_level`` (None: all)."""
        T = self.poses(n, rng)
        q = torch.as_tensor(matrix_to_quat(T[:, :3, :3]), dtype=torch.float32)
        t = torch.as_tensor(T[:, :3, 3], dtype=torch.float32)
        R_allo = allocentric(torch.as_tensor(T[:, :3, :3], dtype=torch.float32), t)
        tg = [torch.from_numpy(x) for x in self.targets(T, max_level)]
        return q, t, R_allo, t.norm(dim=-1), tg


class BatchStream(torch.utils.data.IterableDataset):
    """An endless stream of rendered training batches (targets of levels ``0..max_level``, None: all); with
    DataLoader workers, each renders its own.

    Each worker builds its own renderer (embree scenes do not cross processes) and its own
    generator seeded from ``(seed, step, worker id)``, so resumed runs (and a stream restarted when a grown
    run adds a level) do not repeat batches.
    """

    def __init__(self, product_name: str, cfg: DecoderConfig, batch: int, seed: int, step: int, max_level: int | None = None) -> None:
        super().__init__()
        self.product_name, self.cfg, self.batch, self.seed, self.step, self.max_level = product_name, cfg, batch, seed, step, max_level

    def __iter__(self):
        info = torch.utils.data.get_worker_info()
        rng = np.random.default_rng([self.seed, self.step, 0 if info is None else info.id + 1])
        data = DecoderData(load_product(self.product_name), self.cfg)
        while True:
            yield data.batch(self.batch, rng, self.max_level)


def batch_iterator(product_name: str, cfg: DecoderConfig, batch: int, seed: int, step: int, workers: int, max_level: int | None = None):
    """Iterator of training batches, rendered in-process (``workers == 0``) or by worker processes."""
    stream = BatchStream(product_name, cfg, batch, seed, step, max_level)
    if workers <= 0:
        return iter(stream)
    loader = torch.utils.data.DataLoader(stream, batch_size=None, num_workers=workers, prefetch_factor=4, persistent_workers=True)
    return iter(loader)


def level_loss(logits: torch.Tensor, target: torch.Tensor, ce_weight: float = 0.1, class_weights: torch.Tensor | None = None) -> torch.Tensor:
    """Per-class MSE of the softmax (the paper's loss) plus ``ce_weight`` x soft cross-entropy.

    The small CE term keeps the network from collapsing to "all background" (the product is
    a few percent of the pixels). Args: (B, C, S, S) logits and soft targets; ``class_weights`` (C,)
    scale each class's terms (None: all 1; :func:`class_balance_weights`).
    """
    logits = logits.float()
    p = torch.softmax(logits, dim=1)
    se = (p - target) ** 2
    ce = -target * F.log_softmax(logits, dim=1)
    if class_weights is not None:
        w = class_weights.to(logits.device, torch.float32).view(1, -1, 1, 1)
        se, ce = se * w, ce * w
    return se.sum(dim=1).mean() + ce_weight * ce.sum(dim=1).mean()


def class_balance_weights(product: Product, cfg: DecoderConfig, power: float, n: int = 256, seed: int = 0) -> tuple[float, ...]:
    """(C,) loss weights of :func:`level_loss` from SegNet's median-frequency balancing, over the face classes:
    ``(median_f / f_c) ** power``, where ``f_c`` is class c's share of the pixels of the crops it appears in
    (``n`` training poses at level 2: the crop architecture's third crop, 48 px of a 192 px top crop, or the 80 px image) and ``median_f``
    the median over the faces; the background keeps 1. ``power`` 0 gives all 1, 1 full balancing. A thin face
    (the lunchbox's lid rim, 3% of a crop against the lid's 30%) gets its share of the gradient, as it has of the
    class-mean IoU the decoder is measured by."""
    data = DecoderData(product, cfg)
    level = min(2, len(cfg.levels_px) - 1)
    tg = data.targets(data.poses(n, np.random.default_rng(seed)), level)[level]  # (n, C, S, S)
    pixels = tg.sum(axis=(2, 3))  # (n, C)
    present = pixels > 0.5
    f = pixels.sum(0) / np.maximum(present.sum(0) * tg.shape[-1] ** 2, 1)
    faces = f[1:][present[:, 1:].any(0)]
    w = np.ones(len(f))
    w[1:] = np.where(f[1:] > 0, (np.median(faces) / np.maximum(f[1:], 1e-12)) ** power, 1.0)
    return tuple(round(float(x), 4) for x in w)


def model_outputs(model: PoseDecoder, q, t, R_allo, dist, finest_batch: int | None = None, max_level: int | None = None) -> list[torch.Tensor]:
    """Per-level logits of the inner network for a training batch, levels ``0..max_level`` (None: all; crop
    architecture: the finest level's for the first ``finest_batch`` poses only, if given, when it is computed)."""
    last = len(model.cfg.levels_px) - 1
    top = last if max_level is None else max_level
    if model.cfg.architecture == "crop":
        return model.net(R_allo, dist, max_level=top, finest_batch=finest_batch if top == last else None)
    return model.net(q, t, max_level=top)


def grown_level(grow_at: tuple[float, ...], levels: int, frac: float) -> int:
    """The finest level trained at fraction ``frac`` of a run's budget under :attr:`TrainConfig.grow_at`: the run
    starts at level ``levels - 1 - len(grow_at)`` and each fraction passed adds the next finer one."""
    return levels - 1 - sum(frac < g for g in grow_at)


def check_grow_at(grow_at, levels: int) -> tuple[float, ...]:
    """``grow_at`` as a tuple, validated: increasing fractions in (0, 1), at most ``levels - 1`` of them.

    Raises:
        ValueError: otherwise.
    """
    g = tuple(float(x) for x in grow_at)
    if len(g) >= levels or any(not 0.0 < x < 1.0 for x in g) or any(b <= a for a, b in zip(g, g[1:])):
        raise ValueError(f"grow_at must be at most {levels - 1} increasing fractions of the budget in (0, 1), got {list(g)}")
    return g


def iou_scores(pred: np.ndarray, gt: np.ndarray, num_classes: int) -> tuple[float, float]:
    """``(silhouette IoU, mean face-class IoU)`` over a set of (n, N, N) label images.

    Intersections and unions are summed over the set per class, then averaged over the
    face classes that occur.
    """
    sil_i = np.logical_and(pred > 0, gt > 0).sum()
    sil_u = np.logical_or(pred > 0, gt > 0).sum()
    ious, unions = class_ious(pred, gt, num_classes)
    return float(sil_i / max(sil_u, 1)), float(ious[unions > 0].mean() if unions.any() else 0.0)


@torch.inference_mode()
def evaluate_decoder(model: PoseDecoder, product: Product, n: int = 64, seed: int = 999, batch: int = 16,
                     supersample: int = 4) -> list[dict]:
    """Held-out IoU of ``argmax G(q, t)`` against the rendered ground truth, area-downsampled per level.

    The ground truth is rendered at ``supersample`` times the top level's size (1280 px) and each level is
    its area majority. From a 320 px render the 160 px level's 2x2 blocks split 2-2 at 3.4% of the
    sandwich's pixels, all given to the lower class id: the argmax of any faithful G differs there half
    the time (sandwich face IoU at 160 px 0.944 against 0.954 from the 1280 px render; ``supersample=1``
    scores against the 320 px render as before).
    """
    model.eval()
    data = DecoderData(product, model.cfg)
    T = data.poses(n, np.random.default_rng(seed))
    q = torch.as_tensor(matrix_to_quat(T[:, :3, :3]), dtype=torch.float32)
    t = torch.as_tensor(T[:, :3, 3], dtype=torch.float32)
    out = []
    cam = model.cfg.native_camera.square_view(model.cfg.levels_px[-1] * supersample)
    top = [data.renderer.render_labels(Ti, cam) for Ti in T]
    for level in range(len(model.cfg.levels_px)):
        gt = np.stack([downsample_labels(lab, product.num_classes, model.cfg.levels_px[level]) for lab in top])  # each: its box only
        pred = np.concatenate([model(q[i : i + batch], t[i : i + batch], level).argmax(1).numpy() for i in range(0, n, batch)])
        sil, face = iou_scores(pred, gt, product.num_classes)
        out.append({"level_px": model.cfg.levels_px[level], "silhouette_iou": sil, "face_iou": face})
    return out


@dataclass(frozen=True)
class TrainConfig:
    """Training hyper-parameters (saved in the checkpoint's YAML)."""

    batch: int = 16
    lr: float = 1e-3
    weight_decay: float = 1e-5
    optimizer: str = "adamw"  # or "sgd": the paper's Momentum SGD (lr 1e-4, momentum 0.9)
    momentum: float = 0.9
    ce_weight: float = 0.1
    bf16: bool = True
    seed: int = 0
    eval_every_s: float = 300.0
    checkpoint_every_s: float = 120.0
    eval_poses: int = 48
    lr_schedule: str = "cosine"  # "cosine": decay to lr_final over the run's budget; "constant"
    lr_final: float = 5e-5
    workers: int = 0  # processes rendering batches (0: in the training process; use them on a GPU machine)
    finest_batch: int = 0  # crop architecture: poses of each batch the finest crop level trains on (0: all)
    # Progressive growing (PGGAN's, which the paper's decoder follows): fractions of this run's budget at which
    # the next finer level joins training; the run starts with the levels up to the last but len(grow_at).
    # Empty: every level from the start. A per-run setting, like the learning rate's schedule.
    grow_at: tuple[float, ...] = ()
    # The exponent of median-frequency class balancing (0: off; :func:`class_balance_weights`); a new run computes
    # its ``class_weights`` from it once, and a resumed run keeps its checkpoint's.
    class_balance: float = 0.0
    class_weights: tuple[float, ...] = ()

    def to_dict(self) -> dict:
        """The config as the checkpoint's YAML holds it (tuples as lists)."""
        return {k: list(v) if isinstance(v, tuple) else v for k, v in vars(self).items()}


def build_decoder(cfg: DecoderConfig) -> PoseDecoder:
    model = PoseDecoder(cfg)
    return model.to(memory_format=torch.channels_last)


def load_decoder(path: str | Path, device: str = "cpu", product: Product | None = None) -> PoseDecoder:
    """Load a trained decoder (frozen, eval mode) from ``<stem>.pt`` + ``<stem>.yaml``.

    Args:
        product: its product when it is not in the catalogue (e.g. loaded from a folder).
    """
    weights, config, _ = load_checkpoint(path, device)
    model = PoseDecoder(DecoderConfig.from_dict(config["decoder"]), product=product)
    model.load_state_dict(weights)
    model.eval()
    for p in model.parameters():
        p.requires_grad_(False)
    # channels_last: oneDNN's convolutions run 10-25% faster on it here (fp32, 2 cores), results equal.
    return model.to(device).to(memory_format=torch.channels_last)


GENERATORS = ("auto", "learned", "exact")


def load_generator(product: str | Product, generator: str = "auto", weights_dir: str | Path | None = None) -> PoseDecoder:
    """The G(q, t) the estimator uses for ``product`` (a catalogue name, a product folder or a Product).

    Args:
        generator: ``"learned"`` (the trained crop decoder ``<product>_crop.pt``), ``"exact"``
            (the soft rasteriser of the mesh, no weights) or ``"auto"``: the product's own choice
            (``generator`` in its product.yaml), and when that is auto too, learned weights where
            they exist, else exact, so a product just added from a mesh is estimated at once.
        weights_dir: folder of the learned weights (None or empty: the shipped ones).

    Raises:
        FileNotFoundError: ``"learned"`` without weights; ValueError: an unknown generator, or
            weights of another product or of another set of its surface classes.
    """
    from c2f_pose_ros.models.checkpoint import weights_path
    from c2f_pose_ros.models.decoder import exact_decoder
    from c2f_pose_ros.products import load_product

    if generator not in GENERATORS:
        raise ValueError(f"generator must be one of {GENERATORS}, got {generator!r}")
    p = load_product(product) if isinstance(product, (str, Path)) else product
    if generator == "auto":
        generator = p.generator
    path = weights_path(p, "crop", weights_dir)
    if generator == "exact" or (generator == "auto" and not path.is_file()):
        return exact_decoder(p)
    if not path.is_file():
        raise FileNotFoundError(f"no decoder weights for {p.name!r} at {path}; train them with c2f_train_decoder or use generator 'exact'")
    G = load_decoder(path, product=p)
    if G.cfg.product != p.name:
        raise ValueError(f"{path} was trained for {G.cfg.product!r}, not {p.name!r}")
    if G.cfg.num_classes != p.num_classes:
        raise ValueError(f"{path} has {G.cfg.num_classes} classes, product {p.name!r} has {p.num_classes} "
                         "(its surface classes changed): retrain it with c2f_train_decoder or use generator 'exact'")
    return G


def train_decoder(
    product_name: str,
    out: Path,
    architecture: str = "crop",
    budget_s: float = 600.0,
    resume: Path | None = None,
    train: TrainConfig = TrainConfig(),
    log=print,
    progress: bool = True,
    device: str = "cpu",
    command: str | None = None,
    crop_top_px: int | None = None,
    half_turn: bool = True,
) -> Path:
    """Train (or resume) a decoder for ``budget_s`` seconds; returns the checkpoint path.

    ``crop_top_px``: the finest crop's side for a new crop decoder (halved per level below it; default:
    :func:`crop_sizes_for`, from the product's size); a resumed run keeps its checkpoint's. ``half_turn``: False
    gives a new crop decoder the flattened rotation even where the product has a half-turn symmetry.

    Writes ``out`` (.pt + .yaml, updated every ``checkpoint_every_s``) and ``out.csv`` (the log);
    ``command`` is recorded in the YAML's ``commands`` (one entry per run) for reproduction.
    """
    product = load_product(product_name)
    state = RunState()
    if resume is not None:
        weights, config, extra = load_checkpoint(resume, device)
        cfg = DecoderConfig.from_dict(config["decoder"])
        train = resumed_config(config.get("train", {}), train)
        state = RunState.from_config(config)
    else:
        overrides = {} if crop_top_px is None else {"crop_px": crop_sides(crop_top_px)}
        if not half_turn and architecture == "crop":
            overrides["half_turn_axis"] = ()
        cfg = decoder_config_for(product, architecture, **overrides)
    train = replace(train, grow_at=check_grow_at(train.grow_at, len(cfg.levels_px)))
    if train.class_balance < 0:
        raise ValueError(f"class_balance must be >= 0, got {train.class_balance}")
    if train.class_balance > 0 and not train.class_weights:
        train = replace(train, class_weights=class_balance_weights(product, cfg, train.class_balance, seed=train.seed))
        log(f"class weights (balance {train.class_balance}): " + ", ".join(f"{n} {w:.2f}" for n, w in zip(product.class_names, train.class_weights)))
    class_weights = torch.tensor(train.class_weights) if train.class_weights else None
    if command:
        state.commands.append(command)
    torch.manual_seed(train.seed + state.step)
    model = build_decoder(cfg).to(device)
    if train.optimizer == "sgd":
        opt = torch.optim.SGD(model.parameters(), lr=train.lr, momentum=train.momentum)
    else:
        # fused: one kernel over all parameters; the lunchbox crop decoder's update (5.8 M weights, 4.7 M of them
        # the seed layer's) 20-33 -> 6 ms on Zen 3, 2 threads (docs/eval/decoder/s29/coarse_step.txt)
        opt = torch.optim.AdamW(model.parameters(), lr=train.lr, weight_decay=train.weight_decay, fused=True)
    if resume is not None:
        model.load_state_dict(weights)
        if "optimizer" in extra:
            opt.load_state_dict(extra["optimizer"])
    product_src = product.name if product.root is None else str(product.root)
    levels = len(cfg.levels_px)
    stream = {"level": None, "batches": None}

    def next_batch(level: int):
        """The next batch with targets up to ``level``; a grown run restarts its stream when a level joins."""
        if stream["level"] != level:
            stream["batches"] = None  # shuts down the old workers before the new ones start
            stream["batches"] = batch_iterator(product_src, cfg, train.batch, train.seed, state.step, train.workers, level)
            stream["level"] = level
        return next(stream["batches"])

    bf16 = use_bf16(train.bf16, device)
    autocast = "cpu" if device == "cpu" else "cuda"
    out = Path(out)

    t_run = time.monotonic()

    def step() -> list[float]:
        top = grown_level(train.grow_at, levels, (time.monotonic() - t_run) / budget_s)
        q, t, R_allo, dist, tg = next_batch(top)
        with torch.autocast(device_type=autocast, dtype=torch.bfloat16, enabled=bf16):
            outs = model_outputs(model, q.to(device), t.to(device), R_allo.to(device), dist.to(device), train.finest_batch or None, top)
        losses = [level_loss(o, g[: len(o)].to(device), train.ce_weight, class_weights) for o, g in zip(outs, tg)]
        loss = torch.stack(losses).mean()  # the paper: (L1 + ... + L5) / 5, over the levels trained so far
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        return [loss.item(), *[x.item() for x in losses], *[math.nan] * (levels - len(losses))]

    def evaluate() -> tuple[list[dict], str]:
        scores = evaluate_decoder(model, product, n=train.eval_poses)
        model.train()
        return scores, ", ".join(f"{s['level_px']}px {s['face_iou']:.3f}" for s in scores)

    def save() -> None:
        config = {"decoder": cfg.to_dict(), "train": train.to_dict(), **state.to_config()}
        save_checkpoint(out, model.state_dict(), config, extra={"optimizer": opt.state_dict()})

    model.train()
    run_budgeted(
        step,
        budget_s=budget_s,
        state=state,
        loop=LoopConfig(train.lr, train.lr_final, train.lr_schedule, train.eval_every_s, train.checkpoint_every_s),
        optimizer=opt,
        eval_fn=evaluate,
        save_fn=save,
        csv_path=out.with_suffix(".csv"),
        csv_header=["loss", *[f"loss_{s}" for s in cfg.levels_px]],
        append_csv=resume is not None,
        log=log,
        progress_desc=f"{product_name}/{cfg.architecture}" if progress else None,
    )
    return out
