"""Session 27: lunchbox decoder training step (compute, batch 16, 2 threads, 192 px top crop) with the finest level on all 16, 4 or 8 poses: python step_time.py"""
import time, torch, numpy as np, sys
from c2f_pose_ros.models.decoder_training import *
from c2f_pose_ros.products import load_product
torch.set_num_threads(2)
p = load_product("lunchbox")
cfg = decoder_config_for(p, crop_px=crop_sides(192))
data = DecoderData(p, cfg); rng = np.random.default_rng(0)
model = build_decoder(cfg); opt = torch.optim.AdamW(model.parameters(), 1e-3)
for fb in (None, 4, 8, None, 4, 8):
    ts=[]
    for i in range(5):
        q,t,R,d,tg = data.batch(16, rng); t0=time.perf_counter()
        outs = model_outputs(model,q,t,R,d, fb)
        loss = torch.stack([level_loss(o,g[:len(o)]) for o,g in zip(outs,tg)]).mean(); opt.zero_grad(); loss.backward(); opt.step()
        ts.append(time.perf_counter()-t0)
    print(fb, f"{np.median(ts):.3f} s compute (+data)")
