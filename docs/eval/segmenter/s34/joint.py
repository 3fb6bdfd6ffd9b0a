"""One segmenter for several products against one per product, at equal training time (session 34).

The issue asks for the choice between one network per product and one network for all products with their
own class sets, measured. The joint network here is the shipped ``lite0`` with one output channel per
surface class of every product plus the shared background: products ``sandwich`` (6 surface classes) and
``riceball`` (5) give 12 channels. Each training step draws a batch of one product (they alternate) and
its loss (``seg_loss``, the shipped one) is taken over the background and that product's own channels
only, so each product keeps its own class set and the encoder and decoder are shared. At run time the
segmenter of product P reads the background and P's channels (``ProductView``), so the network's cost is
that of one per-product network.

Equal time: the joint network trains for the sum of the per-product runs' budgets (``--budget-min``, 40 =
2 x 20), from the same ImageNet encoder, with the same hyper-parameters (``SegTrainConfig`` defaults, no
weight average: ``ema_decay`` 0, since an average over 2000 steps would still hold the first minutes'
weights), the same seed and the same frame pools (384 frames per product). The per-product baselines are
``c2f_train_segmenter --product P --out runs/s34seg/sep_P --budget-min 20 --seed 0 --threads 1
--eval-every-s 100000 --ema-decay 0``. Scores: ``c2f_bench_segmenter``'s held-out surface IoU (both passes,
three views, 64 frames, seed 2024 and 7), by ``score`` below for all three networks.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s34/joint.py train --budget-min 40 --out runs/s34seg/joint
    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s34/joint.py score runs/s34seg/joint.pt runs/s34seg/sep_sandwich.pt \
        runs/s34seg/sep_riceball.pt --seeds 2024 7
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
import torch
from torch import nn

from c2f_pose_ros.models.checkpoint import load_checkpoint, save_checkpoint
from c2f_pose_ros.models.segnet import SegNetConfig, build_segnet, normalize
from c2f_pose_ros.models.segnet_training import (
    SegTrainConfig,
    default_camera,
    evaluate_segmenter,
    heldout_set,
    load_segmenter,
    seg_loss,
    synthesizer,
    training_view,
)
from c2f_pose_ros.models.training import LoopConfig, RunState, run_budgeted
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.rgb import RGBConfig

PRODUCTS = ("sandwich", "riceball")


def channel_sets(products) -> dict[str, list[int]]:
    """Each product's output channels of the joint network: background (0), then its surface classes."""
    sets, first = {}, 1
    for name in products:
        n = load_product(name).num_classes - 1
        sets[name] = [0, *range(first, first + n)]
        first += n
    return sets


class ProductView(nn.Module):
    """The joint network seen as product ``name``'s segmenter: (B, 3, S, S) -> (B, C_name, S, S) logits."""

    bf16_pays = False

    def __init__(self, net: nn.Module, name: str, channels: list[int]) -> None:
        super().__init__()
        self.net = net
        self.cfg = dataclasses.replace(net.cfg, product=name, num_classes=len(channels))
        self.register_buffer("channels", torch.tensor(channels), persistent=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net(x).index_select(1, self.channels)


def train(out: Path, budget_s: float, seed: int = 0, pool_size: int = SegTrainConfig.pool_size) -> None:
    sets = channel_sets(PRODUCTS)
    cfg = SegTrainConfig(seed=seed, ema_decay=0.0, eval_every_s=1e9, pool_size=pool_size)
    net_cfg = SegNetConfig(product="+".join(PRODUCTS), num_classes=1 + sum(len(c) - 1 for c in sets.values()))
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng([cfg.seed, 0])
    net = build_segnet(net_cfg, imagenet=True)
    opt = torch.optim.AdamW(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    cam = default_camera()
    look = RGBConfig.training(look_prob=cfg.look_prob, shapes_prob=cfg.shapes_prob, gamma_prob=cfg.gamma_prob,
                              face_shade_prob=cfg.face_shade_prob)
    synths = {p: synthesizer(load_product(p), look) for p in PRODUCTS}
    print(f"rendering pools of {cfg.pool_size} training frames for {PRODUCTS}", flush=True)
    pools = {p: [training_view(s, cam, net_cfg.input_px, rng, cfg.full_view_prob) for _ in range(cfg.pool_size)] for p, s in synths.items()}
    state = RunState(commands=[" ".join(sys.argv)])

    def step() -> list[float]:
        p = PRODUCTS[state.step % len(PRODUCTS)]
        pool = pools[p]
        for _ in range(cfg.refresh_per_step):
            pool[int(rng.integers(len(pool)))] = training_view(synths[p], cam, net_cfg.input_px, rng, cfg.full_view_prob)
        idx = rng.choice(len(pool), cfg.batch, replace=False)
        x = normalize(np.stack([pool[i].rgb for i in idx])).contiguous(memory_format=torch.channels_last)
        y = torch.from_numpy(np.stack([pool[i].labels for i in idx]).astype(np.int64))
        net.train()
        logits = net(x)[:, sets[p]]
        loss = seg_loss(logits, y, cfg.dice_weight, cfg.fg_weight)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        return [loss.item()]

    def save() -> None:
        save_checkpoint(out, net.state_dict(), {"segnet": net_cfg.to_dict(), "train": vars(cfg), "channels": sets, **state.to_config()})

    run_budgeted(step, budget_s=budget_s, state=state,
                 loop=LoopConfig(cfg.lr, cfg.lr_final, cfg.lr_schedule, cfg.eval_every_s, cfg.checkpoint_every_s),
                 optimizer=opt, eval_fn=lambda: ({}, "no held-out evaluation during the run"), save_fn=save,
                 csv_path=out.with_suffix(".csv"), csv_header=["loss"], append_csv=False, log=lambda m: print(m, flush=True))


def segmenters(path: Path) -> dict[str, nn.Module]:
    """The product segmenters a checkpoint holds: one for a per-product run, one per product for the joint one."""
    weights, config, _ = load_checkpoint(path)
    if "channels" not in config:
        net = load_segmenter(path)
        return {net.cfg.product: net}
    net = build_segnet(SegNetConfig.from_dict(config["segnet"]))
    net.load_state_dict(weights)
    net.eval()
    return {p: ProductView(net, p, c).eval() for p, c in config["channels"].items()}


def score(paths: list[Path], seeds: list[int], frames: int) -> None:
    print(f"held-out mean surface IoU, both passes, three views, {frames} frames (c2f_bench_segmenter's sets)")
    for path in paths:
        weights, config, _ = load_checkpoint(path)
        for product, seg in segmenters(path).items():
            p = load_product(product)
            ious = [evaluate_segmenter(seg, p, *heldout_set(p, frames, s))["mean_surface_iou"] for s in seeds]
            print(f"{path.name:<20} {product:<9} steps {config.get('step')}: " + "  ".join(f"seed {s} {v:.3f}" for s, v in zip(seeds, ious)),
                  flush=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("train")
    t.add_argument("--out", type=Path, required=True)
    t.add_argument("--budget-min", type=float, default=40.0)
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--pool-size", type=int, default=SegTrainConfig.pool_size, help="frames per product (a smoke test: fewer)")
    s = sub.add_parser("score")
    s.add_argument("paths", type=Path, nargs="+")
    s.add_argument("--seeds", type=int, nargs="+", default=[2024, 7])
    s.add_argument("--frames", type=int, default=64)
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    if args.cmd == "train":
        train(args.out.with_suffix(".pt"), args.budget_min * 60, args.seed, args.pool_size)
    else:
        score(args.paths, args.seeds, args.frames)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
