"""The coarser levels' destination images as area fractions (soft, the pooled one-hot) instead of their majority
labels (ties to the lower id), A/B on the same frames, interleaved: python ab_area_targets.py PRODUCT FRAMES CASE.
TH threads (default 1)."""

import os
import sys

import torch
import torch.nn.functional as F

from c2f_pose_ros.estimation import estimator as E
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import evaluate, make_test_set, summarize
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import one_hot

torch.set_num_threads(int(os.environ.get("TH", "1")))
name, n, case = sys.argv[1], int(sys.argv[2]), sys.argv[3]
p = load_product(name)
G = load_generator(p, "learned")
frames = make_test_set(p, G.cfg.native_camera, n=n, case=case)
orig_targets = E.CoarseToFineEstimator._targets


def area_targets(self, target320, levels=None):
    out = orig_targets(self, target320, levels)
    full = torch.from_numpy(one_hot(target320, self.num_classes))
    for lv, tg in out.items():
        px = self.dcfg.levels_px[lv]
        if px < target320.shape[-1]:
            out[lv] = tg._replace(onehot=F.avg_pool2d(full[None], target320.shape[-1] // px)[0].contiguous())
    return out


base = CoarseToFineEstimator(G, EstimatorConfig())
soft = CoarseToFineEstimator(G, EstimatorConfig())
soft._codebook = base._codebook
rows = {"majority": [], "area": []}
for f in frames:
    for key, est in (("majority", base), ("area", soft)):
        E.CoarseToFineEstimator._targets = area_targets if key == "area" else orig_targets
        r = evaluate(est, p, [f], G.cfg.native_camera)
        rows[key] += r
E.CoarseToFineEstimator._targets = orig_targets
for key, r in rows.items():
    s = summarize(r, p.diameter_m)
    print(f"{name} {case} {key}: rot {s['rx_deg_mean']:.2f}/{s['ry_deg_mean']:.2f}/{s['rz_deg_mean']:.2f} t {s['tx_mm_mean']:.2f}/{s['ty_mm_mean']:.2f}/{s['tz_mm_mean']:.2f} fail {s['failure_rate_30deg']:.2f} it {s['iterations_mean']:.0f} median {s['time_s_median']:.2f} s", flush=True)
    print("   per-frame rot", [round(x["rot_deg"], 1) for x in r], "tz", [round(x["tz_mm"], 1) for x in r], flush=True)
