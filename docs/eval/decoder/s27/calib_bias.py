"""Per-class logit biases of a crop decoder's heads, fitted for argmax face IoU (session 27 experiment).

python calib_bias.py CKPT [N_CALIB] [OUT.pt]: fits on N_CALIB poses of seed 11 (not the benchmark's 999), reports
the held-out face IoU per level (64 poses of seed 999, 1280 px truth, as ``evaluate_decoder``) before and after, and
writes the weights with the biases folded into the heads to OUT.pt (+ .yaml) if given. TH threads (default 2).
"""
import os
import sys

import numpy as np
import torch

from c2f_pose_ros.core.geometry import matrix_to_quat, quat_to_matrix
from c2f_pose_ros.models.decoder import downsample_labels
from c2f_pose_ros.models.decoder_training import DecoderData, evaluate_decoder, iou_scores, load_decoder
from c2f_pose_ros.models.warp import allocentric
from c2f_pose_ros.products import load_product

torch.set_num_threads(int(os.environ.get("TH", "2")))
path = sys.argv[1]
n_cal = int(sys.argv[2]) if len(sys.argv) > 2 else 64
model = load_decoder(path)
p = load_product(model.cfg.product)
C = p.num_classes
data = DecoderData(p, model.cfg)
T = data.poses(n_cal, np.random.default_rng(11))
q = torch.as_tensor(matrix_to_quat(T[:, :3, :3]), dtype=torch.float32)
t = torch.as_tensor(T[:, :3, 3], dtype=torch.float32)
cam = model.cfg.native_camera.square_view(1280)
top = [data.renderer.render_labels(Ti, cam) for Ti in T]
L = len(model.cfg.levels_px)
gts = [np.stack([downsample_labels(lab, C, model.cfg.levels_px[lv]) for lab in top]) for lv in range(L)]
with torch.no_grad():
    R_allo = allocentric(quat_to_matrix(q), t)
    logits = [x.float() for x in model.net(R_allo, t.norm(dim=-1))]
serves = {}
for lv in range(L):
    serves.setdefault(model.source_level(lv), []).append(lv)


def score(k, b):
    out = []
    with torch.no_grad():
        probs = torch.softmax(logits[k] + b[None, :, None, None], dim=1)
        for lv in serves[k]:
            img = model._place(probs, t, lv, None)
            out.append(iou_scores(img.argmax(1).numpy(), gts[lv], C)[1])
    return float(np.mean(out))


biases = {}
grid = np.round(np.arange(-1.5, 1.51, 0.1), 2)
for k in sorted(serves):
    b = torch.zeros(C)
    best = score(k, b)
    start = best
    for _ in range(2):
        for c in range(1, C):
            for v in grid:
                trial = b.clone()
                trial[c] = float(v)
                s = score(k, trial)
                if s > best + 1e-5:
                    best, b = s, trial
    biases[k] = b
    print(f"crop level {k} (serves {[model.cfg.levels_px[lv] for lv in serves[k]]} px): calibration face IoU {start:.4f} -> {best:.4f}, "
          f"biases {[round(float(x), 2) for x in b]}", flush=True)

before = evaluate_decoder(model, p, n=64)
with torch.no_grad():
    for k, b in biases.items():
        model.net.heads[k].bias += b.to(model.net.heads[k].bias.dtype)
after = evaluate_decoder(model, p, n=64)
print("held-out face IoU (64 poses, seed 999) before: " + " / ".join(f"{s['face_iou']:.3f}" for s in before))
print("held-out face IoU (64 poses, seed 999) after:  " + " / ".join(f"{s['face_iou']:.3f}" for s in after))
print("held-out silhouette before: " + " / ".join(f"{s['silhouette_iou']:.3f}" for s in before))
print("held-out silhouette after:  " + " / ".join(f"{s['silhouette_iou']:.3f}" for s in after))
if len(sys.argv) > 3:
    from c2f_pose_ros.models.checkpoint import load_checkpoint, save_checkpoint

    _, config, _ = load_checkpoint(path)
    config.setdefault("calibration", {})["head_bias"] = {int(k): [round(float(x), 3) for x in b] for k, b in biases.items()}
    save_checkpoint(sys.argv[3], {k: v.float() for k, v in model.state_dict().items()}, config, half=True)
    print(f"wrote {sys.argv[3]}")
