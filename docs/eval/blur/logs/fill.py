"""python fill.py PRODUCT N CASE MODE(raw|hull|holes): signed tz error per frame, with the target filled or not."""
import sys, os, time, numpy as np, torch, cv2
from scipy import ndimage
torch.set_num_threads(1)
from c2f_pose_ros.products import load_product
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import make_test_set, evaluate, summarize
name, n, case, mode = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
p = load_product(name); G = load_generator(p, os.environ.get("GEN", "learned"))
import c2f_pose_ros.estimation.evaluation as EV
KEEP = os.environ.get("KEEP", "bcw")  # b: boundary noise, c: chunks, w: wrong-class blobs
def corrupt(labels, num_classes, rng, strength=1.0):
    out = labels.copy(); fg = labels > 0
    if not fg.any(): return out
    v, u = np.nonzero(fg); size = max(np.ptp(u), np.ptp(v)) + 1
    k = int(rng.integers(1, 4)); kernel = np.ones((2 * k + 1, 2 * k + 1), np.uint8)
    dil = cv2.dilate(labels, kernel); ero = labels.copy(); ero[cv2.erode(fg.astype(np.uint8), kernel) == 0] = 0
    noise = cv2.GaussianBlur(rng.random(labels.shape).astype(np.float32), (0, 0), 4)
    edge = cv2.dilate((cv2.Laplacian(labels.astype(np.float32), cv2.CV_32F) != 0).astype(np.uint8), kernel) > 0
    pick = noise > np.median(noise)
    if "b" in KEEP:
        out[edge & pick] = dil[edge & pick]; out[edge & ~pick] = ero[edge & ~pick]
    def blob(value_fn, apply):
        i = int(rng.integers(len(u)))
        axes = tuple(int(max(1, a)) for a in rng.uniform(0.05, 0.15, 2) * size * strength)
        m = np.zeros(labels.shape, np.uint8)
        cv2.ellipse(m, (int(u[i]), int(v[i])), axes, float(rng.uniform(0, 180)), 0, 360, 1, -1)
        sel = (m > 0) & fg; val = value_fn()
        if apply: out[sel] = val
    for _ in range(int(rng.integers(1, 4))): blob(lambda: 0, "c" in KEEP)
    for _ in range(int(rng.integers(1, 3))): blob(lambda: int(rng.integers(1, num_classes)), "w" in KEEP)
    return out
EV.corrupt_labels = corrupt
frames = make_test_set(p, G.cfg.native_camera, n=n, case=case)

def fill(mask):
    fg = mask > 0
    if not fg.any(): return mask
    if mode == "hull":
        pts = cv2.findNonZero(fg.astype(np.uint8)); hull = cv2.convexHull(pts)
        hm = np.zeros(mask.shape, np.uint8); cv2.fillConvexPoly(hm, hull, 1); region = hm > 0
    else:
        region = ndimage.binary_fill_holes(fg)
    missing = region & ~fg
    if not missing.any(): return mask
    _, (iy, ix) = ndimage.distance_transform_edt(~fg, return_indices=True)
    out = mask.copy(); out[missing] = mask[iy[missing], ix[missing]]
    return out

import c2f_pose_ros.estimation.estimator as E
BLUR = float(os.environ.get("BLUR", "0"))
if BLUR > 0:
    orig_t = E.CoarseToFineEstimator._targets
    def _targets(self, target320, levels=None):
        out = orig_t(self, target320, levels)
        for lv, T in out.items():
            sig = BLUR * self.dcfg.levels_px[lv] / 320
            if sig < 0.3: continue
            oh = T.onehot.numpy().transpose(1, 2, 0)
            b = cv2.GaussianBlur(oh, (0, 0), sig)
            b = b.transpose(2, 0, 1) / b.sum(2)[None].clip(1e-6)
            r = int(np.ceil(2 * sig)); N = oh.shape[0]
            box = None if T.box is None else (max(0, T.box[0] - r), max(0, T.box[1] - r), min(N, T.box[2] + r), min(N, T.box[3] + r))
            out[lv] = E.Target(torch.from_numpy(np.ascontiguousarray(b, dtype=np.float32)), T.labels, box)
        return out
    E.CoarseToFineEstimator._targets = _targets
if "tnorm" in mode:
    def tl(pred, target):
        err = ((pred - target[None]) ** 2).sum(dim=1)
        tfg = target[None, 0] < 0.5
        valid = tfg | (pred[:, 1:].amax(dim=1) > pred[:, 0])
        return (err * valid).sum(dim=(1, 2)) / tfg.sum(dim=(1, 2)).clamp_min(1)
    E.eq1_loss = tl
est = CoarseToFineEstimator(G, EstimatorConfig())
if mode in ("hull", "holes"):
    orig = est.prepare_target
    est.prepare_target = lambda m, c: fill(orig(m, c))
pts = p.sample_points(1000)
rows = []
for f in frames:
    r = evaluate(est, p, [f], G.cfg.native_camera, keep_histories=True)[0]
    res = r.pop("_result")
    dz = (res.T_cam_obj[2, 3] - f.T_cam_obj[2, 3]) * 1000
    tgt = est.prepare_target(f.mask, G.cfg.native_camera)
    print(f"frame {f.index} rot {r['rot_deg']:.2f} dz {dz:+.2f} mm conf {r['confidence']:.2f} t {r['time_s']:.1f}", flush=True)
    rows.append(r)
s = summarize(rows, p.diameter_m)
print(f"{name} {case} {mode}: rot {s['rx_deg_mean']:.2f}/{s['ry_deg_mean']:.2f}/{s['rz_deg_mean']:.2f} t {s['tx_mm_mean']:.2f}/{s['ty_mm_mean']:.2f}/{s['tz_mm_mean']:.2f} fail {s['failure_rate_30deg']:.2f} median {s['time_s_median']:.2f} s")
