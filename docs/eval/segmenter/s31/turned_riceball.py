"""python turned_riceball.py SEED FRAME...: case (c) rice-ball frames (the shipped segmenter) whose estimate is a 120 deg
turn at high confidence: Eq. 1 of the estimate against that of a search started at the truth (from the codebook's level up)."""
import sys

import torch

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.models.segnet import Segmenter
from c2f_pose_ros.models.segnet_training import load_segmenter
from c2f_pose_ros.products import load_product

torch.set_num_threads(2)
cam = PinholeCamera.realsense_d435_color()
p = load_product("riceball")
seg = Segmenter(load_segmenter(WEIGHTS_DIR / "riceball_segnet.pt"))
est = CoarseToFineEstimator(load_generator("riceball"), EstimatorConfig())
seed, want = int(sys.argv[1]), [int(x) for x in sys.argv[2:]]
frames = make_test_set(p, cam, n=51, case="segmenter", seed=seed, segmenter=seg)
for f in frames:
    if f.index not in want:
        continue
    res = est.estimate(f.mask, cam)
    t320 = est.prepare_target(f.mask, cam)
    T = f.T_cam_obj
    fromtruth = est._estimate_ours(est._targets(t320), t320, starts=(matrix_to_quat(T[:3, :3])[None], T[:3, 3][None]))
    print(f"{f.index} estimate: rot err {rotation_error_deg(res.T_cam_obj, T):.1f} loss {res.loss:.4f} conf {res.confidence:.2f} | from the truth: "
          f"rot err {rotation_error_deg(fromtruth.T_cam_obj, T):.1f} loss {fromtruth.loss:.4f} conf {fromtruth.confidence:.2f}")
