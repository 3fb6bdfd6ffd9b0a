"""Train the pose decoder G(q, t) of a product (``c2f_train_decoder``).

Renders training targets on the fly, shows a progress bar, evaluates on held-out poses
every ``--eval-every-s``, checkpoints every ``--checkpoint-every-s`` (weights + YAML config
side by side, plus a CSV log), stops at ``--budget-min`` and resumes with ``--resume``.
``--export`` writes the fp16 weights that ship in the package.

Examples:
    c2f_train_decoder --product sandwich --out runs/sandwich_crop --budget-min 30
    c2f_train_decoder --product sandwich --out runs/sandwich_crop --resume runs/sandwich_crop.pt --budget-min 30
    c2f_train_decoder --export runs/sandwich_crop.pt --out c2f_pose_ros/models/weights/sandwich_crop
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import torch

from c2f_pose_ros.models.checkpoint import load_checkpoint
from c2f_pose_ros.models.decoder import LEVELS_PX
from c2f_pose_ros.models.decoder_training import TrainConfig, check_grow_at, crop_sides, train_decoder
from c2f_pose_ros.tools.training_cli import export, prepare


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--product", help="product name or folder")
    ap.add_argument("--out", type=Path, required=True, help="checkpoint stem: writes OUT.pt, OUT.yaml, OUT.csv")
    ap.add_argument("--architecture", choices=("crop", "paper"), default="crop")
    ap.add_argument("--budget-min", type=float, default=10.0, help="training time of this run, minutes")
    ap.add_argument("--resume", type=Path, default=None, help="checkpoint (.pt) to continue from")
    ap.add_argument("--export", type=Path, default=None, help="write CHECKPOINT's weights as fp16 to OUT and exit")
    ap.add_argument("--crop-top-px", type=int, default=None,
                    help="finest crop side of a new crop decoder, a multiple of 32 (default: from the product's size)")
    ap.add_argument("--no-half-turn", action="store_true",
                    help="a new crop decoder sees the flattened rotation even where the product has a half-turn symmetry")
    ap.add_argument("--batch", type=int, default=TrainConfig.batch)
    ap.add_argument("--finest-batch", type=int, default=0,
                    help="crop decoder: poses of each batch its finest crop level trains on (0: all; it costs most)")
    ap.add_argument("--grow-at", type=float, nargs="+", default=(), metavar="FRAC",
                    help="progressive growing: this run starts with the coarser levels and adds the next finer one at each "
                         "of these fractions of its budget (e.g. 0.3 0.55: up to the 48 px crop, then 96, then all)")
    ap.add_argument("--class-balance", type=float, default=0.0, metavar="P",
                    help="weight each face class's loss by (median frequency / its frequency) ** P (SegNet's balancing; "
                         "0: off, 1: full); for thin faces. A new run only: a resumed run keeps its weights")
    ap.add_argument("--lr", type=float, default=None, help="default 1e-3 (adamw) or 1e-4 (sgd, the paper)")
    ap.add_argument("--optimizer", choices=("adamw", "sgd"), default="adamw")
    ap.add_argument("--lr-schedule", choices=("cosine", "constant"), default="cosine", help="cosine: decay to --lr-final over this run")
    ap.add_argument("--lr-final", type=float, default=5e-5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-bf16", action="store_true", help="train in float32")
    ap.add_argument("--eval-every-s", type=float, default=300.0)
    ap.add_argument("--checkpoint-every-s", type=float, default=120.0)
    ap.add_argument("--threads", type=int, default=0, help="torch CPU threads (0: all cores)")
    ap.add_argument("--workers", type=int, default=0, help="processes rendering batches (0: none; e.g. 12 on a 16-core GPU machine)")
    ap.add_argument("--device", default="cuda" if torch.cuda.is_available() else "cpu")
    args = ap.parse_args(argv)
    out = prepare(args)
    if args.export is not None:
        return export(args.export, out)
    if not args.product and args.resume is None:
        ap.error("--product is required unless --resume or --export is given")
    if args.crop_top_px is not None and args.resume is not None:
        ap.error("--crop-top-px sets up a new decoder; a resumed run keeps its checkpoint's crops")
    if args.no_half_turn and args.resume is not None:
        ap.error("--no-half-turn sets up a new decoder; a resumed run keeps its checkpoint's input")
    if args.crop_top_px is not None:
        try:
            crop_sides(args.crop_top_px)
        except ValueError as e:
            ap.error(f"--crop-top-px: {e}")
    if args.class_balance < 0:
        ap.error(f"--class-balance must be >= 0, got {args.class_balance}")
    if args.class_balance and args.resume is not None:
        ap.error("--class-balance sets up a new run's loss; a resumed run keeps its checkpoint's class weights")
    if not 0 <= args.finest_batch <= args.batch:
        ap.error(f"--finest-batch must be between 0 and --batch ({args.batch}), got {args.finest_batch}")
    try:
        check_grow_at(args.grow_at, len(LEVELS_PX))
    except ValueError as e:
        ap.error(f"--grow-at: {e}")
    lr = args.lr if args.lr is not None else (1e-4 if args.optimizer == "sgd" else 1e-3)
    train = TrainConfig(batch=args.batch, lr=lr, optimizer=args.optimizer, seed=args.seed, bf16=not args.no_bf16,
                        lr_schedule=args.lr_schedule, lr_final=args.lr_final, workers=args.workers, finest_batch=args.finest_batch,
                        grow_at=tuple(args.grow_at), class_balance=args.class_balance,
                        eval_every_s=args.eval_every_s, checkpoint_every_s=args.checkpoint_every_s)
    product = args.product
    if product is None:
        product = load_checkpoint(args.resume)[1]["decoder"]["product"]
    path = train_decoder(product, out.with_suffix(".pt"), args.architecture, budget_s=args.budget_min * 60, resume=args.resume,
                         train=train, progress=sys.stderr.isatty(), device=args.device,
                         command="c2f_train_decoder " + " ".join(sys.argv[1:] if argv is None else argv),
                         log=lambda m: print(m, flush=True), crop_top_px=args.crop_top_px,
                         half_turn=not args.no_half_turn)
    print(f"saved {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
