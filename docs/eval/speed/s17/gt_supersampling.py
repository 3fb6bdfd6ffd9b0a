"""How the held-out ground truth's area-downsampling scores the decoder: the face IoU per level of argmax G
against labels rendered at 320 px and majority-pooled (the benchmark's: a 2x2 block split 2-2 goes to the
lower class id), and against labels rendered at 4x the level's size (or more) and pooled, where such ties
are rare. python gt_supersampling.py PRODUCT CKPT [POSES]   (TH threads, default 1)."""

import os
import sys

import numpy as np
import torch

from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.models.decoder import downsample_labels
from c2f_pose_ros.models.decoder_training import DecoderData, iou_scores, load_decoder
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import one_hot

torch.set_num_threads(int(os.environ.get("TH", "1")))
product = load_product(sys.argv[1])
model = load_decoder(sys.argv[2], product=product).eval()
n = int(sys.argv[3]) if len(sys.argv) > 3 else 64
data = DecoderData(product, model.cfg)
T = data.poses(n, np.random.default_rng(999))  # evaluate_decoder's held-out poses
q = torch.as_tensor(matrix_to_quat(T[:, :3, :3]), dtype=torch.float32)
t = torch.as_tensor(T[:, :3, 3], dtype=torch.float32)
C = product.num_classes
cam = model.cfg.native_camera
renders = {px: np.stack([data.renderer.render_labels(Ti, cam.square_view(px)) for Ti in T]) for px in (320, 1280)}
for level, px in enumerate(model.cfg.levels_px):
    with torch.inference_mode():
        pred = np.concatenate([model(q[i : i + 16], t[i : i + 16], level).argmax(1).numpy() for i in range(0, n, 16)])
    row = []
    for src in (320, 1280):
        gt = np.stack([downsample_labels(r, C, px) for r in renders[src]])
        row.append(iou_scores(pred, gt, C)[1])
    k = 320 // px
    if k > 1:  # pixels whose 320 px block has two classes tied for the most samples
        oh = torch.from_numpy(one_hot(renders[320], C)).float()
        pooled = torch.nn.functional.avg_pool2d(oh, k)
        top2 = pooled.topk(2, dim=1).values
        ties = float(((top2[:, 0] == top2[:, 1]) & (top2[:, 0] > 0)).sum() / (pooled[:, 1:].sum(1) > 0).sum())
    else:
        ties = 0.0
    print(f"{px} px: face IoU vs 320 px render pooled {row[0]:.3f}, vs 1280 px render pooled {row[1]:.3f}; "
          f"tied blocks {100 * ties:.1f}% of the product's pixels", flush=True)
