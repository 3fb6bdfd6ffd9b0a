"""python probe_levels.py PRODUCT FRAME [N]: each +-20 deg hop of the exact result searched alone from 80 px:
error deg and the last Eq. 1 at 80 / 160 / 320 px (does a coarser level rank the hops as 320 px does?)."""
import sys
import numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _flipped
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.core.geometry import geodesic_angle
from c2f_pose_ros.products import load_product

p = load_product(sys.argv[1]); i = int(sys.argv[2]); n = int(sys.argv[3]) if len(sys.argv) > 3 else 25
G = exact_decoder(p)
cam = G.cfg.native_camera
est = CoarseToFineEstimator(G, EstimatorConfig())
f = make_test_set(p, cam, n=n, case="gt")[i]
S = p.symmetry_transforms(continuous_step_deg=5.0)[:, :3, :3]
err = lambda T: float(np.degrees(geodesic_angle(np.broadcast_to(T[:3, :3], S.shape) @ S, np.broadcast_to(f.T_cam_obj[:3, :3], S.shape))).min())
t320 = est.prepare_target(f.mask, cam)
tg = est._targets(t320)
r = est.estimate(f.mask, cam, )
print(f"frame {i}: result {err(r.T_cam_obj):.1f} deg loss {r.loss:.4f}", flush=True)
q, t = _flipped(r.T_cam_obj, est._centre_obj, angles_deg=(20.0, -20.0))
for k in range(len(q)):
    rr = est._estimate_ours(tg, t320, starts=(q[k:k + 1], t[k:k + 1]), first_level=2)
    first, last = {}, {}
    for px, it, l in rr.loss_history:
        first.setdefault(px, l)
        last[px] = l
    print(f"hop {k}: {err(rr.T_cam_obj):.1f} deg loss {rr.loss:.4f}, " + " ".join(f"{px}px {first[px]:.4f}->{l:.4f}" for px, l in last.items()), flush=True)
