"""python calibrate.py PRODUCT FRAMES SEED {training,heldout} THREADS [W,W,...]

The segmenter's background weight (``Segmenter(background_weight=W)``) against the shipped weights: for
each W, mean surface IoU, silhouette IoU and the median of mask area / true area over FRAMES whole
640 x 480 frames of the training appearance (``training``: what W was chosen on, seed 11) or the
held-out one (``heldout``: seed 2024 is the benchmark's set)."""
import sys

import numpy as np
import torch

from c2f_pose_ros.models.segnet import Segmenter
from c2f_pose_ros.models.segnet_training import default_camera, load_segmenter, render_frames, silhouette_iou, surface_iou
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.rgb import RGBConfig

product, n, seed, split = load_product(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
torch.set_num_threads(int(sys.argv[5]))
weights = [float(w) for w in (sys.argv[6] if len(sys.argv) > 6 else "1,2,3,4,5").split(",")]
look = RGBConfig.heldout(look_prob=1.0) if split == "heldout" else RGBConfig.training(look_prob=1.0)
rgb, gt = render_frames(product, default_camera(), n, np.random.default_rng(seed), look)
net = load_segmenter(f"c2f_pose_ros/models/weights/{product.name}_segnet.pt", product=product)
for w in weights:
    seg = Segmenter(net, background_weight=w)
    pred = np.stack([seg.segment(x) for x in rgb])
    ratio = [(a > 0).sum() / max((b > 0).sum(), 1) for a, b in zip(pred, gt)]
    print(f"{product.name} {split} seed {seed} w={w}: surface {surface_iou(pred, gt, product.num_classes):.3f} "
          f"sil {silhouette_iou(pred, gt):.3f} area ratio median {np.median(ratio):.3f}", flush=True)
