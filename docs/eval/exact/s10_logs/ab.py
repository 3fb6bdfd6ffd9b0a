"""A/B configs on the same frames, interleaved: python ab.py PRODUCT FRAMES CASE 'dict(...)' 'dict(...)' ...
Each dict is an EstimatorConfig override; GEN=exact in the environment picks the exact generator, TH=2 two threads.
Configs with the same codebook settings share one codebook (built once). Since session 22 (docs/eval/eq1):
the codebook's key includes eq1_ignore_bg_prob (its tables count G's pixels by it),
and each row also gives the mean signed depth error (estimate minus truth, mm; negative: too near)."""

import numpy as np

import os
import sys

import torch

from c2f_pose_ros.estimation import estimator as E
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import evaluate, make_test_set, summarize
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product

torch.set_num_threads(int(os.environ.get("TH", "1")))
name, n, case = sys.argv[1], int(sys.argv[2]), sys.argv[3]
gen = os.environ.get("GEN", "learned")
cfgs = [eval(a) for a in sys.argv[4:]]
p = load_product(name)
G = load_generator(p, gen)
frames = make_test_set(p, G.cfg.native_camera, n=n, case=case)


def key(c):
    return c.codebook_size, c.codebook_level, c.codebook_turns, c.eq1_ignore_bg_prob


ests = []
for c in cfgs:
    ec = EstimatorConfig(**c)
    same = [e for e in ests if key(e.cfg) == key(ec) and e._codebook is not None]
    if same:
        orig = E.CoarseToFineEstimator._build_codebook
        E.CoarseToFineEstimator._build_codebook = lambda self, shared=same[0]._codebook: shared
        ests.append(CoarseToFineEstimator(G, ec))
        E.CoarseToFineEstimator._build_codebook = orig
    else:
        ests.append(CoarseToFineEstimator(G, ec))
rows = [[] for _ in cfgs]
for f in frames:
    for i, e in enumerate(ests):
        rows[i] += [dict(r, dz_mm=1000 * (r.pop('_result').T_cam_obj[2, 3] - f.T_cam_obj[2, 3])) for r in evaluate(e, p, [f], G.cfg.native_camera, keep_histories=True)]
for c, r in zip(cfgs, rows):
    s = summarize(r, p.diameter_m)
    print(
        f"{name} {case} {c}: rot {s['rx_deg_mean']:.2f}/{s['ry_deg_mean']:.2f}/{s['rz_deg_mean']:.2f} t {s['tx_mm_mean']:.2f}/{s['ty_mm_mean']:.2f}/{s['tz_mm_mean']:.2f} signed tz {np.mean([x['dz_mm'] for x in r]):+.2f} fail {s['failure_rate_30deg']:.2f} it {s['iterations_mean']:.0f} median {s['time_s_median']:.2f} s mean {s['time_s_mean']:.2f} s",
        flush=True,
    )
    print("   per-frame rot", [round(x["rot_deg"], 1) for x in r], flush=True)
