"""Time one training step of the joint network (sandwich + rice ball, 12 channels) against a per-product one (7),
alternating in one process at one thread, on the same batches (session 34; `joint.py` ran 24% fewer steps).

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s34/joint_step_time.py
"""

import time

import numpy as np
import torch

from c2f_pose_ros.models.segnet import SegNetConfig, build_segnet, normalize
from c2f_pose_ros.models.segnet_training import SegTrainConfig, default_camera, seg_loss, synthesizer, training_view
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.rgb import RGBConfig

torch.set_num_threads(1)
cfg = SegTrainConfig()
rng = np.random.default_rng(0)
cam = default_camera()
product = load_product("sandwich")
synth = synthesizer(product, RGBConfig.training())
views = [training_view(synth, cam, 96, rng, cfg.full_view_prob) for _ in range(32)]
nets = {"per product (7)": (build_segnet(SegNetConfig("sandwich", 7)), list(range(7))),
        "joint (12)": (build_segnet(SegNetConfig("sandwich+riceball", 12)), list(range(7)))}
opts = {k: torch.optim.AdamW(n.parameters(), lr=1e-3) for k, (n, _) in nets.items()}
times = {k: [] for k in nets}
for _ in range(60):
    idx = rng.choice(len(views), cfg.batch, replace=False)
    x = normalize(np.stack([views[j].rgb for j in idx])).contiguous(memory_format=torch.channels_last)
    y = torch.from_numpy(np.stack([views[j].labels for j in idx]).astype(np.int64))
    for k, (net, ch) in nets.items():
        t0 = time.perf_counter()
        net.train()
        loss = seg_loss(net(x)[:, ch], y, cfg.dice_weight, cfg.fg_weight)
        opts[k].zero_grad(set_to_none=True)
        loss.backward()
        opts[k].step()
        times[k].append(time.perf_counter() - t0)
t0 = time.perf_counter()
for _ in range(20):
    training_view(synth, cam, 96, rng, cfg.full_view_prob)
render_ms = (time.perf_counter() - t0) / 20 * 1000
for k, v in times.items():
    print(f"{k:<16} median step {np.median(v[10:]) * 1000:.0f} ms (50 steps of {cfg.batch} at 96 px, after 10 warm-up)")
print(f"one training view rendered: {render_ms:.0f} ms ({cfg.refresh_per_step} per step)")
