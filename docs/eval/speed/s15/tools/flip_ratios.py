"""Eq. 1 of each 180 deg turn of a result over the result's own, at 40, 80 and 160 px (the flip check's ratios).

    PYTHONPATH=. python docs/eval/speed/s15/tools/flip_ratios.py PRODUCT FRAMES
"""
import sys

import numpy as np
import torch

from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _flipped, eq1_loss
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product

torch.set_num_threads(2)
name, n = sys.argv[1], int(sys.argv[2])
p = load_product(name)
G = load_generator(p, "learned")
frames = make_test_set(p, G.cfg.native_camera, n=n, case="gt")
est = CoarseToFineEstimator(G, EstimatorConfig(flip_check_ratio=0.0))
for i, f in enumerate(frames):
    r = est.estimate(f.mask, G.cfg.native_camera)
    t320 = est.prepare_target(f.mask, G.cfg.native_camera)
    out = []
    for lv in (1, 2, 3):
        tg = est._targets(t320, [lv])[lv]
        qf, tf = _flipped(r.T_cam_obj, est._centre_obj, angles_deg=(180.0,), symmetries=est._symmetries)
        q = torch.tensor(np.vstack([matrix_to_quat(r.T_cam_obj[:3, :3])[None], qf]), dtype=torch.float32)
        t = torch.tensor(np.vstack([r.T_cam_obj[:3, 3][None], tf]), dtype=torch.float32)
        w, tgt = est._window(t, lv, tg)
        with torch.no_grad():
            loss = eq1_loss(est.G(q, t, lv, w).float(), tgt).numpy()
        out.append((loss[1:] / loss[0]).round(1).tolist())
    print(i, round(rotation_error_deg(r.T_cam_obj, f.T_cam_obj), 1), "40:", out[0], "80:", out[1], "160:", out[2])
