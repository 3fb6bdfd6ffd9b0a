"""Session 28: the crop decoder's blocks as nearest-upsample + 3x3 conv (before) against the equal stride-2
transposed convolution (CropDecoder._up_conv, after), in one run: the largest logit difference of the shipped
decoders, a lunchbox training step (batch 16, 192 px top crop) and inference passes. python up_conv.py [threads]"""

import sys
import time

import numpy as np
import torch
import torch.nn.functional as F

from c2f_pose_ros.models import decoder as dec
from c2f_pose_ros.models.decoder_training import DecoderData, build_decoder, crop_sides, decoder_config_for, level_loss, load_generator
from c2f_pose_ros.products import load_product

NEW = dec.CropDecoder.forward


def old_forward(self, R_allo, distance_m, max_level=None, finest_batch=None):
    """The session 27 forward: upsample, then the 3x3 convolution of the first layer (distance as a map)."""
    x = self.encode(R_allo, distance_m)
    d = x[:, 9:10]
    h = self.fc(x).view(-1, self.cfg.channels[0], self.seed_px, self.seed_px)
    outs, last = [], len(self.blocks) - 1 if max_level is None else max_level
    for i, (block, head) in enumerate(zip(self.blocks, self.heads)):
        if i == last and finest_batch is not None:
            h, d = h[:finest_batch], d[:finest_batch]
        h = F.interpolate(h, scale_factor=2, mode="nearest")
        conv = block[0]
        w = conv.weight
        m = F.conv2d(torch.ones(1, 1, *h.shape[-2:], dtype=h.dtype), w[:, -1:], padding=1)
        h = block[1:](F.conv2d(h, w[:, :-1], conv.bias, padding=1) + d[:, :, None, None] * m)
        outs.append(head(h))
        if i == last:
            break
    return outs


def use(fn):
    dec.CropDecoder.forward = fn


def median_s(f, n):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def main():
    torch.set_num_threads(int(sys.argv[1]) if len(sys.argv) > 1 else 2)
    rng = np.random.default_rng(0)
    for name in ("sandwich", "riceball", "cupsoup", "lunchbox"):
        G = load_generator(name, "learned")
        R = torch.as_tensor(np.linalg.qr(rng.normal(size=(8, 3, 3)))[0], dtype=torch.float32)
        R = R * torch.sign(torch.det(R))[:, None, None]  # proper rotations
        dist = torch.full((8,), 0.47)
        with torch.no_grad():
            use(old_forward)
            a = G.net(R, dist)
            use(NEW)
            b = G.net(R, dist)
        print(f"{name}: largest logit difference per level " + " / ".join(f"{(x - y).abs().max().item():.1e}" for x, y in zip(a, b))
              + " (logits span " + f"{a[-1].abs().max().item():.0f})", flush=True)

    p = load_product("lunchbox")
    cfg = decoder_config_for(p, crop_px=crop_sides(192))
    data = DecoderData(p, cfg)
    batches = [data.batch(16, rng) for _ in range(3)]
    model = build_decoder(cfg)
    opt = torch.optim.AdamW(model.parameters(), 1e-3)
    it = iter(range(10**9))


    def step():
        q, t, R_allo, dist, tg = batches[next(it) % 3]
        outs = model.net(R_allo, dist)
        loss = torch.stack([level_loss(o, g) for o, g in zip(outs, tg)]).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()


    G = load_generator("lunchbox", "learned")
    R60 = torch.cat([batches[0][2]] * 4)[:60]
    for rnd in range(2):
        for label, fn in (("before", old_forward), ("after", NEW)):
            use(fn)
            step()
            s = median_s(step, 5)
            with torch.no_grad():
                lin = median_s(lambda: G.net(R60, torch.full((60,), 0.47), max_level=3), 7)
                fin = median_s(lambda: G.net(R60[:20], torch.full((20,), 0.47), max_level=4), 7)
            print(f"round {rnd} {label}: training step {s * 1e3:.0f} ms; inference 60 poses to the 96 px crop {lin * 1e3:.1f} ms, "
                  f"20 poses to the 192 px crop {fin * 1e3:.1f} ms", flush=True)


if __name__ == "__main__":
    main()
