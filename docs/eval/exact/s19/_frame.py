"""Shared by probe_hops.py and probe_levels.py: one test frame (argv PRODUCT FRAME [N]), the exact generator, the default
estimator, its targets and its result, and the rotation error with the product's symmetries."""
import sys

import numpy as np
import torch

from c2f_pose_ros.core.geometry import geodesic_angle
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.products import load_product

torch.set_num_threads(1)
p = load_product(sys.argv[1])
i = int(sys.argv[2])
n = int(sys.argv[3]) if len(sys.argv) > 3 else 25
G = exact_decoder(p)
cam = G.cfg.native_camera
est = CoarseToFineEstimator(G, EstimatorConfig())
f = make_test_set(p, cam, n=n, case="gt")[i]
S = p.symmetry_transforms(continuous_step_deg=5.0)[:, :3, :3]


def err(T):
    """Rotation error (deg) of ``T`` against the frame's truth, with the product's symmetries."""
    return float(np.degrees(geodesic_angle(np.broadcast_to(T[:3, :3], S.shape) @ S, np.broadcast_to(f.T_cam_obj[:3, :3], S.shape))).min())


t320 = est.prepare_target(f.mask, cam)
tg = est._targets(t320)
r = est.estimate(f.mask, cam)
