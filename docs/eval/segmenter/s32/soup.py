"""Session 32: average the weights of checkpoints of one lineage (a "model soup") and score the average.

Each product's checkpoints were fine-tuned one from another (shipped -> session 30 -> session 31), so
they lie in one basin; the mean of their weights is scored on the benchmark's held-out frames
(``c2f_bench_segmenter --frames 64``'s: seed 2024) and on a second set (seed 7), with the BatchNorm
running statistics either averaged too or re-estimated on training-appearance frames.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s32/soup.py sandwich c2f_pose_ros/models/weights/sandwich_segnet.pt runs/s31seg/sandwich_ft2.pt
"""

from __future__ import annotations

import sys

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import load_checkpoint
from c2f_pose_ros.models.segnet_training import (SegTrainConfig, default_camera, evaluate_segmenter, heldout_set, load_segmenter,
                                                 synthesizer, training_view)
from c2f_pose_ros.models.segnet import normalize
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.rgb import RGBConfig


def recalibrate_bn(net, product, frames: int = 256, batch: int = 16, seed: int = 5) -> None:
    """Re-estimate every BatchNorm's running mean/var on ``frames`` training views (cumulative average)."""
    rng = np.random.default_rng(seed)
    synth = synthesizer(product, RGBConfig.training(look_prob=0.8))
    views = [training_view(synth, default_camera(), net.cfg.input_px, rng, SegTrainConfig().full_view_prob) for _ in range(frames)]
    for m in net.modules():
        if isinstance(m, torch.nn.BatchNorm2d):
            m.reset_running_stats()
            m.momentum = None
    net.train()
    with torch.no_grad():
        for i in range(0, frames, batch):
            net(normalize(np.stack([v.rgb for v in views[i:i + batch]])))
    net.eval()


def main() -> None:
    torch.set_num_threads(2)
    name, paths = sys.argv[1], sys.argv[2:]
    product = load_product(name)
    sets = {s: heldout_set(product, 64, s) for s in (2024, 7)}
    states = [load_checkpoint(p)[0] for p in paths]

    def score(net, label):
        r = {s: evaluate_segmenter(net, product, *sets[s]) for s in sets}
        classes = " ".join(f"{k}={v:.2f}" for k, v in r[2024]["per_class"].items() if v is not None)
        print(f"{label:<34} seed 2024 {r[2024]['mean_surface_iou']:.3f}  seed 7 {r[7]['mean_surface_iou']:.3f}  ({classes})", flush=True)

    for p in paths:
        score(load_segmenter(p), p.split("/")[-1])
    net = load_segmenter(paths[0])
    mean = {k: (sum(s[k].float() for s in states) / len(states)).to(states[0][k].dtype) if states[0][k].is_floating_point() else states[0][k]
            for k in states[0]}
    net.load_state_dict(mean)
    score(net.eval(), f"mean of {len(paths)}, BN averaged")
    recalibrate_bn(net, product)
    score(net, f"mean of {len(paths)}, BN re-estimated")


if __name__ == "__main__":
    main()
