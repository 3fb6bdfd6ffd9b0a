"""python probe_hops.py PRODUCT FRAME [N]: one frame's exact result, then each hop start searched alone from 80 px
(error deg / Eq. 1 at 320 px), for hops of 10..40 deg about the object axes and about the crop camera's axes."""
import numpy as np

from _frame import err, est, i, r, t320, tg
from c2f_pose_ros.core.geometry import matrix_to_quat, rotation_about
from c2f_pose_ros.estimation.estimator import _flipped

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
