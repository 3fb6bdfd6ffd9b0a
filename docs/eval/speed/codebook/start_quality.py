"""Start quality: the random SO(3) codebook (codebook_turns 1) against viewing directions x in-plane turns, the turned views built here by hand.
python cbq.py PRODUCT N NDIR NTURN"""

import sys
import time

import numpy as np
import torch
import torch.nn.functional as F

import c2f_pose_ros.models.warp as W
from c2f_pose_ros.core.geometry import geodesic_angle, make_transform, quat_to_matrix
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _Codebook, one_hot
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product

torch.set_num_threads(1)
name, n, ndir, nturn = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
p = load_product(name)
G = load_generator(p, "learned")
cam = G.cfg.native_camera
frames = make_test_set(p, cam, n=n, case="gt")
S = p.symmetry_transforms(continuous_step_deg=5.0)
t0 = time.perf_counter()
est = CoarseToFineEstimator(G, EstimatorConfig(codebook_turns=1))
print("build random", time.perf_counter() - t0)


def fib(N):
    i = np.arange(N) + 0.5
    z = 1 - 2 * i / N
    r = np.sqrt(1 - z * z)
    ph = np.pi * (1 + 5**0.5) * i
    return np.stack([r * np.cos(ph), r * np.sin(ph), z], 1)


V = fib(ndir)
R = []
for v in V:
    a = np.cross(v, [1.0, 0, 0] if abs(v[0]) < 0.9 else [0, 1.0, 0])
    a /= np.linalg.norm(a)
    b = np.cross(v, a)
    R.append(np.stack([a, b, v]))  # rows: R_allo^T e_z = v
R = torch.tensor(np.array(R), dtype=torch.float32)
assert torch.allclose(torch.det(R), torch.ones(len(R)), atol=1e-4)
old = est._codebook
t0 = time.perf_counter()

near, far = G.cfg.distance_range_m
d = torch.full((len(R),), (near + far) / 2)
tables, fg = [], []
with torch.inference_mode():
    for i in range(0, len(R), 250):
        P = G.crops(R[i : i + 250], d[i : i + 250], 1).float()
        A = (P[:, 1:].amax(dim=1) > P[:, 0]).float()
        nn_ = (P**2).sum(dim=1) + 1.0
        tables.append(torch.cat([m.flatten(1) for m in (nn_, A * nn_, A * P[:, 0], P[:, 1:])], dim=1).half())
        fg.append(A.flatten(1).half())
new = _Codebook(R, torch.cat(tables), torch.cat(fg), old.crop_px)
print("build dirs", time.perf_counter() - t0)


def view(image, t, S_, turn):
    # crop_view with the crop's pixel offsets turned by +turn
    k = 4
    tt = torch.as_tensor(t, dtype=torch.float32).reshape(1, 3)
    f_v = float(W.crop_focal_px(float(tt.norm()), S_, G.cfg.diameter_m, G.cfg.fill))
    pos = torch.arange(S_ * k, dtype=torch.float32) / k + (0.5 / k - 0.5)
    yv, xv = torch.meshgrid(pos, pos, indexing="ij")
    c_v = (S_ - 1) / 2.0
    c, s = np.cos(turn), np.sin(turn)
    X, Y = xv - c_v, yv - c_v
    xr, yr = c * X - s * Y, s * X + c * Y
    rays_v = torch.stack([xr / f_v, yr / f_v, torch.ones_like(xv)], -1)
    rays = rays_v @ W.ray_rotation(tt)[0].T
    z = rays[..., 2].clamp_min(1e-6)
    top = G.cfg.level_camera(4)
    u = top.fx * rays[..., 0] / z + top.cx
    v = top.fy * rays[..., 1] / z + top.cy
    H, Wd = image.shape[-2:]
    grid = torch.stack([u / (Wd - 1) * 2 - 1, v / (H - 1) * 2 - 1], -1)[None]
    fgi = F.grid_sample(image[None, 1:].float(), grid, mode="nearest", padding_mode="zeros", align_corners=True)
    fgi = F.avg_pool2d(fgi, k)[0]
    return torch.cat([(1.0 - fgi.sum(0, keepdim=True)).clamp_min(0.0), fgi])


e_old0, e_oldk, e_new0, e_newk, tms = [], [], [], [], []
for f in frames:
    tg = est.prepare_target(f.mask, cam)
    t_init = est._init_translation(tg)
    q0, tt0 = est._codebook_starts(t_init, tg, 12)
    errs = [rotation_error_deg(make_transform(quat_to_matrix(q), tt0[0]), f.T_cam_obj, S) for q in q0]
    e_old0.append(errs[0])
    e_oldk.append(min(errs))
    t1 = time.perf_counter()
    img = torch.from_numpy(one_hot(tg, G.cfg.num_classes))
    turns = np.arange(nturn) * 2 * np.pi / nturn
    views = torch.stack([view(img, t_init, old.crop_px, th) for th in turns])
    est._codebook = new
    L = est._codebook_losses(views)  # (K, D)
    est._codebook = old
    Rr = W.ray_rotation(torch.tensor(t_init[None], dtype=torch.float32))[0].double().numpy()
    order = torch.argsort(L.flatten()).tolist()
    chosen, Rs = [], []
    for idx in order:
        e, k = divmod(idx, nturn)
        th = turns[k]
        Rz = np.array([[np.cos(th), -np.sin(th), 0], [np.sin(th), np.cos(th), 0], [0, 0, 1]])
        Rc = Rr @ Rz @ R[e].double().numpy()
        if all(np.degrees(geodesic_angle(Rc, Rj)) > 15 for Rj in Rs):
            Rs.append(Rc)
        if len(Rs) == 12:
            break
    tms.append(time.perf_counter() - t1)
    errs = [rotation_error_deg(make_transform(Rc, t_init), f.T_cam_obj, S) for Rc in Rs]
    e_new0.append(errs[0])
    e_newk.append(min(errs))


def A(x):
    return f"median {np.median(x):.1f} mean {np.mean(x):.1f} >20: {np.sum(np.array(x) > 20)} >10: {np.sum(np.array(x) > 10)}"


print("old best-ranked", A(e_old0))
print("old best-of-12 ", A(e_oldk))
print("new best-ranked", A(e_new0))
print("new best-of-12 ", A(e_newk))
print("new score ms", 1000 * np.median(tms))
print("per frame old0", [round(x) for x in e_old0])
print("per frame new0", [round(x) for x in e_new0])
