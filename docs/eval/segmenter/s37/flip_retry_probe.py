import sys, numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.estimation import estimator as E
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product
from c2f_pose_ros.core.geometry import matrix_to_quat
p = load_product("sandwich"); G = load_generator(p); cam = G.cfg.native_camera
seed, fi = int(sys.argv[1]), int(sys.argv[2])
f = make_test_set(p, cam, n=25, case="gt", seed=seed)[fi]
def s_of(T):
    t = T[:3, 3]; return torch.tensor([[t[0]/t[2], t[1]/t[2], np.log(t[2])]], dtype=torch.float32)
def q_of(T): return torch.tensor(matrix_to_quat(T[:3, :3])[None], dtype=torch.float32)
for bf in (True, False):
    est = E.CoarseToFineEstimator(G, E.EstimatorConfig(bf16=bf))
    res = est.estimate(f.mask, cam)
    tgt320 = est.prepare_target(f.mask, cam)
    targets = est._targets(tgt320, [1, 2, 3, 4])
    R = res.T_cam_obj[:3, :3]; Rt = f.T_cam_obj[:3, :3]
    ang = np.degrees(np.arccos(np.clip((np.trace(R.T @ Rt) - 1) / 2, -1, 1)))
    out = [f"bf16={bf}: err {ang:.1f} deg conf {res.confidence:.2f} failed {res.failed} amb {res.ambiguous} loss {res.loss:.4f}"]
    for name, T in (("result", res.T_cam_obj), ("truth", f.T_cam_obj)):
        for amp in (True, False):
            est._bf16 = amp
            ls = [float(est._render_loss(q_of(T), s_of(T), lv, targets[lv])[0]) for lv in (1, 2, 3, 4)]
            out.append(f"  {name} scored {'bf16' if amp else 'fp32'} L1..L4 " + " ".join(f"{v:.4f}" for v in ls))
    print("\n".join(out), flush=True)
est = E.CoarseToFineEstimator(G, E.EstimatorConfig(bf16=True))
res = est.estimate(f.mask, cam)
tgt320 = est.prepare_target(f.mask, cam); targets = est._targets(tgt320, [1, 2, 3, 4])
qf, tf = E._flipped(res.T_cam_obj, est._centre_obj, angles_deg=(180.0,), symmetries=est._symmetries)
T0 = res.T_cam_obj
for lv in (1, 2, 3, 4):
    base = float(est._render_loss(q_of(T0), s_of(T0), lv, targets[lv])[0])
    r = []
    for q, t in zip(qf, tf):
        s = torch.tensor([[t[0]/t[2], t[1]/t[2], np.log(t[2])]], dtype=torch.float32)
        r.append(float(est._render_loss(torch.tensor(q[None], dtype=torch.float32), s, lv, targets[lv])[0]) / base)
    print("level", lv, "turn/result loss ratios", " ".join(f"{v:.2f}" for v in r))
from scipy.spatial.transform import Rotation as Rot
rv = Rot.from_matrix(T0[:3, :3].T @ f.T_cam_obj[:3, :3]).as_rotvec()
print("result->truth in object frame: angle", np.degrees(np.linalg.norm(rv)), "axis", rv / np.linalg.norm(rv))
for q in qf:
    rv2 = Rot.from_matrix(T0[:3, :3].T @ Rot.from_quat(q).as_matrix()).as_rotvec(); print("turn axis", np.round(rv2 / np.linalg.norm(rv2), 3), np.degrees(np.linalg.norm(rv2)))
print("symmetries", est._symmetries, "centre", est._centre_obj)
from functools import partial
for bf in (True, False):
    est._bf16 = bf
    for first in (1, 2, 3):
        r2 = est._estimate_ours(targets, tgt320, starts=(qf[1:2], tf[1:2]), first_level=first)
        R = r2.T_cam_obj[:3, :3]; ang = np.degrees(np.arccos(np.clip((np.trace(R.T @ f.T_cam_obj[:3, :3]) - 1) / 2, -1, 1)))
        print(f"retry from the y turn, bf16={bf}, first level {first}: loss {r2.loss:.4f}, err {ang:.1f} deg, conf {r2.confidence:.2f}")
est._bf16 = True
Rturn = Rot.from_quat(qf[1]).as_matrix()
Q, Tt = [qf[1]], [tf[1]]
for ax in (np.array([1, 0, 0]), np.array([0, 0, 1])):
    for a in (-16, -8, 8, 16):
        Rn = Rturn @ Rot.from_rotvec(np.radians(a) * ax).as_matrix()
        Q.append(Rot.from_matrix(Rn).as_quat()); Tt.append(tf[1])
Q, Tt = np.array(Q), np.array(Tt)
for first in (1, 2):
    r2 = est._estimate_ours(targets, tgt320, starts=(Q, Tt), first_level=first)
    R = r2.T_cam_obj[:3, :3]; ang = np.degrees(np.arccos(np.clip((np.trace(R.T @ f.T_cam_obj[:3, :3]) - 1) / 2, -1, 1)))
    print(f"9 starts around the y turn, bf16, first level {first}: loss {r2.loss:.4f}, err {ang:.1f} deg, conf {r2.confidence:.2f}")
def around(qt, tt, axes, angles):
    Rt_ = Rot.from_quat(qt).as_matrix(); Q, T_ = [qt], [tt]
    for ax in axes:
        for a in angles:
            Q.append(Rot.from_matrix(Rt_ @ Rot.from_rotvec(np.radians(a) * np.asarray(ax, float)).as_matrix()).as_quat()); T_.append(tt)
    return np.array(Q), np.array(T_)
for label, axes, angles in (("7: +-10 about x y z", np.eye(3), (-10, 10)), ("5: +-12 about x z", (np.array([1,0,0]), np.array([0,0,1])), (-12, 12)), ("7: +-15 about x y z", np.eye(3), (-15, 15))):
    Q, Tt = around(qf[1], tf[1], axes, angles)
    r2 = est._estimate_ours(targets, tgt320, starts=(Q, Tt), first_level=1)
    R = r2.T_cam_obj[:3, :3]; ang = np.degrees(np.arccos(np.clip((np.trace(R.T @ f.T_cam_obj[:3, :3]) - 1) / 2, -1, 1)))
    print(f"{label}: loss {r2.loss:.4f}, err {ang:.1f} deg, time {r2.time_s:.2f}")
