"""The time-budgeted training loop shared by the decoder and the segmenter.

One place for what every training CLI needs: a wall-clock budget, a cosine (or constant)
learning rate over that budget, a CSV log, periodic held-out evaluation, periodic
checkpoints, a progress bar, and a clean save on Ctrl-C / SIGTERM so a run can always be
resumed.
"""

from __future__ import annotations

import copy
import csv
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import torch


@dataclass(frozen=True)
class LoopConfig:
    """Schedule and cadence of a training run (saved in the checkpoint's YAML with the model's settings)."""

    lr: float = 1e-3
    lr_final: float = 5e-5
    lr_schedule: str = "cosine"  # "cosine": decay to lr_final over the run's budget; "constant"
    eval_every_s: float = 300.0
    checkpoint_every_s: float = 120.0

    def __post_init__(self) -> None:
        if self.lr_schedule not in ("cosine", "constant"):
            raise ValueError(f"lr_schedule must be 'cosine' or 'constant', got {self.lr_schedule!r}")

    def lr_at(self, frac: float) -> float:
        """Learning rate at ``frac`` (0..1) of the run."""
        if self.lr_schedule == "constant":
            return self.lr
        return self.lr_final + (self.lr - self.lr_final) * 0.5 * (1.0 + math.cos(math.pi * min(max(frac, 0.0), 1.0)))


@dataclass
class RunState:
    """What carries over between resumed runs."""

    step: int = 0
    elapsed_s: float = 0.0
    history: list = field(default_factory=list)
    commands: list = field(default_factory=list)

    @classmethod
    def from_config(cls, config: dict) -> RunState:
        return cls(int(config.get("step", 0)), float(config.get("train_time_s", 0.0)), list(config.get("history", [])), list(config.get("commands", [])))

    def to_config(self) -> dict:
        return {"step": self.step, "train_time_s": round(self.elapsed_s, 1), "commands": self.commands, "history": self.history}


RESUMED_SETTINGS = ("eval_every_s", "checkpoint_every_s", "lr", "lr_final", "lr_schedule", "workers", "finest_batch", "grow_at", "ema_decay",
                    "full_view_prob", "border_prob")


class WeightAverage:
    """An exponential moving average of a module's weights and buffers: the weights a run evaluates and ships.

    After every optimiser step ``avg <- decay * avg + (1 - decay) * w`` for each floating-point entry of the
    state dict (BatchNorm's running statistics too); integer buffers are copied. Over ``1 / (1 - decay)``
    steps it averages the last weights of a noisy run, as a mean of checkpoints of one run does
    (the segmenter, session 32: ``docs/eval/segmenter/s32/``).
    """

    def __init__(self, module: torch.nn.Module, decay: float, state: dict | None = None) -> None:
        """``state``: a saved average to continue (default: start from the module's weights)."""
        if not 0.0 < decay < 1.0:
            raise ValueError(f"the average's decay must be in (0, 1), got {decay}")
        self.decay = float(decay)
        start = module.state_dict() if state is None else state
        self.state = {k: v.detach().clone().float() if v.is_floating_point() else v.detach().clone() for k, v in start.items()}

    @torch.no_grad()
    def update(self, module: torch.nn.Module) -> None:
        for k, v in module.state_dict().items():
            if v.is_floating_point():
                self.state[k].lerp_(v.detach().float(), 1.0 - self.decay)
            else:
                self.state[k].copy_(v)

    def module(self, like: torch.nn.Module) -> torch.nn.Module:
        """A copy of ``like`` (eval mode) holding the averaged weights."""
        avg = copy.deepcopy(like)
        avg.load_state_dict(self.state)
        return avg.eval()


def resumed_config(saved: dict, current):
    """The training config of a resumed run: the saved run's hyper-parameters, this run's schedule and cadence.

    Args:
        saved: the checkpoint YAML's ``train`` mapping.
        current: this run's config dataclass (its ``RESUMED_SETTINGS`` fields win).
    """
    import dataclasses

    base = type(current)(**{k: v for k, v in saved.items() if k in {f.name for f in dataclasses.fields(current)}})
    return dataclasses.replace(base, **{k: getattr(current, k) for k in RESUMED_SETTINGS if hasattr(current, k)})


def run_budgeted(
    step_fn: Callable[[], list[float]],
    *,
    budget_s: float,
    state: RunState,
    loop: LoopConfig,
    optimizer,
    eval_fn: Callable[[], tuple[object, str]],
    save_fn: Callable[[], None],
    csv_path: Path,
    csv_header: list[str],
    append_csv: bool,
    log: Callable[[str], None] = print,
    progress_desc: str | None = None,
) -> None:
    """Call ``step_fn`` until ``budget_s`` seconds have passed, then save.

    Args:
        step_fn: one optimisation step; returns ``[total_loss, *parts]`` (floats).
        eval_fn: held-out evaluation; returns ``(scores for the history, one log line)``.
        save_fn: writes the checkpoint (reads ``state``).
        csv_header: names of ``step_fn``'s values, written after ``step, elapsed_s``.
        append_csv: continue an existing CSV (a resumed run).
        progress_desc: show a tqdm bar with this label (None: no bar).

    Raises:
        FloatingPointError: the loss became NaN/inf (the last checkpoint is kept).
    """
    csv_path = Path(csv_path)
    new = not (append_csv and csv_path.exists())
    with open(csv_path, "w" if new else "a", newline="") as f:
        writer = csv.writer(f)
        if new:
            writer.writerow(["step", "elapsed_s", *csv_header, "lr"])
        bar = None
        if progress_desc is not None:
            from tqdm import tqdm

            bar = tqdm(total=int(budget_s), unit="s", desc=progress_desc, leave=False)
        t_start = time.monotonic()
        last_ckpt = last_eval = t_start
        try:
            while (now := time.monotonic()) - t_start < budget_s:
                lr = loop.lr_at((now - t_start) / budget_s)
                for g in optimizer.param_groups:
                    g["lr"] = lr
                values = step_fn()
                state.step += 1
                state.elapsed_s += time.monotonic() - now
                if not math.isfinite(values[0]):
                    raise FloatingPointError(f"loss became {values[0]} at step {state.step}")
                if state.step % 10 == 0:
                    writer.writerow([state.step, round(state.elapsed_s, 1), *[round(v, 5) for v in values], f"{lr:.2e}"])
                    f.flush()
                if bar is not None:
                    bar.update(int(time.monotonic() - t_start) - bar.n)
                    bar.set_postfix(step=state.step, loss=f"{values[0]:.4f}")
                if time.monotonic() - last_eval >= loop.eval_every_s:
                    scores, line = eval_fn()
                    state.history.append({"step": state.step, "train_time_s": round(state.elapsed_s, 1), "eval": scores})
                    log(f"step {state.step} ({state.elapsed_s:.0f} s): {line}")
                    last_eval = time.monotonic()
                if time.monotonic() - last_ckpt >= loop.checkpoint_every_s:
                    save_fn()
                    last_ckpt = time.monotonic()
            # A closing evaluation, so the history always ends with the final weights' scores.
            scores, line = eval_fn()
            state.history.append({"step": state.step, "train_time_s": round(state.elapsed_s, 1), "eval": scores})
            log(f"final, step {state.step} ({state.elapsed_s:.0f} s): {line}")
        except KeyboardInterrupt:
            log(f"interrupted at step {state.step}: saving")
        finally:
            if bar is not None:
                bar.close()
    save_fn()
