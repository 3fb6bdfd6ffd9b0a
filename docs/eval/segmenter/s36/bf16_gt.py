"""Session 36: the estimator with and without bf16 autocast on ground-truth (or corrupted) masks, 25 frames of seed 2024.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s36/bf16_gt.py PRODUCT gt|corrupted
"""
import numpy as np, torch, sys, time
torch.set_num_threads(1)
from c2f_pose_ros.estimation.evaluation import make_test_set, evaluate
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product
name, case = sys.argv[1], sys.argv[2]
p = load_product(name)
G = load_generator(p)
cam = G.cfg.native_camera
frames = make_test_set(p, cam, n=25, case=case, seed=2024)
for bf16 in (True, False):
    rows = evaluate(CoarseToFineEstimator(G, EstimatorConfig(bf16=bf16)), p, frames, cam)
    rot = np.array([r["rot_deg"] for r in rows]); t = np.array([r["time_s"] for r in rows]); tz = np.array([r["tz_mm"] for r in rows])
    print(f"{name} {case} bf16={bf16}: mean rot {rot.mean():.2f} deg, >30: {(rot > 30).sum()}, tz {tz.mean():.2f} mm, failed {sum(r['failed'] for r in rows)}, median s {np.median(t):.2f}", flush=True)
