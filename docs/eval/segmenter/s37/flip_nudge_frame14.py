"""Session 37: the sandwich's ground-truth frame 14 (seed 2024, bf16) with four nudge settings of the close-turn retry.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s37/flip_nudge_frame14.py
"""
import numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.estimation import estimator as E
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product
from c2f_pose_ros.core.metrics import rotation_error_deg
p = load_product("sandwich"); G = load_generator(p); cam = G.cfg.native_camera
frames = make_test_set(p, cam, n=25, case="gt", seed=2024)
f = frames[14]
for nudge in ((16.0,), (8.0, 16.0), (12.0, 24.0), (16.0, 32.0)):
    est = E.CoarseToFineEstimator(G, E.EstimatorConfig(flip_nudge_deg=nudge))
    r = est.estimate(f.mask, cam)
    print(nudge, f"err {rotation_error_deg(r.T_cam_obj, f.T_cam_obj):.1f} loss {r.loss:.4f} time {r.time_s:.2f}", flush=True)
