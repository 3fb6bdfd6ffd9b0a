"""Train the surface segmenter of a product (``c2f_train_segmenter``; lite0 by default, or SegNet).

Synthetic frames with the training appearance (a pool refreshed every step), a progress bar,
held-out evaluation (appearance families, backgrounds and lighting never used in training) every
``--eval-every-s``, checkpoints (weights + YAML + CSV), ``--resume``, ``--budget-min``, bf16 on CPU.

Examples:
    c2f_train_segmenter --product sandwich --out runs/sandwich_segnet --budget-min 30
    c2f_train_segmenter --export runs/sandwich_segnet.pt --out c2f_pose_ros/models/weights/sandwich_segnet
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from c2f_pose_ros.models.checkpoint import load_checkpoint
from c2f_pose_ros.models.segnet import ARCHITECTURES, SegNetConfig
from c2f_pose_ros.models.segnet_training import SegTrainConfig, train_segmenter
from c2f_pose_ros.products import load_product
from c2f_pose_ros.tools.training_cli import export, prepare


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--product")
    ap.add_argument("--out", type=Path, required=True, help="checkpoint stem: OUT.pt, OUT.yaml, OUT.csv")
    ap.add_argument("--budget-min", type=float, default=10.0)
    ap.add_argument("--resume", type=Path, default=None)
    ap.add_argument("--export", type=Path, default=None, help="write CHECKPOINT's weights as fp16 to OUT and exit")
    ap.add_argument("--batch", type=int, default=SegTrainConfig.batch)
    ap.add_argument("--lr", type=float, default=SegTrainConfig.lr)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--shapes-prob", type=float, default=SegTrainConfig.shapes_prob,
                    help="chance of flat textured shapes over a training background (new runs; a resume keeps the checkpoint's)")
    ap.add_argument("--gamma-prob", type=float, default=SegTrainConfig.gamma_prob,
                    help="chance of a camera-response curve (darker or lighter shaded faces) on a training frame (new runs; a resume keeps the checkpoint's)")
    ap.add_argument("--face-shade-prob", type=float, default=SegTrainConfig.face_shade_prob,
                    help="chance the product's surfaces are shaded one by one on a training frame (new runs; a resume keeps the checkpoint's)")
    ap.add_argument("--full-view-prob", type=float, default=SegTrainConfig.full_view_prob,
                    help="share of the frames that are the first pass's full views, the rest squares around the product (each run's own, a resume's too)")
    ap.add_argument("--border-prob", type=float, default=SegTrainConfig.border_prob,
                    help="chance a frame's product is cut by the camera image's border (each run's own, a resume's too; the held-out set's 0.15)")
    ap.add_argument("--ema-decay", type=float, default=SegTrainConfig.ema_decay,
                    help="the checkpoint holds the moving average of the trained weights over ~1/(1-D) steps (0: the trained weights)")
    ap.add_argument("--eval-every-s", type=float, default=300.0)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--input-px", type=int, default=None,
                    help=f"network input side (default {SegNetConfig.input_px}; with --resume: go on at this side, the weights carry over)")
    ap.add_argument("--architecture", choices=ARCHITECTURES, default=SegNetConfig.architecture, help="network (new runs only; lite0 starts from ImageNet weights)")
    ap.add_argument("--channels", type=int, nargs="+", default=[], help="segnet: encoder channels per stage; lite0: decoder channels (new runs only; default: the architecture's)")
    args = ap.parse_args(argv)
    out = prepare(args)
    if args.export is not None:
        return export(args.export, out)
    if not args.product and args.resume is None:
        ap.error("--product is required unless --resume or --export is given")
    for flag in ("shapes_prob", "gamma_prob", "face_shade_prob", "full_view_prob", "border_prob"):
        if not 0.0 <= getattr(args, flag) <= 1.0:
            ap.error(f"--{flag.replace('_', '-')} must be in [0, 1], got {getattr(args, flag)}")
    if not 0.0 <= args.ema_decay < 1.0:
        ap.error(f"--ema-decay must be in [0, 1), got {args.ema_decay}")
    product = args.product or load_checkpoint(args.resume)[1]["segnet"]["product"]
    train = SegTrainConfig(batch=args.batch, lr=args.lr, seed=args.seed, eval_every_s=args.eval_every_s, shapes_prob=args.shapes_prob,
                           gamma_prob=args.gamma_prob, face_shade_prob=args.face_shade_prob, ema_decay=args.ema_decay,
                           full_view_prob=args.full_view_prob, border_prob=args.border_prob)
    net_cfg = None
    if args.resume is None:
        p = load_product(product)
        net_cfg = SegNetConfig(product=p.name, num_classes=p.num_classes, architecture=args.architecture,
                              input_px=args.input_px or SegNetConfig.input_px,
                              channels=tuple(args.channels))
    path = train_segmenter(product, out.with_suffix(".pt"), args.budget_min * 60, resume=args.resume, train=train, net_cfg=net_cfg,
                           progress=sys.stderr.isatty(), log=lambda m: print(m, flush=True),
                           command="c2f_train_segmenter " + " ".join(sys.argv[1:] if argv is None else argv),
                           input_px=args.input_px)
    print(f"saved {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
