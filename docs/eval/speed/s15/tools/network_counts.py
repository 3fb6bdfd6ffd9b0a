"""Per estimate: network passes by crop level (linearisations and direct forwards, their batch and time) and iterations per level.

    PYTHONPATH=. python docs/eval/speed/s15/tools/network_counts.py PRODUCT FRAMES ['dict(config overrides)']
"""
import collections
import sys
import time

import numpy as np
import torch

from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models import decoder as D
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product

torch.set_num_threads(2)
name, n = sys.argv[1], int(sys.argv[2])
p = load_product(name)
G = load_generator(p, "learned")
frames = make_test_set(p, G.cfg.native_camera, n=n, case="gt")
est = CoarseToFineEstimator(G, EstimatorConfig(**(eval(sys.argv[3]) if len(sys.argv) > 3 else {})))
cnt = collections.Counter()
tim = collections.Counter()
orig_lin = D.PoseDecoder.linearize_crops
def lin(self, R, d, lvl, step):
    t=time.perf_counter()
    r = orig_lin(self, R, d, lvl, step)
    tim[f"lin{lvl}"] += time.perf_counter()-t
    cnt[f"lin{lvl}"] += 1
    cnt[f"linB{lvl}"] += len(R)
    return r
D.PoseDecoder.linearize_crops = lin
orig_fwd = D.CropDecoder.forward
def fwd(self, R, d, max_level=None):
    t=time.perf_counter()
    r = orig_fwd(self, R, d, max_level)
    tim[f"net{max_level}"] += time.perf_counter()-t
    cnt[f"net{max_level}"] += 1
    cnt[f"netB{max_level}"] += len(R)
    return r
D.CropDecoder.forward = fwd
ts=[]
its=collections.Counter()
for f in frames:
    t=time.perf_counter()
    r = est.estimate(f.mask, G.cfg.native_camera)
    ts.append(time.perf_counter()-t)
    for k, v in r.iterations.items():
        its[k] += v
print("median", np.median(ts), "mean", np.mean(ts))
print("per frame counts", {k: round(v/n,2) for k,v in sorted(cnt.items())})
print("per frame ms", {k: round(1000*v/n,1) for k,v in sorted(tim.items())})
print("iters per frame", {k: round(v/n,1) for k,v in sorted(its.items())})
