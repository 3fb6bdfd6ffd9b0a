"""Held-out face IoU per level (64 poses) and the truth drift (12 poses) of decoder checkpoints, side by side:
python compare_decoders.py PRODUCT CKPT [CKPT ...]   (TH threads, default 2; N IoU poses, default 64)."""

import os
import sys

import torch

from c2f_pose_ros.models.decoder_training import evaluate_decoder, load_decoder
from c2f_pose_ros.products import load_product
from c2f_pose_ros.tools.bench_decoder import truth_drift

torch.set_num_threads(int(os.environ.get("TH", "2")))
product = load_product(sys.argv[1])
for path in sys.argv[2:]:
    model = load_decoder(path, product=product)
    scores = evaluate_decoder(model, product, n=int(os.environ.get("N", "64")))
    d = truth_drift(model, product, n=12)
    print(f"{path}: face IoU " + " / ".join(f"{s['face_iou']:.3f}" for s in scores)
          + "; silhouette " + " / ".join(f"{s['silhouette_iou']:.3f}" for s in scores)
          + f"; drift {d['rot_deg']:.2f} deg, {d['tx_mm']:.2f} / {d['ty_mm']:.2f} / {d['tz_mm']:.2f} mm", flush=True)
