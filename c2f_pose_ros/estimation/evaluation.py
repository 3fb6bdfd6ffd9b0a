"""Test sets like the paper's and the scores of the paper's Tables III/IV plus BOP's.

A test set is ``n`` frames of one product (51 like the paper), half resting on a stable
face and half free, in the picking area, each with a destination mask in the native camera:

* case ``"gt"``: the rendered ground-truth labels;
* case ``"corrupted"``: those labels damaged the way a segmenter errs: boundary noise,
  missing chunks and wrong-class blobs (:func:`corrupt_labels`);
* case ``"segmenter"``: the labels a trained segmenter gives on an RGB frame of the pose: the
  product in its own design, with backgrounds, lights and distractor textures its training
  never saw.
"""

from __future__ import annotations

import csv
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.metrics import score_pose
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.products import Product
from c2f_pose_ros.rendering.raycast import LabelRenderer

AXES = ("rx_deg", "ry_deg", "rz_deg", "tx_mm", "ty_mm", "tz_mm")

# The paper's Table III ("ours" rows): mean errors per axis, deg and mm.
PAPER_TABLE3 = {
    "sandwich": (25.07, 13.74, 17.35, 3.44, 2.99, 12.70),
    "riceball": (54.01, 33.28, 62.67, 2.49, 2.78, 5.93),
    "cupsoup": (25.75, 73.62, 20.88, 2.31, 3.14, 9.27),
    "lunchbox": (53.15, 46.70, 80.42, 6.48, 6.11, 21.64),
}


@dataclass(frozen=True)
class TestFrame:
    """One test frame: ground truth pose, destination mask and, for the ICP baseline, depth (native camera)."""

    index: int
    T_cam_obj: np.ndarray
    mask: np.ndarray
    resting: bool
    depth_m: np.ndarray | None = None


def corrupt_labels(labels: np.ndarray, num_classes: int, rng: np.random.Generator, strength: float = 1.0) -> np.ndarray:
    """Damage a label image like a segmenter does.

    * boundary noise: each class region is eroded or dilated by 1-3 px at random places;
    * missing chunks: 1-3 ellipses inside the object (5-15 % of its size) become background;
    * wrong-class blobs: 1-2 ellipses inside the object take another surface class.

    Args:
        labels: (H, W) class ids.
        strength: scales the chunk and blob sizes (1.0: the evaluation's default).
    """
    out = labels.copy()
    fg = labels > 0
    if not fg.any():
        return out
    v, u = np.nonzero(fg)
    size = max(np.ptp(u), np.ptp(v)) + 1
    # Boundary noise: a per-pixel random choice between eroded and dilated versions near edges.
    k = int(rng.integers(1, 4))
    kernel = np.ones((2 * k + 1, 2 * k + 1), np.uint8)
    dil = cv2.dilate(labels, kernel)
    ero = labels.copy()
    ero[cv2.erode(fg.astype(np.uint8), kernel) == 0] = 0
    noise = cv2.GaussianBlur(rng.random(labels.shape).astype(np.float32), (0, 0), 4)
    edge = cv2.dilate((cv2.Laplacian(labels.astype(np.float32), cv2.CV_32F) != 0).astype(np.uint8), kernel) > 0
    pick = noise > np.median(noise)
    out[edge & pick] = dil[edge & pick]
    out[edge & ~pick] = ero[edge & ~pick]

    def blob(value_fn):
        i = int(rng.integers(len(u)))
        axes = tuple(int(max(1, a)) for a in rng.uniform(0.05, 0.15, 2) * size * strength)
        m = np.zeros(labels.shape, np.uint8)
        cv2.ellipse(m, (int(u[i]), int(v[i])), axes, float(rng.uniform(0, 180)), 0, 360, 1, -1)
        sel = (m > 0) & fg
        out[sel] = value_fn()

    for _ in range(int(rng.integers(1, 4))):
        blob(lambda: 0)
    for _ in range(int(rng.integers(1, 3))):
        blob(lambda: int(rng.integers(1, num_classes)))
    return out


CASES = ("gt", "corrupted", "segmenter")


def make_test_set(product: Product, camera: PinholeCamera, n: int = 51, case: str = "gt", seed: int = 2024, area: PickingArea | None = None,
                  segmenter=None, depth_noise=None) -> list[TestFrame]:
    """``n`` frames of ``product`` (half resting, half free) with destination masks of ``case``.

    Args:
        segmenter: a :class:`~c2f_pose_ros.models.segnet.Segmenter` of ``product`` (case ``"segmenter"``).
        depth_noise: a :class:`~c2f_pose_ros.estimation.icp.DepthNoise`: also give every frame the
            sensor's depth image (for the ICP baseline; its own random stream, so masks are unchanged).
    """
    if case not in CASES:
        raise ValueError(f"case must be one of {CASES}, got {case!r}")
    if case == "segmenter" and segmenter is None:
        raise ValueError("case 'segmenter' needs a segmenter")
    rng = np.random.default_rng(seed)
    area = area or PickingArea()
    n_rest = n // 2 if product.resting_classes else 0  # a product with no flat face never rests stably
    T = np.concatenate([area.sample_resting(n_rest, rng, product.resting_normals), area.sample_free(n - n_rest, rng)])
    r = LabelRenderer(product)
    frames = []
    crng = np.random.default_rng(seed + 1)
    drng = np.random.default_rng(seed + 2)
    if case == "segmenter":
        from c2f_pose_ros.models.segnet_training import synthesizer
        from c2f_pose_ros.rendering.rgb import RGBConfig

        synth = synthesizer(product, RGBConfig.heldout(look_prob=1.0))
    for i, Ti in enumerate(T):
        if case == "segmenter":
            mask = segmenter.segment(synth.render(Ti, camera, crng).rgb)
        else:
            mask = r.render_labels(Ti, camera)
        if case == "corrupted":
            mask = corrupt_labels(mask, product.num_classes, crng)
        depth = None
        if depth_noise is not None:
            from c2f_pose_ros.estimation.icp import noisy_depth

            depth = noisy_depth(r.render(Ti, camera).depth_m, depth_noise, drng)
        frames.append(TestFrame(i, Ti, mask, i < n_rest, depth))
    return frames


def evaluate(estimator, product: Product, frames: list[TestFrame], camera: PinholeCamera, keep_histories: bool = False) -> list[dict]:
    """Run ``estimator`` on every frame; one row of scores per frame."""
    pts = product.sample_points(1000)
    S = product.symmetry_transforms(continuous_step_deg=5.0)
    rows = []
    for f in frames:
        if getattr(estimator, "needs_depth", False):  # the ICP baseline
            if f.depth_m is None:
                raise ValueError("this estimator needs depth: build the test set with depth_noise")
            res = estimator.estimate(f.mask, camera, f.depth_m)
        else:
            res = estimator.estimate(f.mask, camera)
        s = score_pose(res.T_cam_obj, f.T_cam_obj, pts, camera, S)
        row = {"frame": f.index, "resting": f.resting, **asdict(s), "iterations": int(sum(res.iterations.values())),
               "time_s": res.time_s, "confidence": res.confidence, "failed": res.failed, "loss": res.loss,
               "iou": res.iou, "face_iou": res.face_iou, "distance_m": float(np.linalg.norm(res.T_cam_obj[:3, 3])),
               "true_distance_m": float(np.linalg.norm(f.T_cam_obj[:3, 3])), "reason": res.reason}
        if keep_histories:
            row["_result"] = res
        rows.append(row)
    return rows


def summarize(rows: list[dict], diameter_m: float) -> dict:
    """Means and stds per axis (Table III/IV), BOP recalls, failure rate (all, and of the estimates not flagged
    ``failed``), the flagged share, iterations and time."""
    a = {k: np.array([r[k] for r in rows], dtype=float) for k in (*AXES, "rot_deg", "adds_mm", "mssd_mm", "mspd_px", "iterations", "time_s")}
    out = {f"{k}_mean": float(a[k].mean()) for k in a}
    out.update({f"{k}_std": float(a[k].std()) for k in AXES})
    out["time_s_median"] = float(np.median(a["time_s"]))
    out["adds_recall_10pct"] = float(np.mean(a["adds_mm"] < 0.1 * diameter_m * 1000))
    out["mssd_recall"] = float(np.mean([np.mean(a["mssd_mm"] < th * diameter_m * 1000) for th in np.arange(0.05, 0.51, 0.05)]))
    out["mspd_recall"] = float(np.mean([np.mean(a["mspd_px"] < th) for th in np.arange(5, 51, 5)]))
    out["failure_rate_30deg"] = float(np.mean(a["rot_deg"] > 30.0))
    failed = np.array([bool(r["failed"]) for r in rows])
    out["rejected_rate"] = float(np.mean(failed))  # flagged failed (low confidence, ambiguous): not published
    out["published_failure_rate_30deg"] = float(np.mean((a["rot_deg"] > 30.0) & ~failed))  # > 30 deg off and published
    out["n"] = len(rows)
    return out


def write_csv(path: Path, rows: list[dict]) -> None:
    """Write per-frame rows (private ``_`` keys dropped)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    keys = [k for k in rows[0] if not k.startswith("_")]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r[k] for k in keys})
