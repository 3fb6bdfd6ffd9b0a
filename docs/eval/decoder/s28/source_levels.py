"""Held-out face IoU per level of a crop decoder when level l's image is the crop of level l + k warped at 2^k
times the size and area-pooled by 2^k (k = 0: its own crop), 64 poses of the benchmark's seed 999 against the
1280 px truth: python source_levels.py PRODUCT [CKPT]   (TH threads, default 2)."""

import os
import sys

import numpy as np
import torch
import torch.nn.functional as F

from c2f_pose_ros.core.geometry import matrix_to_quat, quat_to_matrix
from c2f_pose_ros.models.checkpoint import weights_path
from c2f_pose_ros.models.decoder import downsample_labels
from c2f_pose_ros.models.decoder_training import DecoderData, iou_scores, load_decoder
from c2f_pose_ros.models.warp import allocentric, warp_crops
from c2f_pose_ros.products import load_product

torch.set_num_threads(int(os.environ.get("TH", "2")))
product = load_product(sys.argv[1])
G = load_decoder(sys.argv[2] if len(sys.argv) > 2 else weights_path(product, "crop", None), product=product)
cfg = G.cfg
data = DecoderData(product, cfg)
T = data.poses(64, np.random.default_rng(999))
q = torch.as_tensor(matrix_to_quat(T[:, :3, :3]), dtype=torch.float32)
t = torch.as_tensor(T[:, :3, 3], dtype=torch.float32)
cam = cfg.native_camera.square_view(cfg.levels_px[-1] * 4)
top = [data.renderer.render_labels(Ti, cam) for Ti in T]
L = len(cfg.levels_px)
with torch.inference_mode():
    R_allo = allocentric(quat_to_matrix(q), t)
    crops = [torch.softmax(x.float(), 1) for x in G.net(R_allo, t.norm(dim=-1))]
    for level in range(1, L):
        n = cfg.levels_px[level]
        gt = np.stack([downsample_labels(lab, product.num_classes, n) for lab in top])
        row = []
        for src in range(level, L):
            k = 1 << (src - level)
            img = warp_crops(crops[src], t, cfg.native_camera.square_view(n * k), cfg.diameter_m, cfg.fill)
            img = F.avg_pool2d(img, k) if k > 1 else img
            row.append(f"crop {cfg.crop_px[src]} px x{k}: {iou_scores(img.argmax(1).numpy(), gt, product.num_classes)[1]:.4f}")
        print(f"{n} px: " + ", ".join(row), flush=True)
