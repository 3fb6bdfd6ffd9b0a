"""Held-out face IoU per class and level of a decoder (session 22): python dec_classes.py PRODUCT [CKPT [N]] (N poses, default 64; 1280 px truth)."""
import sys, numpy as np, torch
from c2f_pose_ros.models.decoder_training import DecoderData, load_decoder, downsample_labels
from c2f_pose_ros.models.checkpoint import weights_path
from c2f_pose_ros.core.metrics import class_ious
from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.products import load_product
torch.set_num_threads(1)
p = load_product(sys.argv[1]); path = sys.argv[2] if len(sys.argv) > 2 else weights_path(p.name, "crop")
model = load_decoder(path, product=p).eval()
data = DecoderData(p, model.cfg); n = int(sys.argv[3]) if len(sys.argv) > 3 else 64
T = data.poses(n, np.random.default_rng(999))
q = torch.as_tensor(matrix_to_quat(T[:, :3, :3]), dtype=torch.float32); t = torch.as_tensor(T[:, :3, 3], dtype=torch.float32)
cam = model.cfg.native_camera.square_view(1280)
top = [data.renderer.render_labels(Ti, cam) for Ti in T]
print(p.class_names, model.cfg.levels_px)
for level in range(5):
    px = model.cfg.levels_px[level]
    gt = np.stack([downsample_labels(l, p.num_classes, px) for l in top])
    with torch.no_grad():
        pred = np.concatenate([model(q[i:i+16], t[i:i+16], level).argmax(1).numpy() for i in range(0, n, 16)])
    ious, un = class_ious(pred, gt, p.num_classes)
    print(px, " ".join(f"{p.class_names[c+1]}={ious[c]:.3f}" for c in range(len(ious))), f"mean={np.mean(ious):.3f}")
