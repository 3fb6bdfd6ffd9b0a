"""Held-out face IoU per level of the exact generator against the 1280 px truth, by how many times each level is
rendered at before area-pooling (logs/exact_levels.log; its 'shipped' rows are session 17's 2/2/2/2/1):
python exact_levels.py PRODUCT [N]   (TH threads, default 1)."""

import os
import sys
import time

import torch

from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.models.decoder_training import evaluate_decoder
from c2f_pose_ros.products import load_product

torch.set_num_threads(int(os.environ.get("TH", "1")))
product = load_product(sys.argv[1])
n = int(sys.argv[2]) if len(sys.argv) > 2 else 32


def ss(ks):
    return lambda m: setattr(m, "_supersample", list(ks))


variants = {
    "2/2/2/2/1": ss((2, 2, 2, 2, 1)),  # session 17 (which also used a 64-triangle mesh up to 80 px: no difference)
    "4/4/4/2/1": ss((4, 4, 4, 2, 1)),
    "8/4/2/2/1": ss((8, 4, 2, 2, 1)),
    "16/8/4/2/1": ss((16, 8, 4, 2, 1)),
}
for name, change in variants.items():
    m = exact_decoder(product)
    change(m)
    m._fine_cams = [m.cfg.native_camera.square_view(px * k) for px, k in zip(m.cfg.levels_px, m._supersample)]
    t0 = time.perf_counter()
    s = evaluate_decoder(m, product, n=n)
    print(f"{product.name} {name:16s} face " + " / ".join(f"{x['face_iou']:.3f}" for x in s)
          + "  sil " + " / ".join(f"{x['silhouette_iou']:.3f}" for x in s) + f"  ({time.perf_counter() - t0:.0f} s)", flush=True)
