"""Session 29: a progressively grown lunchbox run's coarse-phase step (levels 0..2, 192 px top crop, batch 8, one
rendering worker, 2 threads), the whole loop with rendering: targets rendered at the finest crop (192 px, before)
or the next finer level's (96 px, ``batch_iterator(..., max_level)``), AdamW unfused or fused; two rounds,
interleaved. Also the optimizer's update alone. python coarse_step.py > coarse_step.txt"""
import time

import numpy as np
import torch

from c2f_pose_ros.models.decoder_training import batch_iterator, build_decoder, crop_sides, decoder_config_for, level_loss, model_outputs
from c2f_pose_ros.products import load_product

torch.set_num_threads(2)
cfg = decoder_config_for(load_product("lunchbox"), crop_px=crop_sides(192))
for rnd in (1, 2):
    for render_level, fused in ((None, False), (2, False), (None, True), (2, True)):
        model = build_decoder(cfg)
        opt = torch.optim.AdamW(model.parameters(), 1e-3, fused=fused)
        it = batch_iterator("lunchbox", cfg, 8, 0, 0, 1, render_level)
        n, t0, upd = 0, None, []
        while True:
            q, t, R, d, tg = next(it)
            outs = model_outputs(model, q, t, R, d, None, 2)
            loss = torch.stack([level_loss(o, g[: len(o)]) for o, g in zip(outs, tg)]).mean()
            opt.zero_grad()
            loss.backward()
            t1 = time.perf_counter()
            opt.step()
            upd.append(time.perf_counter() - t1)
            n += 1
            if n == 5:
                t0 = time.monotonic()
            if t0 and time.monotonic() - t0 > 25:
                break
        render = cfg.crop_px[-1] if render_level is None else cfg.crop_px[render_level + 1]
        print(f"round {rnd}, targets rendered at {render} px, AdamW {'fused' if fused else 'unfused'}: "
              f"{(time.monotonic() - t0) / (n - 5):.3f} s per step, update {1e3 * np.median(upd[5:]):.1f} ms", flush=True)
        del it
