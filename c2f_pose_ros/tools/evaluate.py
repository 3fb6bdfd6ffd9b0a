"""Evaluate the estimator like the paper's Tables III and IV (``c2f_evaluate``).

For each product: a 51-frame test set (half resting, half free),
destination masks from rendered labels (``gt``), corrupted labels (``corrupted``) and/or the
shipped segmenter on RGB frames with the held-out appearance (``segmenter``), the
estimator with our defaults and/or the paper's preset, with the learned decoder and/or the
exact generator (the soft rasteriser, the reference), then per-axis errors (mean and std),
BOP recalls, failures (all, and those published: not flagged failed), the flagged share, iterations
and time, next to the paper's Table III row. Writes
``report.md``, one CSV per run and the convergence plots (Fig. 7 and Fig. 8 of the paper).

With ``--table4`` each preset also runs at every single level beside its coarse-to-fine run.

Example:
    c2f_evaluate --products sandwich --cases gt corrupted --presets ours paper --out docs/eval
    c2f_evaluate --products sandwich --cases gt --presets ours --table4 --frames 25 --out docs/eval/table4
    c2f_evaluate --cases gt --generators learned exact --out docs/eval/exact
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.estimation.evaluation import AXES, CASES, PAPER_TABLE3, evaluate, make_test_set, summarize, write_csv
from c2f_pose_ros.estimation.icp import DepthNoise, ICPBaseline
from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR, weights_path
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.models.segnet import BACKGROUND_WEIGHT, FIRST_PASS_SQUARES, ROI_MARGIN_OFFSETS, Segmenter, product_views
from c2f_pose_ros.models.segnet_training import load_segmenter
from c2f_pose_ros.products import SHIPPED, load_product


def convergence_plot(res, out: Path, title: str) -> bool:
    """Loss across levels (the paper's Fig. 8) and the pose transition (Fig. 7) of one EstimateResult; False
    (nothing written) when it has no history (no estimate ran: e.g. an empty mask)."""
    if not res.pose_history or not res.loss_history:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.6))
    loss = [h[2] for h in res.loss_history]
    axes[0].plot(loss)
    edges = [i for i in range(1, len(res.loss_history)) if res.loss_history[i][0] != res.loss_history[i - 1][0]]
    for e in edges:
        axes[0].axvline(e, color="grey", lw=0.5)
    axes[0].set(xlabel="iteration", ylabel="Eq. 1 loss", title=f"loss across levels (Fig. 8), {title}")
    t = np.array([p[3] for p in res.pose_history]) * 1000
    for k, name in enumerate("xyz"):
        axes[1].plot(t[:, k] - t[-1, k], label=f"t{name} - final (mm)")
    axes[1].set(xlabel="iteration", title="pose transition (Fig. 7)")
    axes[1].legend()
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)
    return True


def _tracking_row(name: str, G, n: int) -> str:
    """Track a drifting sequence (c2f_record_bag's motion model) with ground-truth masks."""
    from c2f_pose_ros.core.metrics import per_axis_errors, rotation_error_deg
    from c2f_pose_ros.core.sampling import PickingArea
    from c2f_pose_ros.rendering.raycast import LabelRenderer
    from c2f_pose_ros.tools.record_bag import sequence_poses

    product = load_product(name)
    camera = G.cfg.native_camera
    renderer = LabelRenderer(product)
    est = CoarseToFineEstimator(G, EstimatorConfig())
    S = product.symmetry_transforms()
    rot, ts, times = [], [], []
    for i, T in enumerate(sequence_poses(product, n, np.random.default_rng(5), PickingArea())):
        res = est.estimate(renderer.render_labels(T, camera), camera, track=True)
        if i == 0:
            continue  # the first frame is a full estimate
        e = per_axis_errors(res.T_cam_obj, T, S)
        rot.append(rotation_error_deg(res.T_cam_obj, T, S))
        ts.append([e["tx_mm"], e["ty_mm"], e["tz_mm"]])
        times.append(res.time_s)
    t = np.mean(ts, axis=0)
    return f"| {name} | {n - 1} | {np.mean(rot):.2f} | {t[0]:.2f} | {t[1]:.2f} | {t[2]:.2f} | {np.median(times):.3f} |"


def _row(name: str, case: str, method: str, s: dict) -> str:
    """One report table row from :func:`summarize`'s scores."""
    cells = " | ".join(f"{s[k + '_mean']:.2f} ({s[k + '_std']:.2f})" for k in AXES)
    return (f"| {name} | {case} | {method} | {cells} | {100 * s['failure_rate_30deg']:.0f}% | "
            f"{100 * s['published_failure_rate_30deg']:.0f}% | {100 * s['rejected_rate']:.0f}% | {s['adds_recall_10pct']:.2f} | "
            f"{s['mssd_recall']:.2f} | {s['mspd_recall']:.2f} | {s['iterations_mean']:.0f} | {s['time_s_median']:.2f} |")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--products", nargs="*", default=list(SHIPPED), help="catalogue names or product folders")
    ap.add_argument("--cases", nargs="*", default=["gt", "corrupted"], choices=list(CASES))
    ap.add_argument("--presets", nargs="*", default=["ours"], choices=["ours", "paper", "icp"],
                    help="icp: the point-to-plane ICP baseline on simulated D435 depth (needs open3d-cpu)")
    ap.add_argument("--generators", nargs="*", default=["learned"], choices=["learned", "exact"],
                    help="G(q, t): the learned crop decoder and/or the exact soft rasteriser, side by side")
    ap.add_argument("--frames", type=int, default=51)
    ap.add_argument("--seed", type=int, default=2024, help="the test set's poses and appearance (2024: the set every report so far used)")
    ap.add_argument("--weights-dir", type=Path, default=WEIGHTS_DIR)
    ap.add_argument("--background-weight", type=float, default=BACKGROUND_WEIGHT,
                    help="case segmenter: the segmenter's weight of p(background) (1: the network's softmax as it is)")
    ap.add_argument("--roi-margin-offsets", type=float, nargs="+", default=list(ROI_MARGIN_OFFSETS),
                    help="case segmenter: the views of its second pass (the network's margin plus each of these per side; 0: one view)")
    ap.add_argument("--first-pass-squares", type=int, default=FIRST_PASS_SQUARES,
                    help="case segmenter: the squares of the image's short side its first pass looks through (1: the centred one)")
    ap.add_argument("--no-mirror", dest="mirror", action="store_false",
                    help="case segmenter: do not average its views with their mirror images (by default it does where the product allows)")
    ap.add_argument("--no-turns", dest="turns", action="store_false",
                    help="case segmenter: do not average its views with their quarter turns (by default it does where the product's segmenter_turns says)")
    ap.add_argument("--out", type=Path, default=Path("eval_report"))
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--tracking-frames", type=int, default=0, help="also time tracking mode on a drifting sequence of this many frames")
    ap.add_argument("--table4", action="store_true",
                    help="also run each preset at every single level, 20 to 320 px, beside its coarse-to-fine run (the paper's Table IV)")
    args = ap.parse_args(argv)
    if not args.background_weight > 0:
        ap.error(f"--background-weight must be positive, got {args.background_weight}")
    if args.first_pass_squares < 1:
        ap.error(f"--first-pass-squares must be at least 1, got {args.first_pass_squares}")
    if args.threads:
        torch.set_num_threads(args.threads)
    args.out.mkdir(parents=True, exist_ok=True)
    cmd = " ".join(sys.argv[1:] if argv is None else argv)
    lines = ["# Estimator evaluation", "", f"Command: `c2f_evaluate {cmd}`", ""]
    lines += ["| product | case | method | Rx | Ry | Rz | tx | ty | tz | fail >30° | published >30° | rejected | ADD-S@10% | MSSD | MSPD | iters | median s |", "|" + "---|" * 17]
    table4 = []
    for arg in args.products:
        product = load_product(arg)  # a catalogue name or a product folder
        name = product.name
        generators = {}
        for gen in args.generators:
            try:
                generators[gen] = load_generator(product, gen, args.weights_dir)
            except FileNotFoundError as exc:
                print(f"{name}: {exc}; skipped")
        if not generators:
            continue
        camera = next(iter(generators.values())).cfg.native_camera
        paper = PAPER_TABLE3[name] if name in PAPER_TABLE3 else None
        if paper:
            lines.append(f"| {name} | real images | paper (Table III) | " + " | ".join(f"{v:.2f}" for v in paper) + " | | | | | | |")
        for case in args.cases:
            segmenter = None
            if case == "segmenter":
                seg_path = weights_path(name, "segnet", args.weights_dir)
                if not seg_path.is_file():
                    print(f"{name}: no segmenter weights at {seg_path}, case 'segmenter' skipped")
                    continue
                try:
                    segmenter = Segmenter(load_segmenter(seg_path, product=product), background_weight=args.background_weight,
                                          margin_offsets=tuple(args.roi_margin_offsets), first_pass_squares=args.first_pass_squares,
                                          **product_views(product, args.mirror, args.turns))
                except ValueError as exc:
                    ap.error(f"--roi-margin-offsets: {exc}")
            depth_noise = DepthNoise() if "icp" in args.presets else None
            frames = make_test_set(product, camera, n=args.frames, case=case, seed=args.seed, segmenter=segmenter, depth_noise=depth_noise)
            if "icp" in args.presets:
                rows = evaluate(ICPBaseline(product), product, frames, camera)
                write_csv(args.out / f"{name}_{case}_icp.csv", rows)
                lines.append(_row(name, case, "ICP (uses depth)", summarize(rows, product.diameter_m)))
                print(lines[-1], flush=True)
            for gen, G in generators.items():
                for preset in (p for p in args.presets if p != "icp"):
                    cfg = EstimatorConfig() if preset == "ours" else EstimatorConfig.paper()
                    est = CoarseToFineEstimator(G, cfg)
                    rows = evaluate(est, product, frames, camera, keep_histories=True)
                    stem = f"{name}_{case}_{preset}" + ("" if gen == "learned" else f"_{gen}")
                    write_csv(args.out / f"{stem}.csv", rows)
                    # The first frame whose estimate ran (a segmenter's empty mask has no history).
                    if not any(convergence_plot(r["_result"], args.out / f"{stem}.png", f"{name} {case} {preset} {gen}, frame {i}")
                               for i, r in enumerate(rows)):
                        print(f"{stem}: no frame was estimated, no convergence plot")
                    method = preset if gen == "learned" else f"{preset}, exact G"
                    lines.append(_row(name, case, method, summarize(rows, product.diameter_m)))
                    print(lines[-1], flush=True)
                    if args.table4:
                        px = G.cfg.levels_px
                        table4.append(_row(name, case, f"{method}, c2f {px[est.cfg.levels[0]]}-{px[est.cfg.levels[-1]]} px", summarize(rows, product.diameter_m)))
                        for level in range(len(px)):
                            single = evaluate(CoarseToFineEstimator(G, cfg.single_level(level)), product, frames, camera)
                            write_csv(args.out / f"{stem}_{px[level]}px.csv", single)
                            table4.append(_row(name, case, f"{method}, {px[level]} px only", summarize(single, product.diameter_m)))
                            print(table4[-1], flush=True)
    if table4:
        lines += ["", "## One level against coarse to fine (Table IV)", "",
                  "Ours at one level starts there with its first level's beam and the iteration caps of all its levels summed; "
                  "the paper preset at one level runs its own rule there (Table II's thresholds, 150 iterations at most).", "",
                  "| product | case | method | Rx | Ry | Rz | tx | ty | tz | fail >30° | published >30° | rejected | ADD-S@10% | MSSD | MSPD | iters | median s |",
                  "|" + "---|" * 17, *table4]
    if args.tracking_frames:
        lines += ["", "## Tracking mode (warm start from the previous pose; first frame estimated from scratch)", "",
                  "| product | frames | rot deg mean | tx mm | ty mm | tz mm | median s per frame |", "|---|---|---|---|---|---|---|"]
        for name in args.products:
            if weights_path(name, "crop", args.weights_dir).is_file():
                lines.append(_tracking_row(name, load_generator(name, "learned", args.weights_dir), args.tracking_frames))
                print(lines[-1], flush=True)
    lines += ["", "Errors: mean (std) per axis, degrees and millimetres, symmetric products scored with their symmetries.",
              "fail >30°: every estimate more than 30° off; published >30°: those the estimator did not flag failed (what a pose "
              "node publishes); rejected: the share flagged failed (low confidence, a silhouette no view casts, a distance outside "
              "the decoder's, or a view its labels cannot tell from a 180° turn).",
              f"Poses: {args.frames} per product in the picking area, half resting on a stable face, half free.",
              "ICP (Open3D point-to-plane, 20 starts) is given what our method is given plus a **depth** image, which our method does "
              "not use: rendered depth with D435-like noise (1.6 mm at 0.45 m), edge dropout and film holes (estimation/icp.py)."]
    (args.out / "report.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out / 'report.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
