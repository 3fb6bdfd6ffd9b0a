"""python probe_levels.py PRODUCT FRAME [N]: each +-20 deg hop of the exact result searched alone from 80 px:
error deg and the last Eq. 1 at 80 / 160 / 320 px (does a coarser level rank the hops as 320 px does?)."""
from _frame import err, est, i, r, t320, tg
from c2f_pose_ros.estimation.estimator import _flipped

print(f"frame {i}: result {err(r.T_cam_obj):.1f} deg loss {r.loss:.4f}", flush=True)
q, t = _flipped(r.T_cam_obj, est._centre_obj, angles_deg=(20.0, -20.0))
for k in range(len(q)):
    rr = est._estimate_ours(tg, t320, starts=(q[k:k + 1], t[k:k + 1]), first_level=2)
    first, last = {}, {}
    for px, it, l in rr.loss_history:
        first.setdefault(px, l)
        last[px] = l
    print(f"hop {k}: {err(rr.T_cam_obj):.1f} deg loss {rr.loss:.4f}, " + " ".join(f"{px}px {first[px]:.4f}->{l:.4f}" for px, l in last.items()), flush=True)
