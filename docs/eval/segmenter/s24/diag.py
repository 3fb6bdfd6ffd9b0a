"""python diag.py PRODUCT [N [SEGNET.pt]] (repo root, PYTHONPATH=.): per frame of case (c)'s test set (seed 2024), the
segmenter mask's silhouette IoU, its area against the truth's, components and probabilities; saves diag_PRODUCT.npz."""
import sys
import cv2
import numpy as np
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.models.checkpoint import weights_path
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.models.segnet import Segmenter, SegmenterInput, product_box
from c2f_pose_ros.models.segnet_training import load_segmenter, synthesizer
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer
from c2f_pose_ros.rendering.rgb import RGBConfig

name = sys.argv[1]; n = int(sys.argv[2]) if len(sys.argv) > 2 else 51
seg_path = sys.argv[3] if len(sys.argv) > 3 else None
product = load_product(name)
G = load_generator(name, "learned", None)
camera = G.cfg.native_camera
seg = Segmenter(load_segmenter(seg_path or weights_path(name, "segnet"), product=product))
seed = 2024
rng = np.random.default_rng(seed)
area = PickingArea()
n_rest = n // 2 if product.resting_classes else 0
T = np.concatenate([area.sample_resting(n_rest, rng, product.resting_normals), area.sample_free(n - n_rest, rng)])
r = LabelRenderer(product)
crng = np.random.default_rng(seed + 1)
synth = synthesizer(product, RGBConfig.heldout(look_prob=1.0))
out = {}
for i, Ti in enumerate(T):
    rgb = synth.render(Ti, camera, crng).rgb
    gt = r.render_labels(Ti, camera)
    h, w = rgb.shape[:2]
    inp = SegmenterInput.centred(w, h, seg.cfg.input_px)
    l1 = inp.uncrop_labels(seg.segment_input(inp.crop(rgb)), w, h)
    roi = product_box(l1 > 0)
    if roi is None:
        print(i, "no roi"); continue
    inp2 = SegmenterInput.around_roi(roi, seg.cfg.input_px, margin=seg.cfg.roi_margin)
    probs_in = seg.input_probs(inp2.crop(rgb))
    region, probs = inp2.uncrop_probs(probs_in, w, h)
    lab = np.zeros((h, w), np.uint8); lab[region] = probs.argmax(-1)
    P = np.zeros((h, w, probs.shape[-1]), np.float32); P[..., 0] = 1; P[region] = probs
    fg, gfg = lab > 0, gt > 0
    iou = (fg & gfg).sum() / max((fg | gfg).sum(), 1)
    ncc, cc, stats, _ = cv2.connectedComponentsWithStats(fg.astype(np.uint8), connectivity=8)
    areas = sorted(stats[1:, cv2.CC_STAT_AREA], reverse=True)
    big = areas[0] / max(fg.sum(), 1) if areas else 0
    maxp = P.max(-1)
    pfg = 1 - P[..., 0]
    print(f"{i:2d} iou {iou:.3f} area {fg.sum()/max(gfg.sum(),1):.2f} ncc {ncc-1:2d} big {big:.2f} "
          f"maxp_fg {maxp[fg].mean():.3f} pfg_mean {pfg[fg].mean():.3f} lowconf {(maxp[fg]<0.6).mean():.3f} fgsum {pfg.sum()/max(fg.sum(),1):.2f}")
    out[f"rgb{i}"] = rgb; out[f"gt{i}"] = gt; out[f"lab{i}"] = lab; out[f"p{i}"] = (P * 255).astype(np.uint8)
np.savez_compressed(f"diag_{name}.npz", **out)  # frames, truth, labels, probabilities (for dark.py)
