"""python probe_hops.py PRODUCT FRAME [N]: one frame's exact result, then each hop start searched alone from 80 px
(error deg / Eq. 1 at 320 px), for hops of 10..40 deg about the object axes and about the crop camera's axes."""
import sys
import numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _flipped
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.core.geometry import matrix_to_quat, geodesic_angle, rotation_about
from c2f_pose_ros.products import load_product

p = load_product(sys.argv[1]); i = int(sys.argv[2]); n = int(sys.argv[3]) if len(sys.argv) > 3 else 25
G = exact_decoder(p)
cam = G.cfg.native_camera
est = CoarseToFineEstimator(G, EstimatorConfig())
f = make_test_set(p, cam, n=n, case="gt")[i]
S = p.symmetry_transforms(continuous_step_deg=5.0)[:, :3, :3]


def err(T):
    return float(np.degrees(geodesic_angle(np.broadcast_to(T[:3, :3], S.shape) @ S, np.broadcast_to(f.T_cam_obj[:3, :3], S.shape))).min())


t320 = est.prepare_target(f.mask, cam)
tg = est._targets(t320)
r = est.estimate(f.mask, cam)
print(f"frame {i}: result {err(r.T_cam_obj):.1f} deg loss {r.loss:.4f} conf {r.confidence:.2f}, {r.time_s:.1f} s", flush=True)
ray = r.T_cam_obj[:3, 3] / np.linalg.norm(r.T_cam_obj[:3, 3])
for a in (10, 20, 30, 40):
    q, t = _flipped(r.T_cam_obj, est._centre_obj, angles_deg=(a, -a))
    out = []
    for k in range(len(q)):
        rr = est._estimate_ours(tg, t320, starts=(q[k:k + 1], t[k:k + 1]), first_level=2)
        out.append(f"{err(rr.T_cam_obj):.1f}/{rr.loss:.4f}")
    print(f"object axes +-{a}: " + " ".join(out), flush=True)
# about camera-frame axes perpendicular to the ray through the centre
e1 = np.cross(ray, [0, 1, 0]); e1 /= np.linalg.norm(e1); e2 = np.cross(ray, e1)
c_cam = r.T_cam_obj[:3, :3] @ est._centre_obj + r.T_cam_obj[:3, 3]
for a in (20, 40):
    out = []
    for ax in (e1, -e1, e2, -e2, ray, -ray):
        Rh = rotation_about(ax, np.radians(a))
        R = Rh @ r.T_cam_obj[:3, :3]
        t = c_cam - R @ est._centre_obj
        rr = est._estimate_ours(tg, t320, starts=(matrix_to_quat(R)[None], t[None]), first_level=2)
        out.append(f"{err(rr.T_cam_obj):.1f}/{rr.loss:.4f}")
    print(f"camera axes +-{a}: " + " ".join(out), flush=True)
