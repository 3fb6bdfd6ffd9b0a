"""Session 37: the close-turn retry from the exact 180 deg turns (``flip_nudge_deg`` ()) against the turns and their
nudges (the default, +-16 / +-32 deg about the two object axes across each turn), bf16 as shipped, on 25 frames of
a case and seed of one product, paired in one process (NUDGES: comma-separated angles per setting).

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s37/flip_nudge.py CASE SEED PRODUCT [NUDGES e.g. 16,32 ...]
"""
import sys

import numpy as np
import torch

from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import evaluate, make_test_set
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product

torch.set_num_threads(1)
case, seed = sys.argv[1], int(sys.argv[2])
for name in sys.argv[3:4]:
    p = load_product(name)
    G = load_generator(p)
    cam = G.cfg.native_camera
    frames = make_test_set(p, cam, n=25, case=case, seed=seed)
    nudges = [tuple(float(a) for a in v.split(",")) for v in (sys.argv[4:] if len(sys.argv) > 4 else [])] or [EstimatorConfig.flip_nudge_deg]
    for label, nudge in [("exact turns", ())] + [(f"nudged {n}", n) for n in nudges]:
        rows = evaluate(CoarseToFineEstimator(G, EstimatorConfig(flip_nudge_deg=nudge)), p, frames, cam)
        rot = np.array([r["rot_deg"] for r in rows])
        tz = np.array([r["tz_mm"] for r in rows])
        t = np.array([r["time_s"] for r in rows])
        ok = ~np.array([r["failed"] for r in rows])
        bad = [(i, "flagged" if rows[i]["failed"] else "PUBLISHED") for i in np.flatnonzero(rot > 30)]
        print(f"{name} {case} {seed} {label:18s}: mean rot {rot.mean():.2f} deg, published {ok.sum()} (mean rot {rot[ok].mean():.2f}, "
              f"tz {tz[ok].mean():.2f} mm), >30: {bad}, median s {np.median(t):.2f}, total s {t.sum():.1f}", flush=True)
