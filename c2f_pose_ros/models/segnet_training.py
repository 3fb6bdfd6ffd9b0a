"""Training data, loss, evaluation and the training run of the SegNet surface segmenter.

Frames come from :class:`~c2f_pose_ros.rendering.rgb.RGBSynthesizer` with the *training*
appearance (texture families, backgrounds, lighting), rendered directly in the two views the
network sees (:class:`~c2f_pose_ros.models.segnet.Segmenter`): the centred square view of the
camera (first pass; at run time it also looks through squares beside it, at the same scale) and
a square around the product, its box jittered the way a first pass errs (second pass). The
held-out evaluation runs both passes on whole camera frames with the *held-out* appearance,
which training never renders. A pool of frames is kept and a few are replaced every step.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
import yaml

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.metrics import class_ious
from c2f_pose_ros.models.checkpoint import load_checkpoint, save_checkpoint
from c2f_pose_ros.models.precision import use_bf16
from c2f_pose_ros.models.segnet import (
    FIRST_PASS_SQUARES,
    ROI_MARGIN_OFFSETS,
    LiteSegNet,
    Segmenter,
    SegmenterInput,
    SegNet,
    SegNetConfig,
    build_segnet,
    normalize,
    product_views,
)
from c2f_pose_ros.models.training import LoopConfig, RunState, WeightAverage, resumed_config, run_budgeted
from c2f_pose_ros.products import SHIPPED, Product, load_product
from c2f_pose_ros.rendering.rgb import RGBConfig, RGBSynthesizer, SyntheticFrame


@dataclass(frozen=True)
class SegTrainConfig:
    """Segmenter training hyper-parameters (saved in the checkpoint's YAML).

    ``full_view_prob`` of the frames are square views of the image's short side (the first pass's,
    anywhere along the long side); the rest are squares around the product (the second pass); each
    run sets its own, a resume too. ``border_prob``: the chance a frame's product is pushed onto the
    camera image's border, partly out of view (:meth:`~c2f_pose_ros.rendering.rgb.RGBSynthesizer.sample_pose`;
    the held-out set's is 0.15); each run's own, a resume's too. Each
    surface shows the product's own design (:func:`~c2f_pose_ros.rendering.textures.product_look`)
    with ``look_prob``, else a random texture of its appearance. ``bf16``: autocast where the CPU has bf16 instructions
    (:func:`~c2f_pose_ros.models.precision.use_bf16`; emulated, it made steps 2.4x slower) and
    the network gains from it (``bf16_pays``: SegNet does, lite0 does not). ``lr`` 1e-3 is
    lite0's (an ImageNet-trained encoder); SegNet from scratch was trained at 2e-3.
    ``shapes_prob``: the chance of flat textured shapes over a frame's background
    (:attr:`~c2f_pose_ros.rendering.rgb.RGBConfig.shapes_prob`); checkpoints saved before it
    existed resume with the default (what session 23's fine-tuning of the shipped weights ran).
    ``gamma_prob``: the chance of a camera-response curve that darkens or lifts the shaded faces
    (:attr:`~c2f_pose_ros.rendering.rgb.RGBConfig.gamma_prob`); likewise resumed with the default
    when the checkpoint predates it (session 24). ``face_shade_prob``: the chance the product's
    surfaces are shaded one by one (:attr:`~c2f_pose_ros.rendering.rgb.RGBConfig.face_shade_prob`;
    off unless asked: fine-tuning the sandwich and rice ball with it at 0.5 scored lower, session 25),
    resumed the same way. ``ema_decay``: the checkpoint's weights (what is evaluated, exported and shipped) are
    the exponential moving average of the trained ones (:class:`~c2f_pose_ros.models.training.WeightAverage`,
    about the last ``1 / (1 - ema_decay)`` steps; the trained weights are kept beside them for a resume); 0: the
    trained weights themselves, as every run before session 32. The held-out score of single checkpoints
    swung by up to 0.05 between evaluations (session 31), while the mean of a lineage's checkpoints scored
    above each of them (``docs/eval/segmenter/s32/soup.py``).
    """

    batch: int = 16
    lr: float = 1e-3
    lr_final: float = 5e-5
    lr_schedule: str = "cosine"
    weight_decay: float = 1e-4
    dice_weight: float = 0.5
    fg_weight: float = 5.0
    pool_size: int = 384
    refresh_per_step: int = 2
    bf16: bool = True
    full_view_prob: float = 0.3
    border_prob: float = 0.15
    look_prob: float = 0.8
    shapes_prob: float = 0.5
    gamma_prob: float = 0.5
    face_shade_prob: float = 0.0
    seed: int = 0
    eval_every_s: float = 300.0
    checkpoint_every_s: float = 120.0
    eval_frames: int = 32
    ema_decay: float = 0.9995


def synthesizer(product: Product, config: RGBConfig) -> RGBSynthesizer:
    """The synthesizer of ``product`` with the other shipped products as distractors."""
    others = tuple(load_product(n) for n in SHIPPED if n != product.name)
    return RGBSynthesizer(product, config, distractors=others)


def training_view(synth: RGBSynthesizer, camera: PinholeCamera, size: int, rng: np.random.Generator, full_view_prob: float,
                  border_prob: float = 0.15) -> SyntheticFrame:
    """One ``size`` px frame the network sees of a random pose in ``camera`` (the full camera).

    With ``full_view_prob`` a square of the short side anywhere along the long side (where the
    first pass's squares lie, :meth:`SegmenterInput.across`); otherwise the square
    :meth:`SegmenterInput.around_roi` makes around the product's projected box, with the box
    grown, shrunk and shifted by up to ~20% and a random margin, as a first pass misses it.
    Pixels of the square outside the camera image are black background, as at run time.
    """
    T = synth.sample_pose(camera, rng, border_prob=border_prob)
    if rng.random() < full_view_prob:
        return synth.render(T, full_view_square(camera, size, rng).camera(camera), rng)
    hull = synth.product.mesh.convex_hull.vertices
    uv = camera.project(hull @ T[:3, :3].T + T[:3, 3])
    lo = np.clip(np.nanmin(uv, axis=0), 0, [camera.width - 1, camera.height - 1])
    hi = np.clip(np.nanmax(uv, axis=0), 0, [camera.width - 1, camera.height - 1])
    side = np.maximum(hi - lo, 4.0) * rng.uniform(0.8, 1.2, 2)
    centre = (lo + hi) / 2 + rng.uniform(-0.1, 0.1, 2) * side
    box = (*(centre - side / 2).round().astype(int), *np.ceil(side).astype(int))
    inp = SegmenterInput.around_roi(box, size, margin=rng.uniform(0.1, 0.45))
    frame = synth.render(T, inp.camera(camera), rng)
    # Network pixel -> camera pixel (the map of SegmenterInput.crop): black outside the image.
    c = inp.x0 + (np.arange(size) + 0.5) * inp.side / size - 0.5
    r = inp.y0 + (np.arange(size) + 0.5) * inp.side / size - 0.5
    outside = ((r < -0.5) | (r > camera.height - 0.5))[:, None] | ((c < -0.5) | (c > camera.width - 0.5))[None, :]
    frame.rgb[outside] = 0
    frame.labels[outside] = 0
    return frame


def full_view_square(camera: PinholeCamera, size: int, rng: np.random.Generator) -> SegmenterInput:
    """A square of ``camera``'s short side at a uniformly random place along its long side: a training full view.

    The first pass looks through such squares from one end of the image to the other
    (:meth:`SegmenterInput.across`). Until session 37 training saw the centred one only, so a product pushed
    onto the image's left or right border never showed at the first pass's scale, though its end squares see it.
    """
    side = min(camera.width, camera.height)
    at = int(rng.integers(max(camera.width, camera.height) - side + 1))
    return SegmenterInput(at, 0, side, size) if camera.width >= camera.height else SegmenterInput(0, at, side, size)


def render_frames(product: Product, cam: PinholeCamera, n: int, rng: np.random.Generator, config: RGBConfig) -> tuple[np.ndarray, np.ndarray]:
    """``(rgb (n, H, W, 3) uint8, labels (n, H, W) uint8)`` of random poses seen by ``cam``."""
    synth = synthesizer(product, config)
    frames = [synth.sample(cam, rng, border_prob=0.15) for _ in range(n)]
    return np.stack([f.rgb for f in frames]), np.stack([f.labels for f in frames])


def seg_loss(logits: torch.Tensor, labels: torch.Tensor, dice_weight: float, fg_weight: float = 1.0) -> torch.Tensor:
    """Cross-entropy (surface classes weighted ``fg_weight`` against background) + ``dice_weight`` x soft Dice.

    The product covers ~7% of the pixels: with unweighted cross-entropy the network first collapses
    to "all background" and stays there for hundreds of steps (measured: 0 foreground pixels after
    380 steps); ``fg_weight = 5`` gets 92% of the foreground right in 80 steps of the same overfit test.

    Args:
        logits: (B, C, S, S); labels: (B, S, S) int64 class ids.
    """
    logits = logits.float()
    weight = torch.full((logits.shape[1],), float(fg_weight), device=logits.device)
    weight[0] = 1.0
    ce = F.cross_entropy(logits, labels, weight=weight)
    p = torch.softmax(logits, dim=1)
    oh = F.one_hot(labels, logits.shape[1]).permute(0, 3, 1, 2).float()
    inter = (p * oh).sum(dim=(0, 2, 3))
    denom = p.sum(dim=(0, 2, 3)) + oh.sum(dim=(0, 2, 3))
    present = oh.sum(dim=(0, 2, 3)) > 0
    dice = 1 - (2 * inter[present] + 1) / (denom[present] + 1)
    return ce + dice_weight * dice.mean()


def surface_iou(pred: np.ndarray, gt: np.ndarray, num_classes: int) -> float:
    """Mean IoU over the surface classes (1..C-1) that occur in ``gt`` or ``pred``, summed over the set."""
    ious, unions = class_ious(pred, gt, num_classes)
    return float(ious[unions > 0].mean()) if unions.any() else 0.0


def heldout_set(product: Product, n: int, seed: int = 777, look: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Held-out whole camera frames (640 x 480): backgrounds, lights and distractor textures training never uses.

    Args:
        look: the product shows its own design (the deployed case); False: every surface gets a
            texture family training never used (unseen products).
    """
    return render_frames(product, default_camera(), n, np.random.default_rng(seed), RGBConfig.heldout(look_prob=1.0 if look else 0.0))


def default_camera() -> PinholeCamera:
    """The 640 x 480 camera training and evaluation render with (the decoders' native camera)."""
    return PinholeCamera.realsense_d435_color()


def silhouette_iou(pred: np.ndarray, gt: np.ndarray) -> float:
    """IoU of the product's pixels (any surface class) over a set of label images."""
    union = np.logical_or(pred > 0, gt > 0).sum()
    return float(np.logical_and(pred > 0, gt > 0).sum() / union) if union else 0.0


@torch.inference_mode()
def evaluate_segmenter(net: SegNet | LiteSegNet, product: Product, rgb: np.ndarray, labels: np.ndarray, refine: bool = True,
                       margin_offsets: tuple[float, ...] = ROI_MARGIN_OFFSETS, first_pass_squares: int = FIRST_PASS_SQUARES,
                       mirror: bool = True, turns: bool = True) -> dict:
    """Mean surface IoU, per-class IoU and silhouette IoU of ``net`` on camera frames ``(rgb, labels)``.

    Args:
        refine: both passes of :meth:`Segmenter.segment` (False: the first pass only).
        margin_offsets: the views of the second pass (:class:`Segmenter`).
        first_pass_squares: the squares of the first pass (:class:`Segmenter`).
        mirror: average each view with its mirror image where the product is its own mirror image
            (:attr:`~c2f_pose_ros.products.model.Product.mirror_keeps_classes`), as the nodes do.
        turns: average each view with its quarter turns where the product's segmenter does
            (:attr:`~c2f_pose_ros.products.model.Product.segmenter_turns`), as the nodes do.
    """
    net.eval()
    seg = Segmenter(net, margin_offsets=margin_offsets, first_pass_squares=first_pass_squares, **product_views(product, mirror, turns))
    pred = np.stack([seg.segment(x, refine=refine) for x in rgb])
    ious, unions = class_ious(pred, labels, product.num_classes)
    per_class = {product.class_names[c]: float(ious[c - 1]) if unions[c - 1] else None for c in range(1, product.num_classes)}
    return {"mean_surface_iou": surface_iou(pred, labels, product.num_classes), "per_class": per_class,
            "silhouette_iou": silhouette_iou(pred, labels)}


# Held-out mean surface IoU the segmenter issue asks of shipped weights.
TARGET_IOU = 0.90


def recorded_iou(path: str | Path) -> float | None:
    """The last held-out mean surface IoU recorded beside segmenter weights ``<stem>.pt`` (in ``<stem>.yaml``;
    None: never evaluated)."""
    with open(Path(path).with_suffix(".yaml"), encoding="utf-8") as f:
        config = yaml.safe_load(f) or {}
    for entry in reversed(config.get("history", [])):
        score = entry.get("eval", {}).get("mean_surface_iou")
        if score is not None:
            return float(score)
    return None


def load_segmenter(path: str | Path, device: str = "cpu", product: Product | None = None) -> SegNet | LiteSegNet:
    """Load a trained segmenter network (eval mode) from ``<stem>.pt`` + ``<stem>.yaml``.

    Args:
        product: check that the weights are this product's, with its current surface classes
            (default: the catalogue product the weights name).

    Raises:
        ValueError: weights of another product, or trained before its surface classes changed.
    """
    weights, config, _ = load_checkpoint(path, device)
    net = build_segnet(SegNetConfig.from_dict(config["segnet"]))
    product = product or load_product(net.cfg.product)
    if net.cfg.product != product.name:
        raise ValueError(f"{path} was trained for {net.cfg.product!r}, not {product.name!r}")
    if net.cfg.num_classes != product.num_classes:
        raise ValueError(f"{path} has {net.cfg.num_classes} classes, product {product.name!r} has {product.num_classes} "
                         "(its surface classes changed): retrain it with c2f_train_segmenter")
    net.load_state_dict(weights)
    return net.eval().to(device)


def train_segmenter(
    product_name: str,
    out: Path,
    budget_s: float,
    resume: Path | None = None,
    train: SegTrainConfig = SegTrainConfig(),
    net_cfg: SegNetConfig | None = None,
    log=print,
    progress: bool = True,
    command: str | None = None,
    input_px: int | None = None,
) -> Path:
    """Train (or resume) the segmenter of a product for ``budget_s`` seconds; returns the checkpoint.

    ``input_px``: with ``resume``, go on at another network input side (both architectures are fully
    convolutional, so the weights carry over; the pool and the checkpoint take the new side); a new
    run takes its side from ``net_cfg``.
    """
    product = load_product(product_name)
    state = RunState()
    if resume is not None:
        weights, config, extra = load_checkpoint(resume)
        net_cfg = SegNetConfig.from_dict(config["segnet"])
        if input_px is not None and input_px != net_cfg.input_px:
            log(f"input side {net_cfg.input_px} -> {input_px} px")
            net_cfg = replace(net_cfg, input_px=input_px)
        train = resumed_config(config.get("train", {}), train)
        state = RunState.from_config(config)
    else:
        net_cfg = net_cfg or SegNetConfig(product=product.name, num_classes=product.num_classes)
    if command:
        state.commands.append(command)
    torch.manual_seed(train.seed + state.step)
    rng = np.random.default_rng([train.seed, state.step])
    net = build_segnet(net_cfg, imagenet=resume is None)
    opt = torch.optim.AdamW(net.parameters(), lr=train.lr, weight_decay=train.weight_decay)
    if resume is not None:
        # A run with an average saved its trained weights beside the averaged ones (the checkpoint's model).
        net.load_state_dict(extra.get("train_weights", weights))
        if "optimizer" in extra:
            opt.load_state_dict(extra["optimizer"])
    average = WeightAverage(net, train.ema_decay, state=weights if resume is not None else None) if train.ema_decay > 0 else None
    bf16 = use_bf16(train.bf16 and net.bf16_pays)
    cam = default_camera()
    synth = synthesizer(product, RGBConfig.training(look_prob=train.look_prob, shapes_prob=train.shapes_prob, gamma_prob=train.gamma_prob,
                                                           face_shade_prob=train.face_shade_prob))

    def view() -> SyntheticFrame:
        return training_view(synth, cam, net_cfg.input_px, rng, train.full_view_prob, train.border_prob)

    log(f"rendering a pool of {train.pool_size} training frames")
    pool = [view() for _ in range(train.pool_size)]
    held_rgb, held_lab = heldout_set(product, train.eval_frames)
    out = Path(out)

    def step() -> list[float]:
        for _ in range(train.refresh_per_step):
            pool[int(rng.integers(len(pool)))] = view()
        idx = rng.choice(len(pool), train.batch, replace=False)
        x = normalize(np.stack([pool[i].rgb for i in idx])).contiguous(memory_format=torch.channels_last)
        y = torch.from_numpy(np.stack([pool[i].labels for i in idx]).astype(np.int64))
        net.train()
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            logits = net(x)
        loss = seg_loss(logits, y, train.dice_weight, train.fg_weight)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        if average is not None:
            average.update(net)
        return [loss.item()]

    def evaluate() -> tuple[dict, str]:
        if average is None:
            scores = evaluate_segmenter(net, product, held_rgb, held_lab)
            return scores, f"held-out mean surface IoU {scores['mean_surface_iou']:.3f}"
        scores = evaluate_segmenter(average.module(net), product, held_rgb, held_lab)
        scores["trained_weights_surface_iou"] = evaluate_segmenter(net, product, held_rgb, held_lab)["mean_surface_iou"]
        return scores, (f"held-out mean surface IoU {scores['mean_surface_iou']:.3f} (averaged weights; "
                        f"the trained ones {scores['trained_weights_surface_iou']:.3f})")

    def save() -> None:
        config = {"segnet": net_cfg.to_dict(), "train": vars(train), **state.to_config()}
        if average is None:
            save_checkpoint(out, net.state_dict(), config, extra={"optimizer": opt.state_dict()})
        else:
            save_checkpoint(out, average.state, config, extra={"optimizer": opt.state_dict(), "train_weights": net.state_dict()})

    run_budgeted(
        step,
        budget_s=budget_s,
        state=state,
        loop=LoopConfig(train.lr, train.lr_final, train.lr_schedule, train.eval_every_s, train.checkpoint_every_s),
        optimizer=opt,
        eval_fn=evaluate,
        save_fn=save,
        csv_path=out.with_suffix(".csv"),
        csv_header=["loss"],
        append_csv=resume is not None,
        log=log,
        progress_desc=f"segnet/{product_name}" if progress else None,
    )
    return out
