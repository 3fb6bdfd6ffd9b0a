"""Truth drift of a shipped decoder under Eq. 1 background rules (session 22): python drift_rules.py PRODUCT N RULE [BLUR_PX]
RULE: eq1 (the paper), eq1sum (a fixed denominator), mse (every pixel), soft, tauP (left out where G gives background >= P),
numall; BLUR_PX: the target's Gaussian blur (the estimator's for a clean mask: 1). Prints the signed depth drift along the ray, mm."""
import sys, numpy as np, torch
from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.models.checkpoint import weights_path
from c2f_pose_ros.models.decoder_training import DecoderData, load_decoder
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import one_hot
torch.set_num_threads(1)
p = load_product(sys.argv[1]); n = int(sys.argv[2]); variant = sys.argv[3]; blur = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
model = load_decoder(weights_path(p.name, "crop"), product=p).eval()
data = DecoderData(p, model.cfg); T = data.poses(n, np.random.default_rng(4242))
lv = 4; cam = model.cfg.level_camera(lv)
def loss_fn(pred, target):
    err = ((pred - target[None]) ** 2).sum(dim=1)
    if variant == "eq1":
        valid = (target[None, 0] < 0.5) | (pred[:, 1:].amax(dim=1) > pred[:, 0])
        return (err * valid).sum(dim=(1, 2)) / valid.sum(dim=(1, 2)).clamp_min(1)
    if variant == "eq1sum":
        valid = (target[None, 0] < 0.5) | (pred[:, 1:].amax(dim=1) > pred[:, 0])
        return (err * valid).sum(dim=(1, 2)) / (target[0] < 0.5).sum()
    if variant.startswith("tau"):
        tau = float(variant[3:])
        valid = (target[None, 0] < 0.5) | (1 - pred[:, 0] > tau)
        return (err * valid).sum(dim=(1, 2)) / valid.sum(dim=(1, 2)).clamp_min(1)
    if variant == "numall":
        valid = (target[None, 0] < 0.5) | (pred[:, 1:].amax(dim=1) > pred[:, 0])
        return err.sum(dim=(1, 2)) / valid.sum(dim=(1, 2)).clamp_min(1)
    if variant == "mse":
        return err.sum(dim=(1, 2)) / (target[0] < 0.5).sum()
    if variant == "soft":  # background-target pixels weighted by G's foreground probability
        w = torch.where(target[None, 0] < 0.5, torch.ones_like(err), 1 - pred[:, 0])
        return (err * w).sum(dim=(1, 2)) / (target[0] < 0.5).sum()
dz = []
for Ti in T:
    oh = one_hot(data.renderer.render_labels(Ti, cam), p.num_classes)
    if blur > 0:
        import cv2
        oh = np.ascontiguousarray(cv2.GaussianBlur(oh.transpose(1, 2, 0), (0, 0), blur).reshape(320, 320, -1).transpose(2, 0, 1))
    tgt = torch.from_numpy(oh)
    q = torch.tensor(matrix_to_quat(Ti[:3, :3])[None], dtype=torch.float32, requires_grad=True)
    t = torch.tensor(Ti[None, :3, 3], dtype=torch.float32, requires_grad=True)
    opt = torch.optim.Adam([{"params": [q], "lr": 2e-3}, {"params": [t], "lr": 3e-4}])
    for k in range(30):
        loss = loss_fn(model(q, t, lv), tgt).sum()
        opt.zero_grad(); loss.backward(); opt.step()
    tt = t.detach().double()[0].numpy(); dz.append(np.dot(tt - Ti[:3, 3], Ti[:3, 3] / np.linalg.norm(Ti[:3, 3])) * 1000)
dz = np.array(dz); print(f"{p.name} {variant} blur {blur}: median |dz| {np.median(np.abs(dz)):.2f} mean {dz.mean():+.2f}  " + " ".join(f"{x:+.1f}" for x in dz), flush=True)
