"""python runner_up.py PRODUCT_DIR N i,j,...: for test frames (N-frame set) the exact estimate, whether it is flagged
ambiguous, and the rotation errors (with the product's symmetries) of the estimate and of its runner-up (the turn)."""
import sys
import numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.products import load_product
p = load_product(sys.argv[1]); G = exact_decoder(p); cam = G.cfg.native_camera
S = p.symmetry_transforms(continuous_step_deg=5.0)
est = CoarseToFineEstimator(G, EstimatorConfig())
frames = make_test_set(p, cam, n=int(sys.argv[2]), case="gt")
for i in map(int, sys.argv[3].split(",")):
    f = frames[i]
    r = est.estimate(f.mask, cam)
    ru = "none" if r.runner_up is None else f"{rotation_error_deg(r.runner_up, f.T_cam_obj, S):.1f} deg"
    print(f"frame {i}: ambiguous {r.ambiguous}, failed {r.failed}; estimate {rotation_error_deg(r.T_cam_obj, f.T_cam_obj, S):.1f} deg, "
          f"runner-up {ru}; {r.reason}", flush=True)
