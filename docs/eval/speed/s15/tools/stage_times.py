"""Per estimate: the time between the estimator's stages (targets, codebook, each level's pruning, moment matching, the
final scoring, the flip check), averaged over frames; a stage that repeats (per level, per search) is summed.

    PYTHONPATH=. python docs/eval/speed/s15/tools/stage_times.py PRODUCT FRAMES ['dict(config overrides)']
"""
import collections
import os
import sys
import time

import torch

from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product

torch.set_num_threads(int(os.environ.get("TH", "2")))
name, n = sys.argv[1], int(sys.argv[2])
cfg = eval(sys.argv[3]) if len(sys.argv) > 3 else {}
p = load_product(name)
G = load_generator(p, "learned")
frames = make_test_set(p, G.cfg.native_camera, n=n, case="gt")
est = CoarseToFineEstimator(G, EstimatorConfig(**cfg))
marks = []
for nm in ["_codebook_starts", "_prune", "_finish", "_close_flips", "_match_moments", "_targets"]:
    f = getattr(est, nm)
    def w(*a, _f=f, _nm=nm, **k):
        marks.append((_nm + ">", time.perf_counter()))
        r = _f(*a, **k)
        marks.append((_nm + "<", time.perf_counter()))
        return r
    setattr(est, nm, w)
acc = collections.defaultdict(float)
for f in frames:
    marks.clear()
    t0 = time.perf_counter()
    est.estimate(f.mask, G.cfg.native_camera)
    marks.append(("end", time.perf_counter()))
    prev, prevn = t0, "start"
    for nm, t in marks:
        acc[prevn + " -> " + nm] += t - prev
        prev, prevn = t, nm
for k, v in acc.items():
    print(f"{1000 * v / n:8.1f} ms  {k}")
print("total", sum(acc.values())/n)
