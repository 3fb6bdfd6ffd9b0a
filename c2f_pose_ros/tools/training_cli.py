"""What the training CLIs share: interrupt handling, threads, the checkpoint stem, and --export."""

from __future__ import annotations

import signal
from pathlib import Path

import torch

from c2f_pose_ros.models.checkpoint import export_weights


def prepare(args) -> Path:
    """Make SIGTERM save like Ctrl-C, apply ``--threads``, and return the checkpoint stem of ``--out``."""
    signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    if getattr(args, "threads", 0):
        torch.set_num_threads(args.threads)
    return args.out.with_suffix("") if args.out.suffix == ".pt" else args.out


def export(checkpoint: Path, out: Path) -> int:
    """``--export``: write the fp16 weights (the shipped form) and say where."""
    export_weights(checkpoint, out)
    print(f"exported {checkpoint} -> {out.with_suffix('.pt')} (fp16) + {out.with_suffix('.yaml')}")
    return 0
