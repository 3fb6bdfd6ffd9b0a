"""python mask_bias.py PRODUCT FRAMES SEED [WEIGHT]: per frame of case (c)'s test set (c2f_evaluate --cases segmenter
--seed SEED), the segmenter's mask against the true silhouette: area ratio, missed and extra product pixels
(shares of the true area), IoU; then the median area ratio. WEIGHT: the segmenter's background weight (1: the
network's softmax as it is; default: BACKGROUND_WEIGHT)."""
import sys

import numpy as np
import torch

from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder_training import decoder_config_for
from c2f_pose_ros.models.segnet import BACKGROUND_WEIGHT, Segmenter
from c2f_pose_ros.models.segnet_training import load_segmenter
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer

torch.set_num_threads(1)
product, n, seed = load_product(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
weight = float(sys.argv[4]) if len(sys.argv) > 4 else BACKGROUND_WEIGHT
cam = decoder_config_for(product, "crop").native_camera
seg = Segmenter(load_segmenter(f"c2f_pose_ros/models/weights/{product.name}_segnet.pt", product=product), background_weight=weight)
renderer = LabelRenderer(product)
ratios = []
for f in make_test_set(product, cam, n=n, case="segmenter", seed=seed, segmenter=seg):
    gt, m = renderer.render_labels(f.T_cam_obj, cam) > 0, f.mask > 0
    ratios.append(m.sum() / gt.sum())
    print(f"{f.index:2d} z={f.T_cam_obj[2, 3] * 1000:.0f} mm  area {ratios[-1]:.3f}  missed {(gt & ~m).sum() / gt.sum():.3f}  "
          f"extra {(m & ~gt).sum() / gt.sum():.3f}  IoU {(m & gt).sum() / (m | gt).sum():.3f}")
print(f"median area ratio {np.median(ratios):.3f} (weight {weight})")
