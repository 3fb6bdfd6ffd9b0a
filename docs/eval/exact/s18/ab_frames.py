"""python abframes.py PRODUCT 'i,j,k' 'dict(...)' ... (BLUR env: exact crop blur; exact generator)"""
import os, sys
import numpy as np, torch
import c2f_pose_ros.models.decoder as D
D.EXACT_CROP_BLUR_PX = float(os.environ.get("BLUR", "0"))
torch.set_num_threads(1)
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.core.geometry import geodesic_angle
from c2f_pose_ros.products import load_product
p = load_product(sys.argv[1]); idx = [int(x) for x in sys.argv[2].split(",")]
G = D.exact_decoder(p)
if os.environ.get("SOFT"):  # the soft rasteriser's edge softness (render pixels)
    import dataclasses
    G.net.config = dataclasses.replace(G.net.config, softness_px=float(os.environ["SOFT"]))
frames = make_test_set(p, G.cfg.native_camera, n=int(os.environ.get("N", "25")), case="gt")  # the poses depend on n
for c in sys.argv[3:]:
    est = CoarseToFineEstimator(G, EstimatorConfig(**eval(c)))
    out = []
    for i in idx:
        r = est.estimate(frames[i].mask, G.cfg.native_camera)
        out.append(f"{i}: {np.degrees(geodesic_angle(r.T_cam_obj[:3,:3][None], frames[i].T_cam_obj[:3,:3][None])[0]):.1f} deg {r.time_s:.1f} s")
    print(c, "; ".join(out), flush=True)
