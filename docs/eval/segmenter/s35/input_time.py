"""Session 35: the lite0 segmenter's time per input at 96 against 128 px, alternated in one process (batch 1 and
the three-view batch of 3, 2 threads, float32 as Segmenter runs it). Weights do not change the time.

    PYTHONPATH=. python docs/eval/segmenter/s35/input_time.py
"""
import time

import torch

from c2f_pose_ros.models.segnet import SegNetConfig, build_segnet

torch.set_num_threads(2)
nets = {px: build_segnet(SegNetConfig(product="sandwich", num_classes=7, input_px=px)).eval() for px in (96, 128)}
for batch in (1, 3):
    times = {px: [] for px in nets}
    with torch.inference_mode():
        for _ in range(20):
            for px, net in nets.items():
                net(torch.zeros(batch, 3, px, px).contiguous(memory_format=torch.channels_last))
        for _ in range(200):
            for px, net in nets.items():
                x = torch.rand(batch, 3, px, px).contiguous(memory_format=torch.channels_last)
                t = time.perf_counter()
                net(x)
                times[px].append(time.perf_counter() - t)
    med = {px: sorted(v)[len(v) // 2] * 1000 for px, v in times.items()}
    print(f"batch {batch}: 96 px {med[96]:.1f} ms, 128 px {med[128]:.1f} ms (median of 200), ratio {med[128] / med[96]:.2f}", flush=True)
