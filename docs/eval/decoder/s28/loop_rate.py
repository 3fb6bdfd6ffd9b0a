"""Session 28: lunchbox training steps per second of the real loop (rendering included) for batch / finest batch /
rendering workers, 192 px top crop, 2 threads: python loop_rate.py"""
import time

import torch

from c2f_pose_ros.models.decoder_training import batch_iterator, build_decoder, crop_sides, decoder_config_for, level_loss, model_outputs
from c2f_pose_ros.products import load_product

torch.set_num_threads(2)
cfg = decoder_config_for(load_product("lunchbox"), crop_px=crop_sides(192))
for batch, finest, workers in ((16, 0, 0), (16, 0, 1), (16, 8, 0), (16, 8, 1), (8, 0, 0), (8, 0, 1)):
    model = build_decoder(cfg)
    opt = torch.optim.AdamW(model.parameters(), 1e-3)
    it = batch_iterator("lunchbox", cfg, batch, 0, 0, workers)
    n, t0 = 0, None
    while True:
        q, t, R, d, tg = next(it)
        outs = model_outputs(model, q, t, R, d, finest or None)
        loss = torch.stack([level_loss(o, g[: len(o)]) for o, g in zip(outs, tg)]).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        n += 1
        if n == 3:
            t0 = time.monotonic()
        if t0 and time.monotonic() - t0 > 40:
            break
    print(f"batch {batch}, finest {finest or batch}, workers {workers}: {(time.monotonic() - t0) / (n - 3):.3f} s per step", flush=True)
    del it
