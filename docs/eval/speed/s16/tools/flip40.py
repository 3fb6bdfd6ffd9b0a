"""Flip-check ratios: Eq. 1 of each 180 deg turn of a result over the result's own, at 80 px (network: the check now),
at 40 px (network) and at 40 px through the codebook's linearisation (no network).

    PYTHONPATH=. python flip40.py PRODUCT FRAMES [case]
"""
import sys, time
import numpy as np
import torch
from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _flipped, eq1_loss, _centres
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product

torch.set_num_threads(2)
name, n = sys.argv[1], int(sys.argv[2])
case = sys.argv[3] if len(sys.argv) > 3 else "gt"
p = load_product(name)
G = load_generator(p, "learned")
frames = make_test_set(p, G.cfg.native_camera, n=n, case=case)
est = CoarseToFineEstimator(G, EstimatorConfig(flip_check_ratio=0.0))
S = p.symmetry_transforms()
tl = [0.0, 0.0, 0.0]
for i, f in enumerate(frames):
    r = est.estimate(f.mask, G.cfg.native_camera)
    t320 = est.prepare_target(f.mask, G.cfg.native_camera)
    qf, tf = _flipped(r.T_cam_obj, est._centre_obj, angles_deg=(180.0,), symmetries=est._symmetries)
    q = torch.tensor(np.vstack([matrix_to_quat(r.T_cam_obj[:3, :3])[None], qf]), dtype=torch.float32)
    t = torch.tensor(np.vstack([r.T_cam_obj[:3, 3][None], tf]), dtype=torch.float32)
    out = []
    for k, (lv, linear) in enumerate(((2, False), (1, False), (1, True))):
        t0 = time.perf_counter()
        tg = est._targets(t320, [lv])[lv]
        w, tgt = est._window(t, lv, tg)
        with torch.no_grad():
            if linear:
                s = torch.cat([t[:, :2] / t[:, 2:], torch.log(t[:, 2:])], dim=1)
                lin = est._linearize(q, s, lv)
                pred = est.G.forward_linearized(lin, q, t, lv, w)
            else:
                pred = est.G(q, t, lv, w)
            loss = eq1_loss(pred.float(), tgt).numpy()
        tl[k] += time.perf_counter() - t0
        out.append((loss[1:] / loss[0]).round(1).tolist())
    print(i, round(rotation_error_deg(r.T_cam_obj, f.T_cam_obj, S), 1), "80:", out[0], "40:", out[1], "40 lin:", out[2], flush=True)
print("ms per check: 80 px %.1f, 40 px %.1f, 40 px linearised %.1f" % tuple(1000 * x / len(frames) for x in tl))
