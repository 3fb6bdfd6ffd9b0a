"""Checkpoints: weights (``<stem>.pt``) and config (``<stem>.yaml``) side by side, loaded by one function."""

from __future__ import annotations

from pathlib import Path

import torch
import yaml

# The shipped weights: <product>_<kind>.pt + .yaml (kind: "crop" or "paper" decoders, "segnet").
WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"


def weights_path(product, kind: str, folder: str | Path | None = None) -> Path:
    """``<folder>/<name>_<kind>.pt`` of a product (its name, or a Product).

    ``folder`` empty or None: the product's own folder when it holds such a file (a product added
    with ``c2f_add_product --train-*`` keeps its weights there), else the shipped weights.
    """
    name = product if isinstance(product, str) else product.name
    if folder:
        return Path(folder) / f"{name}_{kind}.pt"
    root = getattr(product, "root", None)
    if root is not None and (Path(root) / f"{name}_{kind}.pt").is_file():
        return Path(root) / f"{name}_{kind}.pt"
    return WEIGHTS_DIR / f"{name}_{kind}.pt"


def save_checkpoint(path: str | Path, state_dict: dict, config: dict, extra: dict | None = None, half: bool = False) -> Path:
    """Write ``path`` (.pt: weights, optimiser state in ``extra``) and ``path.with_suffix('.yaml')``.

    Args:
        state_dict: model weights.
        config: the model config (plain types) and any provenance to keep beside it.
        extra: more tensors/plain data stored in the .pt (e.g. optimiser state for resume).
        half: store floating-point weights as float16 (shipped weights), restored to float32 on load.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    weights = {k: (v.half() if half and v.is_floating_point() else v).contiguous() for k, v in state_dict.items()}
    tmp = path.with_suffix(".pt.tmp")
    torch.save({"model": weights, **(extra or {})}, tmp)
    tmp.replace(path)  # atomic: a killed run never leaves a torn checkpoint
    with open(path.with_suffix(".yaml"), "w", encoding="utf-8") as f:
        yaml.safe_dump(config, f, sort_keys=False, default_flow_style=None, width=100)
    return path


def load_checkpoint(path: str | Path, device: str | torch.device = "cpu") -> tuple[dict, dict, dict]:
    """Load ``(weights float32, config, extra)`` safely (``weights_only=True``, ``map_location``).

    Raises:
        FileNotFoundError: the .pt or its .yaml is missing.
    """
    path = Path(path)
    cfg_path = path.with_suffix(".yaml")
    if not path.is_file() or not cfg_path.is_file():
        raise FileNotFoundError(f"checkpoint {path} needs both {path.name} and {cfg_path.name}")
    blob = torch.load(path, map_location=device, weights_only=True)
    with open(cfg_path, encoding="utf-8") as f:
        config = yaml.safe_load(f)
    weights = {k: (v.float() if v.is_floating_point() else v) for k, v in blob.pop("model").items()}
    return weights, config, blob


def export_weights(checkpoint: str | Path, out: str | Path) -> Path:
    """Write a training checkpoint's weights as float16 (no optimiser state) to ``out`` (.pt + .yaml): the shipped form."""
    weights, config, _ = load_checkpoint(checkpoint)
    return save_checkpoint(Path(out).with_suffix(".pt"), weights, config, half=True)
