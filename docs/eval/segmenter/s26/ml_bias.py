"""python ml_bias.py PRODUCT VIEWS THREADS: per-class logit biases fitted by maximum likelihood (LBFGS on the
cross-entropy) to the shipped network on VIEWS second-pass views of the training appearance (seed 11), then the
held-out surface IoU (48 frames, seed 2024) with the background weight 3, with those biases, and with their
background entry alone."""
import sys

import numpy as np
import torch
import torch.nn.functional as F

from c2f_pose_ros.models.segnet import Segmenter, normalize
from c2f_pose_ros.models.segnet_training import (
    default_camera,
    load_segmenter,
    render_frames,
    silhouette_iou,
    surface_iou,
    synthesizer,
    training_view,
)
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.rgb import RGBConfig

product, n = load_product(sys.argv[1]), int(sys.argv[2])
torch.set_num_threads(int(sys.argv[3]))
C = product.num_classes
net = load_segmenter(f"c2f_pose_ros/models/weights/{product.name}_segnet.pt", product=product)
synth = synthesizer(product, RGBConfig.training(look_prob=1.0))
rng = np.random.default_rng(11)
views = [training_view(synth, default_camera(), net.cfg.input_px, rng, full_view_prob=0.0) for _ in range(n)]
x = normalize(np.stack([v.rgb for v in views]))
with torch.inference_mode():
    z = torch.cat([net(x[i : i + 16]).float() for i in range(0, n, 16)])
z = z.permute(0, 2, 3, 1).reshape(-1, C).clone()
y = torch.from_numpy(np.stack([v.labels for v in views]).astype(np.int64)).reshape(-1)
b = torch.zeros(C, requires_grad=True)
opt = torch.optim.LBFGS([b], max_iter=200)


def closure():
    opt.zero_grad()
    loss = F.cross_entropy(z + b, y)
    loss.backward()
    return loss


opt.step(closure)
b = (b - b[1:].mean()).detach().numpy()
print(product.name, "ML biases (relative to the surface classes' mean):", np.round(b, 3), "bg:", round(float(b[0]), 3),
      "log 3 =", round(float(np.log(3)), 3))


class Biased(Segmenter):
    """The network's probabilities with per-class log biases added."""

    def __init__(self, net, bias: np.ndarray) -> None:
        super().__init__(net, background_weight=1.0)
        self.bias = bias

    def input_probs(self, rgb_square):
        q = np.log(np.maximum(super().input_probs(rgb_square), 1e-12)) + self.bias
        q = np.exp(q - q.max(-1, keepdims=True))
        return (q / q.sum(-1, keepdims=True)).astype(np.float32)


rgb, gt = render_frames(product, default_camera(), 48, np.random.default_rng(2024), RGBConfig.heldout(look_prob=1.0))
for name, seg in (("weight 3", Segmenter(net)), ("ML bias", Biased(net, b)), ("ML bg only", Biased(net, np.r_[b[0], np.zeros(C - 1)]))):
    pred = np.stack([seg.segment(im) for im in rgb])
    ratio = np.median([(a > 0).sum() / max((g > 0).sum(), 1) for a, g in zip(pred, gt)])
    print(f"  {name}: held-out surface {surface_iou(pred, gt, C):.3f} sil {silhouette_iou(pred, gt):.3f} area {ratio:.3f}", flush=True)
