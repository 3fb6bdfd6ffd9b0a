"""Paired: an older commit's estimator against the working tree's, interleaved frame by frame in one process.

    mkdir -p /tmp/old_tree && git archive c297244 c2f_pose_ros | tar -x -C /tmp/old_tree   # the commit to compare with
    mkdir -p /tmp/oldpkg && mv /tmp/old_tree/c2f_pose_ros /tmp/oldpkg/c2f_old
    grep -rl c2f_pose_ros /tmp/oldpkg/c2f_old | xargs sed -i 's/c2f_pose_ros/c2f_old/g'
    TH=2 OLDPKG=/tmp/oldpkg PYTHONPATH=. python docs/eval/speed/s14/ab_code.py PRODUCT N CASE ['dict(new cfg)' ['dict(old cfg)']]

Both load the same shipped weights (GEN=exact: the exact generator); TH: torch threads (default 2).
"""
import importlib
import os
import sys
import time

import torch

from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import evaluate, make_test_set, summarize
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product

sys.path.insert(0, os.environ.get("OLDPKG", "/tmp/oldpkg"))
OE = importlib.import_module("c2f_old.estimation.estimator")
ODT = importlib.import_module("c2f_old.models.decoder_training")
OP = importlib.import_module("c2f_old.products")

torch.set_num_threads(int(os.environ.get("TH", "2")))
name, n, case = sys.argv[1], int(sys.argv[2]), sys.argv[3]
new_cfg = eval(sys.argv[4]) if len(sys.argv) > 4 else {}
old_cfg = eval(sys.argv[5]) if len(sys.argv) > 5 else {}
p = load_product(name)
G = load_generator(p, os.environ.get("GEN", "learned"))
frames = make_test_set(p, G.cfg.native_camera, n=n, case=case)
t0 = time.perf_counter()
new = CoarseToFineEstimator(G, EstimatorConfig(**new_cfg))
print("new build", round(time.perf_counter() - t0, 2), "s")
t0 = time.perf_counter()
old = OE.CoarseToFineEstimator(ODT.load_generator(OP.load_product(name), os.environ.get("GEN", "learned")), OE.EstimatorConfig(**old_cfg))
print("old build", round(time.perf_counter() - t0, 2), "s")
rows = {"old": [], "new": []}
for f in frames:
    rows["old"] += evaluate(old, p, [f], G.cfg.native_camera)
    rows["new"] += evaluate(new, p, [f], G.cfg.native_camera)
for k, r in rows.items():
    s = summarize(r, p.diameter_m)
    print(f"{name} {case} {k} {new_cfg if k == 'new' else old_cfg}: rot {s['rx_deg_mean']:.2f}/{s['ry_deg_mean']:.2f}/{s['rz_deg_mean']:.2f} t {s['tx_mm_mean']:.2f}/{s['ty_mm_mean']:.2f}/{s['tz_mm_mean']:.2f} fail {s['failure_rate_30deg']:.2f} it {s['iterations_mean']:.0f} median {s['time_s_median']:.3f} s mean {s['time_s_mean']:.3f} s", flush=True)
    print("   per-frame rot", [round(x["rot_deg"], 1) for x in r], flush=True)
