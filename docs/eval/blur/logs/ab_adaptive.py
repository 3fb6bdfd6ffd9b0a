"""A/B configs on the same frames, interleaved: python ab.py PRODUCT FRAMES CASE 'dict(...)' 'dict(...)' ...
A config key _finer sets models.decoder.FINER_CROP_BELOW_PX for that config."""
import sys, time, numpy as np, torch
import c2f_pose_ros.models.decoder as D
from c2f_pose_ros.products import load_product
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import make_test_set, evaluate, summarize
torch.set_num_threads(1)
name, n, case = sys.argv[1], int(sys.argv[2]), sys.argv[3]; import os; gen = os.environ.get("GEN", "learned")
cfgs = [eval(a) for a in sys.argv[4:]]
p = load_product(name); G = load_generator(p, gen)
frames = make_test_set(p, G.cfg.native_camera, n=n, case=case)
default_finer = D.FINER_CROP_BELOW_PX
from c2f_pose_ros.estimation import estimator as E
ests = []
for c in cfgs:
    ec = EstimatorConfig(**{k: v for k, v in c.items() if not k.startswith("_")})
    same = [e for e in ests if (e.cfg.codebook_size, e.cfg.codebook_level) == (ec.codebook_size, ec.codebook_level)]
    if same:
        orig = E.CoarseToFineEstimator._build_codebook
        E.CoarseToFineEstimator._build_codebook = lambda self: same[0]._codebook
        ests.append(CoarseToFineEstimator(G, ec)); E.CoarseToFineEstimator._build_codebook = orig
    else:
        ests.append(CoarseToFineEstimator(G, ec))
import cv2, types
def rough(m):
    fg = (m > 0).astype(np.float32)
    sm = cv2.GaussianBlur(fg, (0, 0), 2.0) > 0.5
    L = sum(cv2.arcLength(c, True) for c in cv2.findContours(fg.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0])
    return (sm != (fg > 0)).sum() / max(L, 1)
for c, e in zip(cfgs, ests):
    if "_adaptive" in c:
        lo, hi, smax = c["_adaptive"]
        orig = e._targets
        def _targets(target320, levels=None, _orig=orig, _e=e, lo=lo, hi=hi, smax=smax):
            r = rough(target320)
            _e._target_blur_px = 1.0 + (smax - 1.0) * float(np.clip((r - lo) / (hi - lo), 0, 1))
            return _orig(target320, levels)
        e._targets = _targets
rows = [[] for _ in cfgs]
for f in frames:
    for i, (c, e) in enumerate(zip(cfgs, ests)):
        D.FINER_CROP_BELOW_PX = c.get("_finer", default_finer)
        rows[i] += evaluate(e, p, [f], G.cfg.native_camera)
for c, r in zip(cfgs, rows):
    s = summarize(r, p.diameter_m)
    print(f"{name} {case} {c}: rot {s['rx_deg_mean']:.2f}/{s['ry_deg_mean']:.2f}/{s['rz_deg_mean']:.2f} t {s['tx_mm_mean']:.2f}/{s['ty_mm_mean']:.2f}/{s['tz_mm_mean']:.2f} fail {s['failure_rate_30deg']:.2f} it {s['iterations_mean']:.0f} median {s['time_s_median']:.2f} s mean {s['time_s_mean']:.2f} s", flush=True)
    print("   per-frame rot", [round(x['rot_deg'], 1) for x in r], flush=True)
