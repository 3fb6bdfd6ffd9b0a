"""python far_sandwich.py: the shipped sandwich decoder on clean masks rendered nearer and farther than its trained
0.36-0.58 m (the full search; random starts, then the codebook's): the fitted translation and the distance gate's verdict."""
import time

import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, rotation_about
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.decoder_training import load_decoder
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer

cam = PinholeCamera.realsense_d435_color()
dec = load_decoder(WEIGHTS_DIR / "sandwich_crop.pt")
p = load_product("sandwich")
for z in (0.30, 0.45, 0.62, 0.78):
    T = make_transform(rotation_about([0.0, 1.0, 0.3], 0.6), [0.0, 0.01, z])
    mask = LabelRenderer(p).render_labels(T, cam)
    for cs in (0, 300):
        t0=time.time()
        res = CoarseToFineEstimator(dec, EstimatorConfig(codebook_size=cs)).estimate(mask, cam)
        print(z, cs, round(time.time()-t0,2), np.round(res.T_cam_obj[:3,3],3), res.in_range, res.failed, round(res.confidence,2), round(res.iou,2), res.reason[:60])
