"""Train the SegNet surface segmenter of a product (``c2f_train_segmenter``).

Synthetic frames with the training appearance (a pool refreshed every step), a progress bar,
held-out evaluation (appearance families, backgrounds and lighting never used in training) every
``--eval-every-s``, checkpoints (weights + YAML + CSV), ``--resume``, ``--budget-min``, bf16 on CPU.

Examples:
    c2f_train_segmenter --product sandwich --out runs/sandwich_segnet --budget-min 30
    c2f_train_segmenter --export runs/sandwich_segnet.pt --out c2f_pose_ros/models/weights/sandwich_segnet
"""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

import torch

from c2f_pose_ros.models.checkpoint import load_checkpoint, save_checkpoint
from c2f_pose_ros.models.segnet_training import SegTrainConfig, train_segmenter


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
    ap.add_argument("--eval-every-s", type=float, default=300.0)
    ap.add_argument("--threads", type=int, default=0)
    args = ap.parse_args(argv)
    signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    if args.threads:
        torch.set_num_threads(args.threads)
    out = args.out.with_suffix("") if args.out.suffix == ".pt" else args.out
    if args.export is not None:
        weights, config, _ = load_checkpoint(args.export)
        save_checkpoint(out.with_suffix(".pt"), weights, config, half=True)
        print(f"exported {args.export} -> {out.with_suffix('.pt')} (fp16)")
        return 0
    if not args.product and args.resume is None:
        ap.error("--product is required unless --resume or --export is given")
    product = args.product or load_checkpoint(args.resume)[1]["segnet"]["product"]
    train = SegTrainConfig(batch=args.batch, lr=args.lr, seed=args.seed, eval_every_s=args.eval_every_s)
    path = train_segmenter(product, out.with_suffix(".pt"), args.budget_min * 60, resume=args.resume, train=train,
                           progress=sys.stderr.isatty(), log=lambda m: print(m, flush=True),
                           command="c2f_train_segmenter " + " ".join(sys.argv[1:] if argv is None else argv))
    print(f"saved {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
