"""Benchmark the pose decoders (``c2f_bench_decoder``).

For every product with shipped (or given) weights, prints per level the silhouette IoU and
the mean face-class IoU of ``argmax G(q, t)`` against the rendered 320 px ground truth,
area-downsampled to the level, on held-out poses; the "loss minimum at the truth" drift
(gradient descent through G from the true pose at 320 px: median rotation and per-axis
translation drift); and forward+backward time w.r.t. (q, t) for 1 and 20 poses at every
level, for the crop and the paper architecture in the same run (the ratio is the figure).
The exact generator (no weights) is scored and timed beside them as the reference.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch
import yaml

from c2f_pose_ros.core.geometry import make_transform, matrix_to_quat, quat_to_matrix
from c2f_pose_ros.core.metrics import per_axis_errors, rotation_error_deg
from c2f_pose_ros.estimation.estimator import EQ1_IGNORE_BG_PROB, blurred_onehot, eq1_loss, learned_blur_px
from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.decoder import PoseDecoder, exact_decoder
from c2f_pose_ros.models.decoder_training import DecoderData, decoder_config_for, evaluate_decoder, load_decoder
from c2f_pose_ros.models.precision import use_bf16
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.rendering.raycast import one_hot


def fwd_bwd_ms(model: PoseDecoder, level: int, batch: int, repeats: int = 5, bf16: bool = True) -> float:
    """Median ms of G(q, t) at ``level`` plus the backward pass to (q, t)."""
    for p in model.parameters():
        p.requires_grad_(False)
    q = torch.randn(batch, 4, requires_grad=True)
    t = torch.tensor([[0.0, 0.0, 0.45]] * batch, requires_grad=True)
    times = []
    for _ in range(repeats + 1):
        t0 = time.perf_counter()
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=use_bf16(bf16)):
            out = model(q, t, level)
        torch.autograd.grad(out[:, 1:].float().sum(), (q, t))
        times.append(time.perf_counter() - t0)
    return float(np.median(times[1:]) * 1000)


# Eq. 1 with G's soft outline fully counted (EstimatorConfig.eq1_ignore_bg_prob): where G's own silhouette puts the minimum.
OUTLINE_IGNORE_BG_PROB = 0.95


def truth_drift(model: PoseDecoder, product, n: int = 12, iters: int = 30, seed: int = 4242,
                ignore_bg_prob: float = EQ1_IGNORE_BG_PROB, estimator_target: bool = False) -> dict:
    """Start at the true pose, descend Eq. 1 at 320 px with Adam; median drift (deg, mm) and the mean signed
    drift in depth (``dz_mm``, negative: too near).

    Args:
        ignore_bg_prob: Eq. 1's background rule (:attr:`~c2f_pose_ros.estimation.estimator.EstimatorConfig.eq1_ignore_bg_prob`;
            the default: the estimator's, the paper's rule).
        estimator_target: against the destination image the estimator makes of the rendered (clean) mask: blurred
            by :func:`~c2f_pose_ros.estimation.estimator.learned_blur_px` for a learned decoder, hard for the exact
            generator (which renders its 320 px level itself); False (the default): the hard one-hot labels.
    """
    data = DecoderData(product, model.cfg)
    T = data.poses(n, np.random.default_rng(seed))
    lv = len(model.cfg.levels_px) - 1
    cam = model.cfg.level_camera(lv)
    S = product.symmetry_transforms()
    rot, dx, dy, dz, signed = [], [], [], [], []
    for Ti in T:
        labels = data.renderer.render_labels(Ti, cam)
        tgt = one_hot(labels, product.num_classes)
        if estimator_target and model.cfg.architecture != "exact":
            tgt = blurred_onehot(tgt, learned_blur_px(labels))
        tgt = torch.from_numpy(tgt)
        q = torch.tensor(matrix_to_quat(Ti[:3, :3])[None], dtype=torch.float32, requires_grad=True)
        t = torch.tensor(Ti[None, :3, 3], dtype=torch.float32, requires_grad=True)
        opt = torch.optim.Adam([{"params": [q], "lr": 2e-3}, {"params": [t], "lr": 3e-4}])
        for _ in range(iters):
            loss = eq1_loss(model(q, t, lv), tgt, ignore_bg_prob).sum()
            opt.zero_grad()
            loss.backward()
            opt.step()
        T_est = make_transform(quat_to_matrix(q.detach().double()[0]).numpy(), t.detach().double()[0].numpy())
        e = per_axis_errors(T_est, Ti, S)
        rot.append(rotation_error_deg(T_est, Ti, S))
        dx.append(e["tx_mm"])
        dy.append(e["ty_mm"])
        dz.append(e["tz_mm"])
        signed.append(1000 * (T_est[2, 3] - Ti[2, 3]))
    return {"rot_deg": float(np.median(rot)), "tx_mm": float(np.median(dx)), "ty_mm": float(np.median(dy)), "tz_mm": float(np.median(dz)),
            "dz_mm": float(np.mean(signed))}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--products", nargs="*", default=list(SHIPPED))
    ap.add_argument("--weights-dir", type=Path, default=WEIGHTS_DIR, help="folder of <product>_<architecture>.pt")
    ap.add_argument("--poses", type=int, default=64, help="held-out poses for the IoU")
    ap.add_argument("--drift-poses", type=int, default=12)
    ap.add_argument("--threads", type=int, default=0)
    args = ap.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    print("## Held-out IoU (argmax G vs rendered ground truth, area-downsampled per level)\n")
    print("| product | arch | " + " | ".join(f"{s} px sil / face" for s in (20, 40, 80, 160, 320)) + " | train time |")
    print("|---|---|" + "---|" * 6)
    drift_rows = []
    for name in args.products:
        product = load_product(name)
        for arch in ("crop", "paper", "exact"):
            if arch == "exact":
                model, trained = exact_decoder(product), "none"
            else:
                path = args.weights_dir / f"{name}_{arch}.pt"
                if not path.is_file():
                    continue
                model = load_decoder(path)
                trained = f"{yaml.safe_load(open(path.with_suffix('.yaml'))).get('train_time_s', 0) / 60:.0f} min"
            scores = evaluate_decoder(model, product, n=args.poses)
            cells = " | ".join(f"{s['silhouette_iou']:.3f} / {s['face_iou']:.3f}" for s in scores)
            print(f"| {name} | {arch} | {cells} | {trained} |", flush=True)
            drift_rows.append((name, arch, "the estimator's", truth_drift(model, product, n=args.drift_poses, estimator_target=True)))
            if arch != "exact":  # hard labels: the exact generator's estimator target already is
                for rule in (EQ1_IGNORE_BG_PROB, OUTLINE_IGNORE_BG_PROB):
                    label = "hard, paper's rule" if rule == 0 else f"hard, outline (p_bg < {rule})"
                    drift_rows.append((name, arch, label, truth_drift(model, product, n=args.drift_poses, ignore_bg_prob=rule)))
    print("\n## Loss minimum at the truth (Adam from the true pose, 30 iterations at 320 px; medians, signed depth: mean)\n")
    print("Destination image: the estimator's of the rendered mask (a learned decoder's blurred by 1 px, the exact generator's hard;")
    print("Eq. 1's paper rule), and hard labels under the paper's rule (a target-background pixel counts where G's argmax is a")
    print(f"product class) and with G's whole soft outline counted (p(background) < {OUTLINE_IGNORE_BG_PROB}: where G's own silhouette puts the minimum).\n")
    print("| product | arch | target, Eq. 1 rule | rotation deg | tx mm | ty mm | tz mm | signed depth mm |")
    print("|---|---|---|---|---|---|---|---|")
    for name, arch, label, d in drift_rows:
        print(f"| {name} | {arch} | {label} | {d['rot_deg']:.2f} | {d['tx_mm']:.2f} | {d['ty_mm']:.2f} | {d['tz_mm']:.2f} | {d['dz_mm']:+.2f} |")
    print(f"\n## Forward + backward w.r.t. (q, t), {'bf16' if use_bf16(True) else 'float32 (this CPU has no bf16 instructions)'}, ms (same run, same product config)\n")
    product = load_product(args.products[0])
    print(f"\n{product.name}; the exact generator's cost grows with the visible triangles and the image area")
    print("| level px | crop 1 pose | crop 20 poses | paper 1 pose | paper 20 poses | paper / crop (20) | exact 1 pose | exact 20 poses |")
    print("|---|---|---|---|---|---|---|---|")
    crop = PoseDecoder(decoder_config_for(product, "crop")).eval()
    paper = PoseDecoder(decoder_config_for(product, "paper")).eval()
    exact = exact_decoder(product)
    for lv, px in enumerate(crop.cfg.levels_px):
        c1, c20 = fwd_bwd_ms(crop, lv, 1), fwd_bwd_ms(crop, lv, 20)
        p1, p20 = fwd_bwd_ms(paper, lv, 1), fwd_bwd_ms(paper, lv, 20)
        e1, e20 = fwd_bwd_ms(exact, lv, 1), fwd_bwd_ms(exact, lv, 20)
        print(f"| {px} | {c1:.1f} | {c20:.1f} | {p1:.1f} | {p20:.1f} | {p20 / c20:.1f}x | {e1:.1f} | {e20:.1f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
