"""The coarse-to-fine estimator: (q, t) by back-propagating the label error through a frozen G.

Two presets behind one :class:`EstimatorConfig`:

* ``preset="paper"`` reproduces Sec. III-B/D: Eq. 1 (per-pixel squared error of the class
  probabilities, background/background pixels excluded, divided by the number of valid
  pixels), Eq. 2 (the gradients of that loss w.r.t. q and t), Eq. 3 (plain steps with Table I's
  rates, chosen by level and by the Eq. 1 value above/below 0.2 at 80..320 px), the best of 20
  random initial poses by Eq. 1, Table II's thresholds on the gradient magnitudes: a parameter
  whose gradient falls below the threshold is frozen while the others update, and the level
  ends when all are frozen; q is renormalised after every step.
* ``preset="ours"`` (the default): the translation initialised from the mask (centroid and
  area), all starts optimised together as one batch with Adam on well-scaled parameters
  (q, x/z, y/z, log z), each start stopping on its own criterion, pruned to the few best
  distinct hypotheses after the coarse levels, an early exit, and a tracking mode that
  warm-starts from the previous pose at the fine levels only.

Conventions: poses are ``T_cam_obj`` in the native camera; q is XYZW; t in metres. The mask is
the segmenter's class-id image at the camera's native size (or already the 320 px square view).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, fields, replace
from functools import partial
from typing import NamedTuple

import cv2
import numpy as np
import torch
import torch.nn.functional as F

from c2f_pose_ros.core.camera import PinholeCamera, square_view_image
from c2f_pose_ros.core.geometry import (
    geodesic_angle,
    make_transform,
    matrix_to_quat,
    matrix_to_rotvec,
    quat_multiply,
    quat_normalize,
    quat_to_matrix,
    random_rotations,
    rotation_about,
    rotvec_to_matrix,
    viewing_rotations,
)
from c2f_pose_ros.core.metrics import class_ious
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.models.decoder import FINER_CROP_BELOW_PX, CropLinearization, PoseDecoder, downsample_labels, rotation_offset
from c2f_pose_ros.models.precision import use_bf16
from c2f_pose_ros.models.warp import allocentric, crop_maps, crop_view, grid_at_rays, ray_grid, ray_rotation, sample_crops
from c2f_pose_ros.products.model import Product
from c2f_pose_ros.rendering.raycast import one_hot

# The 320 px target's blur with a learned decoder (``EstimatorConfig.target_blur_px`` < 0): sigma from
# LEARNED_BLUR_PX[0] for a clean outline to LEARNED_BLUR_PX[1] for a rough one, linear in the mask's
# ``outline_roughness_px`` between BLUR_ROUGHNESS_PX. Rendered masks measure 0.02-0.16 px, corrupted ones
# 0.14-0.54 (25 frames per product); docs/eval/blur/report.md has the paired runs behind both ends.
LEARNED_BLUR_PX = (1.0, 2.0)
BLUR_ROUGHNESS_PX = (0.15, 0.35)

# A tracking update's chord (``EstimatorConfig.track_chords``) keeps a hypothesis's slopes while the point they were
# taken at is within this many trust steps of the new one; beyond, it is linearised afresh.
CHORD_REACH_STEPS = 2.0

# Eq. 1 leaves out a pixel whose target is background where G says background with at least this probability
# (EstimatorConfig.eq1_ignore_bg_prob; 0, the default: wherever G's argmax is background, the paper's rule).
EQ1_IGNORE_BG_PROB = 0.0

# A result whose silhouette IoU is below this is flagged (EstimatorConfig.silhouette_min) and not published
# (pose_node's min_silhouette_iou). Session 24 (docs/eval/segmenter/s24/README.md) set 0.75: over eight 51-frame sets of
# the shipped segmenters' masks it turned away the sandwich's 94 and 86 mm depth errors (an occluded mask, one merged
# with the background) and no estimate within 10 deg and 10 mm, where 0.80 cost as many right estimates as wrong
# ones. Session 26 (docs/eval/segmenter/s26/README.md) raised it to 0.80: with the segmenter's background weight
# (models.segnet.BACKGROUND_WEIGHT) the masks are no longer too large and right fits match them better; over twelve
# sets (four products, seeds 2024 / 7 / 99) the estimates passing the confidence gate within 10 deg and 10 mm are
# 371, one of them between 0.75 and 0.80, against 6 of the 44 more than 15 deg or 25 mm off. Right poses on
# ground-truth masks score 0.94 at least; on the corrupted masks 0.80 turns away one more right sandwich estimate
# of 25 frames (6 of 25 published instead of 7).
SILHOUETTE_MIN = 0.80


def silhouette_bar(product: Product) -> float:
    """The silhouette IoU below which an estimate of ``product`` is not trusted: the product's own
    ``min_silhouette_iou`` (product.yaml) where it has one, else :data:`SILHOUETTE_MIN`."""
    return SILHOUETTE_MIN if product.min_silhouette_iou is None else float(product.min_silhouette_iou)


def silhouette_rejection(iou: float, minimum: float) -> str:
    """Why a result with silhouette IoU ``iou`` is not trusted ("" when ``iou >= minimum``)."""
    if iou >= minimum:
        return ""
    return f"silhouette IoU {iou:.2f} < {minimum}: no view of the product casts the mask's outline (occluded or mis-segmented)"


# A result farther than this outside the decoder's distance_range_m is flagged (EstimatorConfig.distance_margin_m)
# and not published. G is trained on distances in that range only; beyond it its image is extrapolated, and a fit
# there has most likely bought its match with a wrong depth (the exact generator renders any distance: no check).
# Session 31 (docs/eval/segmenter/s31/README.md): over the seed-7 rice-ball masks of session 30's fine-tuned
# segmenter such a fit, 245 mm too near and turned 161 deg at confidence 0.87, passed every other gate.
DISTANCE_MARGIN_M = 0.02


def distance_rejection(t_m: np.ndarray, range_m: tuple[float, float] | None, margin_m: float) -> str:
    """Why a result at translation ``t_m`` (3,) metres is not trusted ("" when its distance ``|t|`` lies within
    ``range_m`` (near, far), the decoder's :attr:`~c2f_pose_ros.models.decoder.PoseDecoder.trained_distances_m`,
    widened by ``margin_m`` on both sides; always "" for ``range_m`` None, the exact generator)."""
    if range_m is None:
        return ""
    d, (near, far) = float(np.linalg.norm(t_m)), range_m
    if near - margin_m <= d <= far + margin_m:
        return ""
    return (f"distance {d:.3f} m outside the decoder's {near:.2f}-{far:.2f} m (+-{margin_m:.2f}): "
            "G is not trained there, and a fit there has most likely traded depth for a match")


# The paper's Table I (update rates) and Table II (thresholds), per level 20/40/80/160/320.
PAPER_ETA_Q = ((0.01, 0.01), (0.01, 0.01), (0.03, 0.005), (0.03, 0.005), (0.03, 0.005))  # (loss >= 0.2, < 0.2)
PAPER_ETA_T = ((1e-4, 1e-4), (1e-4, 1e-4), (5e-4, 1e-4), (5e-4, 1e-4), (5e-4, 1e-4))
PAPER_THRESH = (0.001, 0.001, 0.00005, 0.00005, 0.00005)


@dataclass(frozen=True)
class EstimatorConfig:
    """Estimator settings (one source of defaults; the pose node declares its parameters from it).

    Attributes:
        preset: ``"ours"`` or ``"paper"``.
        num_starts: random initial rotations (the paper: 20).
        levels: decoder levels used, coarse to fine (indices into 20/40/80/160/320). From 40 px up:
            with the turned codebook's starts (``codebook_turns``) the 20 px level adds nothing
            (25 ground-truth frames each, session 13: rice ball median 1.44 -> 1.15 s at equal errors,
            where with 20 px one frame ended 120 deg off; sandwich 2.76 -> 2.82 s, errors equal).
            With the random codebook it had been needed (cup soup, 25 frames: mean rotation errors
            2.12 / 1.10 / 0.98 -> 2.76 / 1.04 / 1.28 deg from 40 px). Ending at 160 px instead of 320
            was 1.2-1.3x faster but sent a rice ball frame 120 deg off and lost the sandwich 0.4 deg.
        max_iters: most iterations per level (ours) / safety cap per level (paper). 30 at 160 and 320 px
            instead of 10 (25 frames each, learned decoders: rice ball mean rotation errors 1.33 / 1.26 /
            0.39 -> 1.03 / 0.90 / 0.32 deg and tz 3.15 -> 2.75 mm, sandwich 1.31 / 1.04 / 0.52 -> 1.13 /
            0.93 / 0.46 deg, median time +3-5%; the exact rice ball tz 3.23 -> 1.79 mm): 10 cut the
            fine levels off while the pose still moved.
        beam: hypotheses optimised together at each level, pruned to the best distinct ones (ours). 3 at 80 px instead
            of 4 (session 16, paired, 16 frames per product, both cores): the same estimates of all 64 ground-truth
            frames and of 16 corrupted sandwich and cup soup masks each (the fourth hypothesis never won), median
            sandwich 1.87 -> 1.50 s and corrupted 1.57 -> 1.45 s (a loaded hour), cup soup 0.43 -> 0.39 s, lunchbox
            0.73 -> 0.71 s (``docs/eval/speed/s16/beam_80px_*.log``; 2 gave the same errors, no faster).
        codebook_size: allocentric rotations (viewing directions, with ``codebook_turns`` > 1) whose
            crops are precomputed once; the starts are the best of them by Eq. 1 against the mask
            (ours; 0: ``num_starts`` random rotations).
        codebook_turns: with more than 1, the codebook's entries are viewing directions spread
            evenly over the sphere (:func:`~c2f_pose_ros.core.geometry.viewing_rotations`) and each
            is scored at this many turns about the viewing ray, which cost no crops: the mask's crop
            view is turned instead (:func:`~c2f_pose_ros.models.warp.crop_view`), so 1000 crops
            score 36000 rotations (one matrix product, 32-68 ms per estimate at one thread). With 1, the entries
            are random rotations scored as they are. Start quality on the same 25 ground-truth
            frames, the nearest of the 12 best starts to the truth (median, worst): rice ball 15.2,
            > 20 deg on 5 frames -> 6.9, all < 20; sandwich 14.7 -> 8.3; cup soup 16.3 -> 13.2 deg
            (its turn about the axis shows only in its label).
        codebook_depths: distances along the mask's centroid ray, spaced evenly in log over the area's depth
            (``_init_translation``) divided and multiplied by ``1 + codebook_depth_range``, at which the
            codebook scores every entry, each start kept at its best (1, the default: the area's depth
            alone). Measured on the same 25 frames per product (session 10), 5 depths: the exact
            generator's rice ball 1.21 / 1.22 / 0.37 -> 0.74 / 0.41 / 0.25 deg and 0.28 / 0.40 / 1.79 ->
            0.17 / 0.22 / 1.17 mm, but its sandwich 1.00 / 0.74 / 0.22 -> 2.38 / 2.64 / 13.88 deg with
            failures 0 -> 2 (a wrong rotation at a wrong depth can fit the mask's outline better at the
            codebook's 40 px); the learned rice ball 1.03 / 0.90 / 0.32 -> 1.37 / 0.92 / 0.44 deg, tz
            2.75 -> 2.92 mm (9 depths from near to far: 1.22 / 0.79 / 0.30 deg, tz 3.52 mm). Not a
            default.
        codebook_depth_range: see ``codebook_depths``.
        codebook_level: the level (index) whose own crop the codebook keeps; the mask is scored
            against it in that crop's camera. 40 px's tells faces apart on small products where
            20 px's cannot.
        lr_rot: Adam step on q per level (ours).
        lr_trans: Adam step on (x/z, y/z, log z) per level (ours).
        rel_tol: a start stops at a level when its loss has not improved by this fraction ...
        patience: ... for this many iterations (ours; early exit).
        min_mask_px: fewer foreground pixels in the 320 px view than this: no estimate.
        confidence_min: results with a lower confidence are flagged as failures.
        silhouette_min: results whose silhouette IoU (``iou``: argmax G against the mask at the finest level)
            is lower are flagged as failures too: no view of the product casts that outline, so the mask is
            occluded or mis-segmented, and a fit that matches its faces (the confidence) has bought that
            with a wrong depth (see :data:`SILHOUETTE_MIN`). Negative (the default): the product's own bar
            (:func:`silhouette_bar`).
        distance_margin_m: results whose distance from the camera lies more than this outside the decoder's
            ``distance_range_m`` are flagged as failures, and doubted (searched again) and ranked below any
            result inside it (see :data:`DISTANCE_MARGIN_M`; ``inf`` turns the check off).
        retry_face_iou: a full estimate is also doubted, and retried as a flagged one is, when its
            mean IoU over every face class (``face_iou``, slivers included) is below this: a pose
            15-20 deg off can keep the big faces' IoU, the confidence, at 0.76-0.79 while only the
            faces seen edge-on tell it (2 of 25 rice-ball frames, measured); a retry keeps the lower
            loss, so doubting a right pose costs time, not accuracy.
        retries: a full estimate that comes out flagged (or doubted) is run again this many times from the
            codebook's next-best starts (the ones the previous attempt did not use); the attempt
            with the lowest loss is kept (ours). Failed searches have 3-10x the loss of good ones,
            so this costs time only where it is needed.
        flip_retry: a result still flagged (or doubted) after the retries is optimised once more from itself turned
            about each object axis by 180, +-120 and +-90 deg (the face flips of box- and prism-like
            products, which the codebook cannot tell apart at its coarse level); the lower loss is
            kept (ours). The doubt is judged here against ``confidence_min`` and ``retry_face_iou`` times one
            minus the mask's :func:`roughness_weight` (as ``exact_fallback_below``): a rough outline lowers the
            confidence of right poses too, and a rough mask's doubted result gets the flip check's close turns
            instead. Session 16, 16 corrupted frames each, paired: without the 15 turns the same estimates of the
            sandwich, cup soup and lunchbox (to 0.07 deg) at 1.5x the speed (sandwich median 1.86 -> 1.20 s);
            the ground-truth estimates of 25 sandwich and rice ball frames are the same with the scaled bars.
        flip_check_ratio: a result that is not doubted is still turned by 180 deg about each object axis
            and the three turns scored, unoptimised, at ``flip_check_level``; those whose Eq. 1 is below
            this multiple of the result's own are optimised as the flip retry's starts, from that level up
            (0 or ``flip_retry`` False: off; ours).
            A near-symmetric product's 180 deg flip can match the mask at 0.96-0.99 and end with a
            low loss that no doubt catches (sandwich, exact generator, 1 of 25 frames); measured at
            160 px on 16 sandwich frames, the turns of right poses score 8-47x the result's loss but
            for one frame at 2.5x, the turn of the flipped pose 1.0x. The same 25 sandwich frames:
            exact generator failures 1 -> 0; learned decoder the same errors; median +6% for both.
        flip_check_level: the level (index) the flip check scores at, and its close turns are searched from.
            80 px (session 15): the 180 deg turns of the results of 25 sandwich, 16 lunchbox and 16 rice ball
            ground-truth frames scored under 3x the result's loss at 80 px exactly where they did at 160 px
            (two sandwich frames, 1.1-1.4x at both; every other turn 9-150x at 160 px, 5.7-111x at 80 px; at
            40 px one more sandwich frame came under, 2.8x); paired against 160 px, the same estimates of all
            57 frames and the cup soup's 16, median 4-15% faster (half the network per check). 40 px (session 16),
            scored through the codebook's linearisations (the nearest entry's crop and slopes, as the 40 px search
            level does: no network, 4-5 ms a check instead of 24-51 ms at 80 px): over 25 sandwich and 16 lunchbox,
            rice ball and cup soup ground-truth frames the lowest ratio of a right result's turns was 2.1x for the
            sandwich (one frame more under 3x than at 80 px, whose searched turns only cost time), 4.8, 5.8 and
            3.9x for the others; the sandwich's two close turns, 1.1 and 1.9x at 80 px, were 0.9 and 1.0x.
        flip_nudge_deg: each close turn is searched from itself and from itself turned by +- each of these angles
            (deg) about the two object axes across its own (:func:`_nudged`; (): the turn alone). A mask's face flip
            is seldom a turn about an object axis exactly: the sandwich's ground-truth frame 14 (seed 2024, bf16 on
            a Zen 4) was published 179.5 deg off at confidence 0.96, the truth a 180 deg turn about an axis 7 deg off
            the object's y; from the exact y turn (14 deg from it) the retry settled 13-18 deg off at a loss above
            the flip's, so the flip was kept. With (16, 32) it ends 4.7 deg off at 0.62x the flip's loss. Session 37
            (``docs/eval/segmenter/s37/flip_nudge*.txt``, 25 frames a set, bf16): that frame alone changes over the
            sandwich's ground truth of seeds 2024 / 7 / 99, the rice ball's and lunchbox's of 2024 and the sandwich's
            and rice ball's corrupted masks (published mean rotation error 8.57 -> 0.97 deg on the sandwich's 2024);
            (8, 16) left it 10.8 deg off and (12, 24) flipped. It costs time only where a close turn is searched
            (then 9 starts instead of 1).
        moment_match: before each level after the first, every hypothesis's depth and image position
            are corrected in closed form so that G's silhouette has the mask's area (area ~ 1 / z^2)
            and centroid; kept where Eq. 1 improves (ours). The fine levels' small translation steps
            cannot undo a scale left a few percent off by the coarse ones.
        runner_up_ratio: a distinct hypothesis (> 30 deg away) within this loss ratio is reported.
        ambiguity_px_frac: a full estimate whose 180 deg turn about an object axis (through the centre of mass; not one
            of the product's symmetries) G draws with the same labels at 160 px, on all but this share of the pixels
            either of them covers, is ``ambiguous``: the labels cannot tell the two apart (a box seen on one face
            only: the carton's frames 30 and 33 of 51, 180.0 deg off at confidence 0.99-1.00 in session 18). The turn
            is its ``runner_up`` (0: no check).
        reject_ambiguous: an ambiguous estimate is ``failed`` (not published by the pose node) as well.
        track_levels: levels a tracking update runs (ours), each replaced by the finest level at or below it where the
            product spans at most ``track_max_span_px`` (:attr:`CoarseToFineEstimator.track_levels` has the result).
        track_max_span_px: the most a product may span, in pixels of a tracking level (its diameter at mid range); a
            tracking update runs the finest level at or below each of ``track_levels`` under it (0: the levels as
            given). An update's cost grows with the product's pixels, its rotation accuracy with its span: at 160 px
            the lunchbox spans 107 px (the sandwich 79, the cup soup 51, the rice ball 46), so at 90 its updates run
            at 80 px (54 px). Session 16, the paired tracking run (three sequences of 10 frames, both cores): lunchbox
            139 -> 49 ms median, rotation 0.86 -> 1.37 deg, tx/ty/tz 0.28/0.22/1.28 -> 0.52/0.36/1.92 mm; at 80 px the
            others gained less and lost depth (sandwich 54 -> 32 ms and tz 1.47 -> 3.46 mm, cup soup 43 -> 29 ms and
            1.46 -> 3.57 mm).
        track_iters: iterations per tracking level.
        target_blur_px: the finest level's destination image (320 px) has its one-hot blurred by a
            Gaussian of this sigma in pixels before Eq. 1 (ours; 0: off, the paper's hard labels).
            Negative, the default: with a learned decoder, 1 px for a clean outline up to 2 px for a
            rough one (``LEARNED_BLUR_PX`` over ``BLUR_ROUGHNESS_PX`` of ``outline_roughness_px``);
            with the exact generator's linearised crops too (they are warped as softly), 0 where it renders itself
            (``exact_direct_levels``, the default, or ``linear_trust_px`` 0). A segmenter's outline is a few pixels noisy, and Eq. 1
            against a hard, noisy outline is flat over the noise band while its valid-pixel
            denominator grows with G's silhouette, so the last level's fit drifted too near. The
            same 25 frames per product (``docs/eval/blur/report.md``): 1 px took the ground truth's
            sandwich tz 2.18 -> 1.60 mm and bettered every cup soup axis; corrupted rice ball tz
            8.71 -> 7.31 mm, cup soup failures 8% -> 4%; 2 px on clean masks gave a far bias (rice
            ball tz 4.80 mm, a 120 deg failure) but on rough ones took the rice ball to 5.88 mm,
            hence the sigma from the outline (rice ball corrupted 7.31 -> 5.89 mm, gt unchanged).
            The coarser levels, the flip check's included, keep hard labels: blurring 160 px's too
            (0.5 px) moved two of 50 searches into other basins. The exact generator's rendered edges are
            sharp, and a blurred target cost it depth (sandwich tz 1.28 -> 1.98 mm, rice ball 1.30
            -> 3.60 mm).
        eq1_ignore_bg_prob: Eq. 1 leaves out a pixel whose target is background where G's argmax is
            background too (0, the default: the paper's rule) or, above 0, only where G gives it background
            with at least this probability. A learned G's outline is soft, and under the paper's rule the
            part of it outside the target below 50% costs nothing while the part inside costs, so against a
            hard target Eq. 1's minimum lies where G's silhouette is a little too large: descending it from
            the true pose, the rice ball decoder drifts 2.75 mm too near (median of 12 poses), 1.0 mm with
            0.95 (``docs/eval/eq1/``). The estimator keeps the paper's rule: 0.95 helped clean masks
            (25 ground-truth rice balls, tz 2.72 -> 2.36 mm, rotation 0.73 / 0.70 / 0.34 -> 0.59 / 0.52 /
            0.26 deg; the sandwich's 1.46 -> 1.54 mm) and cost robustness to the missing chunks of
            corrupted ones, which the paper's rule lets G cover for free (tz: sandwich 4.79 -> 10.09 mm,
            cup soup 4.10 -> 5.64, rice ball 6.08 -> 6.54; one more estimate over 30 deg for each).
        linear_trust_px: per level; with a learned crop decoder (or the exact generator), each level's network is replaced by its linearisation
            around each hypothesis (:meth:`~c2f_pose_ros.models.decoder.PoseDecoder.linearize`: one
            forward pass of three poses per hypothesis, the crops' logits and their slopes in the two
            rotation axes across the viewing ray; a turn about the ray is exact, it turns the crop;
            the distance only changes the perspective inside a crop and has no slope),
            and an iteration runs only the softmax, the exact warp and their backward pass. A
            hypothesis is linearised again once its rotation across the ray has moved a point at the
            product's radius this many pixels of the level (also the slopes' step), its turn about
            the ray exceeds ``linear_trust_turn_deg`` (or that step, if larger), or its distance has
            changed by ``linear_trust_m``. A tracking update starts from the last one's linearisation
            while the pose is inside it, and scores its result on it (0: the network in every
            iteration; ours). The level that warps the codebook's crop (40 px) looks its linearisations
            up in the codebook instead (:meth:`CoarseToFineEstimator._linearize`; session 14, paired
            on 25 ground-truth frames per product against the network's, with the leaner iteration
            code, both cores: median 1.17-1.32x faster, errors within single-frame noise). Paired on
            the same 25 frames per product, one thread, ground-truth
            masks, 1.5 px against 0: median 2.2x faster (sandwich 6.15 -> 2.81 s, lunchbox 12.0 ->
            5.6 s), rice ball 2.4x, at equal accuracy within single-frame noise; tracking 2-3x
            faster (``docs/eval/speed/linear``). 2 px was faster still but sent a cup soup frame of
            16 into another basin (1.0 -> 32 deg: too coarse a model at 20-40 px there). At 160 and
            320 px, where a pixel is a smaller angle (the lunchbox's 1.5 px at 320 px: 0.8 deg) and
            a search's result is scored by the network, 3 px (session 13, 25 ground-truth frames,
            with the turned codebook and the 40 px start: sandwich median 2.22 -> 1.86 s, cup soup
            1.05 -> 1.02 s, errors equal within single-frame noise; 4.5 px at 320 px gained nothing
            and sent a cup soup frame 10 -> 31 deg). A level at 0 runs the network in every
            iteration there.
        track_trust_px: ``linear_trust_px`` of a tracking update (and of an ``init=`` estimate), one for
            its levels. Its result is scored on its linearisation (a search's by the network), so it
            is kept tighter: at 3 px the scored loss was 30% above the network's at the same pose (the
            pose as good; sandwich, 3 deg from the truth, 160 px); 0: the network in every iteration
            (as with every ``linear_trust_px`` at 0, which turns the linearisation off everywhere).
        finer_crop_below_px: with a learned crop decoder, the levels below this size warp the next finer
            crop at twice the size and area-pool it, the others their own crop
            (:meth:`~c2f_pose_ros.models.decoder.PoseDecoder.with_finer_crop_below`; the decoder's
            default, ``FINER_CROP_BELOW_PX`` = 160, is its most faithful image: at 40 / 80 px the own
            crop's face IoU is 0.03 / 0.01 lower, sandwich). 40 (ours; the paper preset keeps 160):
            the 40 and 80 px levels from their own crops, half the network per linearisation there;
            session 13, 25 ground-truth frames each, against 160: sandwich median 2.08 -> 1.56 s,
            rice ball 1.14 -> 0.89 s at equal errors within single-frame noise (sandwich 0.74 / 0.61
            / 0.31 -> 0.82 / 0.68 / 0.40 deg, rice ball 0.95 / 0.70 / 0.39 -> 0.83 / 0.61 / 0.47
            deg); the cup soup ends a frame or two more of 25 in 10-20 deg minima (1.74 / 1.49 /
            0.58 -> 2.69 / 1.58 / 0.75 deg), and the own crop at 40 px alone (80 px finer) did the
            same to it.
        coarser_crop_from_px: with a learned crop decoder, the levels of this size and up warp the next
            coarser crop, sampled at twice its pixel size by the exact warp (0: their own crops; the paper
            preset keeps its own crops). 320 (ours, since session 15): the last level warps the 160 px level's
            crop (96 px for the sandwich instead of 192), starts from the 160 px level's linearisation and
            runs half the network per pass (its linearisation and the result's scoring). With Levenberg-
            Marquardt (``lm_levels``), 16-25 ground-truth frames per product, paired, one thread each of two
            runs sharing the cores: median sandwich 0.93 -> 0.79 s (25 frames), lunchbox 0.79 -> 0.62, rice
            ball 0.32 -> 0.27, cup soup 0.41 -> 0.36; mean rotation errors sandwich 0.63 / 0.66 / 0.37 ->
            0.75 / 0.59 / 0.37 deg, lunchbox 0.45 / 0.49 / 0.38 -> 0.45 / 0.74 / 0.44 (one frame 0.4 -> 5.2
            deg), rice ball 0.37 / 1.15 / 0.37 -> 0.29 / 0.87 / 0.36, cup soup equal; tz sandwich 1.63 ->
            1.62 mm, lunchbox 1.54 -> 1.31, rice ball 2.71 -> 2.92, cup soup 1.61 -> 2.16; no failures. With
            Adam (session 14) one of the 25 sandwich frames had ended 180 deg flipped with it (frame 12; 5.7
            deg now). At 160 as well the lunchbox took 1.19 s instead of 1.33 (Adam), and tracking, which
            ends at 160 px, lost depth (sandwich tz 1.66 -> 3.81 mm).
        lm_levels: levels (indices) where, with the linearised decoder, the hypotheses are optimised by
            Levenberg-Marquardt (:meth:`CoarseToFineEstimator._levenberg_marquardt`: Gauss-Newton steps on Eq. 1's
            squares, damped, boosted while they stay well inside the trust region) instead of Adam's steps; a
            tracking update at those levels too (ours; the others, and every level without a linearisation,
            run Adam). Session 15, 16 ground-truth frames per product, paired against Adam at every level,
            one thread each of two runs sharing the cores: median rice ball 0.59 -> 0.41 s, cup soup 0.69
            -> 0.45, sandwich 1.04 -> 0.78, lunchbox 1.39 -> 0.96 (mean 1.96 -> 1.16), iterations per
            estimate about halved, mean rotation errors rice ball 0.28 / 0.94 / 0.40 -> 0.37 / 1.15 / 0.37
            deg, cup soup 1.91 / 1.52 / 0.94 -> 2.16 / 1.05 / 0.80, sandwich 0.45 / 1.46 / 0.31 -> 0.59 /
            1.60 / 0.24, lunchbox 0.40 / 0.84 / 0.61 -> 0.51 / 0.47 / 0.38, no failures. Without the boost
            (``lm_boost_max`` 1) the cup soup lost accuracy (1.91 / 1.52 / 0.94 -> 2.30 / 2.25 / 1.49 deg
            at 80-320 px) and time, settling short of minima Adam reached.
        lm_patience: a hypothesis stops after this many Levenberg-Marquardt steps in a row that improve Eq. 1
            by less than ``rel_tol`` (or are rejected).
        lm_boost_max: the most a Levenberg-Marquardt step is lengthened (doubling after each kept step in the
            inner half of the trust region; 1: plain Gauss-Newton steps).
        lm_predicted_stop: a hypothesis also stops, without paying for the trial, once the decrease its Gauss-Newton
            model predicts for the damped step, ``|r|^2 - |r + J d|^2``, is under ``rel_tol`` of Eq. 1 (session 16, paired
            on 16 ground-truth frames, both cores: sandwich median 0.48 -> 0.47 s, lunchbox 0.48 -> 0.43 s, errors equal
            within single-frame noise; lunchbox tracking 119 -> 98 ms, rotation error 0.82 -> 0.77 deg).
        track_chords: a tracking update (or an ``init=`` estimate) whose hypothesis leaves its trust region across the ray
            or in depth takes a chord: the crop's logits at its pose without its turn about the ray (one network pose
            where a linearisation takes three), the slopes kept while the point they were taken at is within
            ``CHORD_REACH_STEPS`` trust steps (beyond, or turned about the ray past ``linear_trust_turn_deg``, it is
            linearised afresh). Session 16, the paired tracking run (``docs/eval/speed/s16``), both cores: lunchbox
            median 144 -> 73 ms and 186 -> 114 ms (two hours), rotation error 0.77 -> 0.74 and 0.77 -> 0.89 deg, sandwich
            60 -> 61 ms (its crop is smaller and relinearises less). Scored on its linearisation, the update's loss
            is further off G's at its pose than with fresh slopes (10% against 5% in the tracking test). The full
            searches keep fresh linearisations: chords there were no faster and lost a sandwich frame 0.7 -> 2.0 deg.
        track_threads: the most CPU threads a tracking update (or an ``init=`` estimate) runs on, torch's setting restored
            after it (0: torch's setting). An update's tensors are small: session 16's tracking run (9 updates, ground
            truth) on two threads against one, the same estimates: lunchbox (at 80 px) 77-102 ms against 31-33, the
            sandwich, rice ball and cup soup 34-38 against 33-40 ms.
        linear_trust_m: see ``linear_trust_px``.
        linear_trust_turn_deg: see ``linear_trust_px``.
        exact_fallback_below: a result of the learned decoder's linearised search whose confidence is still below this
            after the retries and the flip search is searched again from the codebook's starts, the
            first search's and each retry's until one is not doubted, with the network in every
            iteration; the lowest loss is kept (ours; 0: never). The linearised and the network's
            searches follow other paths, and one can miss a basin the other finds (a rice ball frame
            of 25, ground truth: both first searches end 120 deg off at confidence 0.48; the
            network's retry finds 0.7 deg, the linearised one does not). Below the flag
            (``confidence_min``, 0.6) it cost the corrupted sandwich masks its whole speed-up
            (median 18.5 s with the network, 19.9 s linearised: a corrupted mask leaves most poses
            under 0.6, 16 of 25 sandwich frames at 0.33-0.55 while 0.7-6.8 deg off), hence the lower bar.
            The bar falls linearly to 0 as the mask's outline roughens (:func:`roughness_weight`, the target blur's
            measure: rendered masks 0-0.07, corrupted ones 0.26-1): at 0.5 the searches with the network ran on
            a quarter of 16 corrupted sandwich masks and changed none of their estimates, at twice the time
            (session 16, paired: mean 3.17 -> 1.81 s without them, the same errors; the cup soup's never ran).
        exact_hop_deg: with the exact generator, a result is also searched again from itself turned by this many degrees
            both ways about each object axis (through the centre of mass), from ``exact_hop_level`` up, and the lower loss
            kept (0: off). Cup soup side views ended 5-12 deg off in a neighbouring basin (the learned decoder's too:
            7.5 and 13.3 deg) although the exact G's loss at the truth was a third to half of the result's at 80, 160
            and 320 px (``docs/eval/exact/s18/loss_at_truth.py``). Session 18, the same 25 ground-truth frames, one
            thread, paired (``docs/eval/exact/s18/logs/ab_cup_hops.log``), cup soup 0 / 12 / 20 deg: rotation 1.77 /
            0.51 / 0.56 -> 1.43 / 0.42 / 0.51 -> 1.17 / 0.47 / 0.47 deg, ty 1.03 -> 0.84 -> 0.64 mm, tz 1.49 -> 1.08 ->
            0.94 mm, median 2.0 -> 4.0 -> 4.0 s (its frame 11: 12.3 -> 8.1 -> 2.3 deg; a top view of its lid, 21 deg
            off, stays); sandwich 0 -> 12 deg: 0.42 / 0.54 / 0.17 -> 0.35 / 0.41 / 0.16 deg, tz 0.93 -> 0.79 mm, median
            1.03 -> 1.24 s. Not with the learned decoder: its median must stay under 0.5 s.
        exact_hop_level: see ``exact_hop_deg``.
        exact_hop_ranked: the hops are searched side by side through the linearised levels, all of them, and ranked by
            G's own render at the first of ``exact_direct_levels`` (False: pruned to the beam by the linearised levels'
            Eq. 1, which can rank them unlike the render does).
        exact_direct_levels: with the exact generator, the levels (indices) whose iterations render G itself (the soft
            rasteriser: ``exact_direct_lm``) instead of its linearised ray-cast crops; the others are
            linearised as a learned decoder's are (in the crops' probabilities: ``PoseDecoder.linear_in_probs``).
            The crops are as exact as the mesh, but the 320 px level warps the 160 px level's crop at twice its size
            (``coarser_crop_from_px``), and warped crops bias depth: rendering G there instead, with its sharp target
            (``target_blur_px``), polishes what they cannot resolve. Session 18, 25 ground-truth frames each, one
            thread, paired: rice ball (): 0.63 / 0.71 / 0.20 deg, 0.22 / 0.36 / 2.26 mm, 0.26 s median (the target
            blurred 1 px); (4,): 0.46 / 0.43 / 0.15 deg, 0.17 / 0.23 / 0.95 mm, 0.61 s. The 320 px level on its own
            finest crop, linearised, instead (no polish): rice ball tz 1.63-2.10 mm, the sandwich's rotations as
            good, the cup soup's better (0.94 / 0.32 / 0.34 against 1.17 / 0.47 / 0.47 deg, tz 0.94 mm both).
        exact_direct_iters: most iterations at each of ``exact_direct_levels`` (a 320 px render and its backward pass
            cost 24-47 ms for the sandwich, lunchbox and rice ball, 261 ms for the 408-triangle cup soup; one thread).
        exact_direct_lm: those levels take Levenberg-Marquardt steps on G's render (:meth:`CoarseToFineEstimator._lm_rendered`:
            J by forward differences, seven renders, and each step checked on one more) instead of Adam's. Adam's first
            steps move every parameter by its rate whatever its gradient: started near a minimum it can end above its
            start, and ten of them stopped short (a sandwich frame 3.2 deg off at Eq. 1 0.021 where the truth has 0.009).
            Session 19, the same 25 ground-truth frames, one thread, with ``exact_hop_ranked`` (``docs/eval/exact/s19/``),
            session 18's Adam -> this: sandwich 0.36 / 0.45 / 0.15 deg, 0.19 / 0.21 / 0.81 mm, 2.5 s -> 0.18 / 0.28 /
            0.08, 0.14 / 0.11 / 0.39, 2.5 s; rice ball 0.40 / 0.32 / 0.18, tz 0.82 -> 0.28 / 0.38 / 0.11, tz 0.81, 2.2 ->
            3.2 s; cup soup 1.14 / 0.54 / 0.57, 0.27 / 0.67 / 0.89 mm, 4.6 s -> 0.59 / 0.32 / 0.36, 0.13 / 0.35 / 1.29,
            12.8 s; lunchbox tz 0.50 -> 0.64 mm, 4.1 -> 4.9 s. The cup soup's depth is its 408-triangle generator's: from
            the truth this drifts 0.3-1.2 mm in depth (``docs/eval/exact/s19/drift_at_truth.py``).
        exact_direct_trust_px: the largest move of one of its steps, in pixels of the level (per parameter).
        exact_direct_boost_max: the most its step is lengthened, doubling after each kept step (as ``lm_boost_max``): on
            a sharp render a Gauss-Newton step moves an edge about its own softness, so unboosted the loss fell by a
            constant ~12% a step (22 iterations from 0.7 deg and 2 mm off to the truth's Eq. 1; boosted 8x, there by the
            10th and stopped at the 12th).
        seed: random seed of the initial rotations (None: fresh every call).
        bf16: run G under bfloat16 autocast where the CPU computes bf16 natively (ours; the loss
            stays float32; :func:`~c2f_pose_ros.models.precision.use_bf16`).
        area: picking area for the paper's random initial translations.
    """

    preset: str = "ours"
    num_starts: int = 20
    levels: tuple[int, ...] = (1, 2, 3, 4)
    max_iters: tuple[int, ...] = (30, 20, 15, 30, 30)
    beam: tuple[int, ...] = (12, 6, 3, 1, 1)
    codebook_size: int = 1000
    codebook_level: int = 1
    codebook_turns: int = 36
    codebook_depths: int = 1
    codebook_depth_range: float = 0.2
    lr_rot: tuple[float, ...] = (0.06, 0.03, 0.015, 0.006, 0.003)
    lr_trans: tuple[float, ...] = (0.02, 0.01, 0.005, 0.002, 0.001)
    rel_tol: float = 0.003
    patience: int = 3
    min_mask_px: int = 150
    confidence_min: float = 0.6
    silhouette_min: float = -1.0
    distance_margin_m: float = DISTANCE_MARGIN_M
    retry_face_iou: float = 0.6
    retries: int = 1
    flip_retry: bool = True
    flip_check_ratio: float = 3.0
    flip_check_level: int = 1
    flip_nudge_deg: tuple[float, ...] = (16.0, 32.0)
    moment_match: bool = True
    runner_up_ratio: float = 1.5
    ambiguity_px_frac: float = 0.01
    reject_ambiguous: bool = True
    track_levels: tuple[int, ...] = (3,)
    track_max_span_px: float = 90.0
    track_iters: int = 6
    target_blur_px: float = -1.0
    eq1_ignore_bg_prob: float = EQ1_IGNORE_BG_PROB
    linear_trust_px: tuple[float, ...] = (1.5, 1.5, 1.5, 3.0, 3.0)
    track_trust_px: float = 1.5
    finer_crop_below_px: int = 40
    coarser_crop_from_px: int = 320
    lm_levels: tuple[int, ...] = (1, 2, 3, 4)
    lm_patience: int = 2
    lm_boost_max: float = 8.0
    lm_predicted_stop: bool = True
    track_chords: bool = True
    track_threads: int = 1
    linear_trust_m: float = 0.03
    linear_trust_turn_deg: float = 10.0
    exact_fallback_below: float = 0.5
    exact_hop_deg: float = 20.0
    exact_hop_level: int = 2
    exact_hop_ranked: bool = True
    exact_direct_levels: tuple[int, ...] = (4,)
    exact_direct_iters: int = 10
    exact_direct_lm: bool = True
    exact_direct_trust_px: float = 4.0
    exact_direct_boost_max: float = 8.0
    seed: int | None = 0
    bf16: bool = True
    area: PickingArea = field(default_factory=PickingArea)

    def __post_init__(self) -> None:
        if not 0.0 <= self.eq1_ignore_bg_prob < 1.0:
            raise ValueError(f"eq1_ignore_bg_prob must be in [0, 1), got {self.eq1_ignore_bg_prob}")
        if self.preset not in ("ours", "paper"):
            raise ValueError(f"preset must be 'ours' or 'paper', got {self.preset!r}")
        if self.num_starts < 1:
            raise ValueError(f"num_starts must be >= 1, got {self.num_starts}")
        if not 0.0 <= self.exact_fallback_below <= 1.0:
            raise ValueError(f"exact_fallback_below must be in [0, 1], got {self.exact_fallback_below}")
        if isinstance(self.linear_trust_px, (int, float)):  # one value for every level
            object.__setattr__(self, "linear_trust_px", (float(self.linear_trust_px),) * 5)
        if min(self.linear_trust_px) < 0 or self.track_trust_px < 0 or self.linear_trust_m <= 0 or self.linear_trust_turn_deg <= 0:
            raise ValueError("linear_trust_px must be >= 0, linear_trust_m and linear_trust_turn_deg > 0")
        if any(len(x) != 5 for x in (self.max_iters, self.lr_rot, self.lr_trans, self.beam, self.linear_trust_px)):
            raise ValueError("max_iters, beam, lr_rot, lr_trans and linear_trust_px need one entry per decoder level (5)")
        if self.finer_crop_below_px < 0 or self.coarser_crop_from_px < 0:
            raise ValueError(f"finer_crop_below_px and coarser_crop_from_px must be >= 0, got {self.finer_crop_below_px}, {self.coarser_crop_from_px}")
        if self.codebook_turns < 1:
            raise ValueError(f"codebook_turns must be >= 1, got {self.codebook_turns}")
        if self.track_threads < 0:
            raise ValueError(f"track_threads must be >= 0, got {self.track_threads}")
        if self.lm_patience < 1 or self.lm_boost_max < 1.0 or any(not 0 <= lv < 5 for lv in self.lm_levels):
            raise ValueError(f"lm_patience must be >= 1, lm_boost_max >= 1 and lm_levels indices 0..4, got "
                             f"{self.lm_patience}, {self.lm_boost_max}, {self.lm_levels}")

    @classmethod
    def paper(cls, **overrides) -> EstimatorConfig:
        """The paper's preset (Tables I and II), with a 150-iteration safety cap per level."""
        return cls(**{"preset": "paper", "levels": (0, 1, 2, 3, 4), "max_iters": (150, 150, 150, 150, 150), "target_blur_px": 0.0,
                      "finer_crop_below_px": FINER_CROP_BELOW_PX, "coarser_crop_from_px": 0, **overrides})

    def single_level(self, level: int) -> EstimatorConfig:
        """This config optimising at ``level`` only (the paper's Table IV: one level against coarse to fine).
        The paper preset runs its own rule there (Table II's thresholds end it, 150 iterations at most);
        ours starts there with its first level's beam and the iteration caps of all its levels summed."""
        cfg = self.resolved()
        if cfg.preset == "paper":
            return replace(cfg, levels=(level,))
        beam, iters = list(cfg.beam), list(cfg.max_iters)
        beam[level] = cfg.beam[cfg.levels[0]]
        iters[level] = sum(cfg.max_iters[lv] for lv in cfg.levels)
        return replace(cfg, levels=(level,), beam=tuple(beam), max_iters=tuple(iters))

    def resolved(self) -> EstimatorConfig:
        """This config with its preset's defaults: with ``preset="paper"``, every field left at our default
        takes :meth:`paper`'s (all five levels, the iteration caps, hard labels, the decoder's most faithful
        crops), so ``EstimatorConfig(preset="paper")`` (e.g. the pose node's ``estimator.preset``) is the
        paper's preset; fields set to anything else are kept."""
        if self.preset != "paper":
            return self
        ours = EstimatorConfig()
        changed = {f.name: getattr(self, f.name) for f in fields(self) if getattr(self, f.name) != getattr(ours, f.name)}
        return EstimatorConfig.paper(**changed)


@dataclass
class EstimateResult:
    """What one estimate returns.

    Attributes:
        T_cam_obj: (4, 4) pose in the native camera, metres.
        loss: final Eq. 1 value at the finest level used.
        iou: silhouette IoU of argmax G vs the destination image at that level.
        face_iou: mean face-class IoU at that level.
        confidence: in [0, 1]; low means "do not trust": the mean face-class IoU over the faces that
            are more than slivers (:func:`pose_confidence`).
        failed: True when no reliable pose came out (no pose, confidence < ``confidence_min``, a distance outside
            the decoder's (``distance_margin_m``) or silhouette IoU < ``silhouette_min``; ``reason`` names the first of:
            the distance, the confidence, the silhouette).
        reason: why it failed ("" if not).
        has_pose: False when no pose was computed at all (e.g. an empty mask); ``T_cam_obj`` is then
            the identity and must not be used.
        runner_up: (4, 4) a distinct hypothesis with a close loss (the face-flip ambiguity), or None.
        runner_up_loss: its loss.
        ambiguous: the labels cannot tell ``T_cam_obj`` from ``runner_up``, its turn (``ambiguity_px_frac``).
        in_range: ``T_cam_obj``'s distance lies within the decoder's range (``distance_margin_m``).
        iterations: iterations per level run.
        time_s: wall time.
        loss_history: [(level_px, iteration, loss of the best hypothesis)].
        pose_history: [(level_px, iteration, q (4,), t (3,))] of the best hypothesis (Fig. 7).
    """

    T_cam_obj: np.ndarray
    loss: float
    iou: float
    face_iou: float
    confidence: float
    failed: bool
    reason: str = ""
    has_pose: bool = True
    runner_up: np.ndarray | None = None
    runner_up_loss: float | None = None
    ambiguous: bool = False
    in_range: bool = True
    iterations: dict = field(default_factory=dict)
    time_s: float = 0.0
    loss_history: list = field(default_factory=list)
    pose_history: list = field(default_factory=list)


class Target(NamedTuple):
    """The destination image at one level.

    Attributes:
        onehot: (C, N, N) float32 one-hot of the labels (blurred by ``target_blur_px`` at the finest level).
        labels: (N, N) class ids.
        box: ``(x0, y0, x1, y1)`` half-open pixel box of its foreground, grown by the blur's reach
            (None: no foreground).
    """

    onehot: torch.Tensor
    labels: np.ndarray
    box: tuple[int, int, int, int] | None


def g_counts(pred: torch.Tensor, ignore_bg_prob: float = EQ1_IGNORE_BG_PROB) -> torch.Tensor:
    """(B, N, N) bool: the pixels of G's class probabilities ``pred`` (B, C, N, N) that Eq. 1 counts whatever the
    target: G's argmax is a product class, or its background probability is below ``ignore_bg_prob``."""
    counts = pred[:, 1:].amax(dim=1) > pred[:, 0]  # argmax != 0, 5x cheaper
    if ignore_bg_prob > 0:
        counts |= pred[:, 0] < ignore_bg_prob
    return counts


def eq1_valid(pred: torch.Tensor, target: torch.Tensor, ignore_bg_prob: float = EQ1_IGNORE_BG_PROB) -> torch.Tensor:
    """(B, N, N) bool: Eq. 1's valid pixels of ``pred`` (B, C, N, N) against ``target`` (C, N, N): all but those where
    the target is background and G is too (:func:`g_counts`)."""
    return (target[None, 0] < 0.5) | g_counts(pred, ignore_bg_prob)


def eq1_loss(pred: torch.Tensor, target: torch.Tensor, ignore_bg_prob: float = EQ1_IGNORE_BG_PROB) -> torch.Tensor:
    """Eq. 1 averaged over valid pixels (:func:`eq1_valid`), per hypothesis.

    Args:
        pred: (B, C, N, N) class probabilities G(q, t).
        target: (C, N, N) one-hot destination image.
        ignore_bg_prob: see :attr:`EstimatorConfig.eq1_ignore_bg_prob` (0: the paper's rule).

    Returns:
        (B,) loss: sum over classes of squared errors, summed over the valid pixels, divided by
        the number of those pixels.
    """
    err = ((pred - target[None]) ** 2).sum(dim=1)  # (B, N, N)
    valid = eq1_valid(pred, target, ignore_bg_prob)
    return (err * valid).sum(dim=(1, 2)) / valid.sum(dim=(1, 2)).clamp_min(1)


def _centres(s: torch.Tensor) -> torch.Tensor:
    """(B, 3) object centres in the camera frame, metres, from the search's parameters ``s`` (B, 3) = (x/z, y/z, log z)."""
    z = torch.exp(s[:, 2:3])
    return torch.cat([s[:, :2] * z, z], dim=1)


def _search_params(t: torch.Tensor) -> torch.Tensor:
    """The search's parameters (B, 3) = (x/z, y/z, log z) of object centres ``t`` (B, 3) metres (:func:`_centres` inverted)."""
    return torch.cat([t[:, :2] / t[:, 2:], torch.log(t[:, 2:])], dim=1)


def outline_roughness_px(labels: np.ndarray) -> float:
    """How far, in pixels on average, the outline of ``labels``' (H, W) foreground strays from its smoothed
    self: the pixels where the silhouette and its Gaussian-smoothed (sigma 2 px) version disagree, per
    pixel of outline (0: no foreground). A segmenter's noisy outline scores high, a rendered one low."""
    fg = (np.asarray(labels) > 0).astype(np.uint8)
    if not fg.any():
        return 0.0
    smooth = cv2.GaussianBlur(fg.astype(np.float32), (0, 0), 2.0) > 0.5
    length = sum(cv2.arcLength(c, True) for c in cv2.findContours(fg, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0])
    return float((smooth != (fg > 0)).sum() / max(length, 1.0))


def learned_blur_px(target320: np.ndarray) -> float:
    """The sigma (px) a learned decoder's 320 px destination image ``target320`` (class ids) is blurred by
    (``target_blur_px`` negative): ``LEARNED_BLUR_PX`` over the outline's roughness (:func:`roughness_weight`)."""
    return LEARNED_BLUR_PX[0] + roughness_weight(target320) * (LEARNED_BLUR_PX[1] - LEARNED_BLUR_PX[0])


def blurred_onehot(onehot: np.ndarray, sigma_px: float) -> np.ndarray:
    """(C, N, N) float32 one-hot labels blurred by a Gaussian of ``sigma_px``; the channels stay a partition of unity."""
    C, H, W = onehot.shape
    return np.ascontiguousarray(cv2.GaussianBlur(onehot.transpose(1, 2, 0), (0, 0), sigma_px).reshape(H, W, C).transpose(2, 0, 1))


def roughness_weight(labels: np.ndarray) -> float:
    """Where the outline roughness (:func:`outline_roughness_px`) of ``labels`` lies between a clean mask's and a rough
    one's (``BLUR_ROUGHNESS_PX``): 0 at or below the first, 1 at or above the second, linear between."""
    return float(np.clip((outline_roughness_px(labels) - BLUR_ROUGHNESS_PX[0]) / (BLUR_ROUGHNESS_PX[1] - BLUR_ROUGHNESS_PX[0]), 0.0, 1.0))


def _ious(pred_labels: np.ndarray, target_labels: np.ndarray, num_classes: int) -> tuple[float, float]:
    from c2f_pose_ros.models.decoder_training import iou_scores

    return iou_scores(pred_labels[None], target_labels[None], num_classes)


# A face class counts in the confidence when its union covers at least this share of the product's
# pixels (and CONFIDENCE_MIN_PX): a face seen edge-on is a sliver a few pixels wide whose IoU is noise
# even at the true pose (lunchbox sides 9 px at 160 px: IoU 0-0.3 at the truth).
CONFIDENCE_MIN_SHARE = 0.03
CONFIDENCE_MIN_PX = 10


def pose_confidence(pred_labels: np.ndarray, target_labels: np.ndarray, num_classes: int) -> float:
    """Mean IoU over the face classes that are more than slivers (see ``CONFIDENCE_MIN_SHARE``).

    Measured on 25 ground-truth frames per product at the true pose and at the best of 15 face flips
    (180/+-120/+-90 deg about each axis), argmax G at 320 px: mean over all classes puts 8 of 100
    true poses under 0.6 (lunchbox 5, its minimum 0.50) and 1 flip over it; this puts no true pose
    under 0.73 and 2 flips over 0.6 (one sandwich view where the flip is a symmetry of what is seen, one
    rice-ball view where only slivers tell a 120 deg turn); all classes pooled (sum I / sum U) passed
    13 rice-ball flips, whose big front/back triangles match. Slivers still decide whether an estimate
    is searched again (``EstimatorConfig.retry_face_iou``).

    Args:
        pred_labels, target_labels: (H, W) class ids (0 = background).
    """
    fg = int(np.logical_or(pred_labels > 0, target_labels > 0).sum())
    ious, unions = class_ious(pred_labels, target_labels, num_classes)
    counted = unions >= max(CONFIDENCE_MIN_PX, CONFIDENCE_MIN_SHARE * fg)
    return float(ious[counted].mean()) if counted.any() else 0.0


def _flipped(T_cam_obj: np.ndarray, centre_obj: np.ndarray, angles_deg=(180.0, 120.0, -120.0, 90.0, -90.0),
             symmetries: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(3K, 4) quaternions and (3K, 3) translations: the pose turned by each of the K ``angles_deg`` about
    each object axis through ``centre_obj`` (the centre of mass stays where the silhouette put it), less
    the turns that are one of the product's ``symmetries`` ((S, 3, 3) object-frame rotations): those show
    the same image, so a search from them only refines the same pose again (the lunchbox, 180 deg about
    +y, which every one of its results had as a close turn: session 14, 25 ground-truth frames, both
    cores, median 1.31 -> 0.89 s; rotation errors 0.74 / 1.11 / 0.24 -> 0.85 / 1.16 / 0.23 deg, three
    frames 0.6-2.3 deg worse and one 1.7 deg better, the second refinement's luck)."""
    R, t = T_cam_obj[:3, :3], T_cam_obj[:3, 3]
    flips = [rotation_about(axis, np.radians(a)) for a in angles_deg for axis in np.eye(3)]
    if symmetries is not None and len(symmetries):
        flips = [Rf for Rf in flips if np.degrees(geodesic_angle(np.asarray(symmetries), np.broadcast_to(Rf, np.shape(symmetries)))).min() > 1.0]
    q = np.array([matrix_to_quat(R @ Rf) for Rf in flips])
    t_new = np.array([t + R @ centre_obj - R @ Rf @ centre_obj for Rf in flips])
    return q, t_new


def _nudged(T_cam_obj: np.ndarray, q_turns: np.ndarray, centre_obj: np.ndarray, nudge_deg: tuple[float, ...]) -> tuple[np.ndarray, np.ndarray]:
    """``(K (1 + 4 N), 4)`` quaternions and ``(K (1 + 4 N), 3)`` translations: each of the K turns of ``T_cam_obj``
    (:func:`_flipped`) and the turn nudged by +-each of the N ``nudge_deg`` about the two object axes across its own,
    about ``centre_obj`` as the turn is. A face flip the mask shows is seldom a turn about an object axis
    exactly: where it is one about an axis a few degrees off, the search from the exact turn settles in a
    neighbouring basin (:attr:`EstimatorConfig.flip_nudge_deg`)."""
    R = T_cam_obj[:3, :3]
    c_cam = T_cam_obj[:3, 3] + R @ centre_obj  # the centre's place, which every start keeps
    qs = []
    for q in q_turns:
        R_turn = quat_to_matrix(np.asarray(q, np.float64))
        axis = np.abs(matrix_to_rotvec(R.T @ R_turn))
        qs.append(q)
        for k in np.argsort(axis)[:2]:  # the two object axes across the turn's
            for a in nudge_deg:
                for sign in (1.0, -1.0):
                    qs.append(matrix_to_quat(R_turn @ rotation_about(np.eye(3)[k], sign * np.radians(a))))
    ts = [c_cam - quat_to_matrix(np.asarray(q, np.float64)) @ centre_obj for q in qs]
    return np.array(qs), np.array(ts)


class _Codebook(NamedTuple):
    """Precomputed starts (:meth:`CoarseToFineEstimator._codebook_starts`).

    R_allo: (K, 3, 3) allocentric rotations. tables: (K, (C + 3) S^2) float16, per entry the crop
    maps ``|P|^2 + 1``, ``A (|P|^2 + 1)``, ``A P_0`` and ``P_1..P_C-1`` (P: G's (C, S, S) crop, A: its
    argmax is a product class). fg: (K, S^2) float16, A. crop_px: S. lin: G's linearisation at every entry
    (:class:`~c2f_pose_ros.models.decoder.CropLinearization`, float16 logits and slopes), which the levels
    that warp this crop look up instead of running the network (:meth:`CoarseToFineEstimator._linearize`),
    or None; lin_step_rad: its slopes' step.
    """

    R_allo: torch.Tensor
    tables: torch.Tensor
    fg: torch.Tensor
    crop_px: int
    lin: CropLinearization | None = None
    lin_step_rad: float = 0.0


class CoarseToFineEstimator:
    """Estimates ``T_cam_obj`` from a surface-label mask with a frozen :class:`PoseDecoder`."""

    def __init__(self, decoder: PoseDecoder, config: EstimatorConfig = EstimatorConfig()) -> None:
        config = config.resolved()
        if config.silhouette_min < 0:
            config = replace(config, silhouette_min=silhouette_bar(decoder.product))
        self.G = decoder.eval().with_finer_crop_below(config.finer_crop_below_px, config.coarser_crop_from_px or None)
        for p in self.G.parameters():
            p.requires_grad_(False)
        self.cfg = config
        self.dcfg = decoder.cfg
        self.num_classes = decoder.cfg.num_classes
        self._last: np.ndarray | None = None
        self._track_lin = None  # the CropLinearization of the last tracking update: the next one starts from it
        # Mean projected area of the product at unit distance (Cauchy: surface area / 4 for a convex body).
        self._mean_area_m2 = decoder.product.mesh.area / 4.0
        self._centre_obj = decoder.product.center_of_mass_m
        self._symmetries = decoder.product.symmetry_transforms()[1:, :3, :3]  # the turns the flip searches skip
        self._bf16 = use_bf16(config.bf16)  # resolved once: only where the CPU has bf16 instructions
        exact = decoder.cfg.architecture == "exact"
        # The linearised network's step per level (radians): ``linear_trust_px`` at the product's radius, mid range.
        # 0 at a level: the network in every iteration there.
        self._linear = config.preset == "ours" and max(config.linear_trust_px) > 0 and decoder.cfg.architecture in ("crop", "exact")
        mid_m = sum(decoder.cfg.distance_range_m) / 2
        rad_per_px = [mid_m / (self.dcfg.level_camera(i).fx * decoder.product.diameter_m / 2) for i in range(len(self.dcfg.levels_px))]
        self._rad_per_px = rad_per_px
        # A tracking level where the product spans more than track_max_span_px (mean, mid range) gives way to the next coarser.
        span_px = [self.dcfg.level_camera(i).fx * decoder.product.diameter_m / mid_m for i in range(len(self.dcfg.levels_px))]
        coarser = [max([j for j in range(lv + 1) if span_px[j] <= config.track_max_span_px] or [0]) if config.track_max_span_px > 0 else lv
                   for lv in config.track_levels]
        self.track_levels: tuple[int, ...] = tuple(sorted(set(coarser)))
        self._lin_step_rad = [px * k for px, k in zip(config.linear_trust_px, rad_per_px)]
        self._hop_deg = config.exact_hop_deg if exact and config.preset == "ours" else 0.0
        self._rendered_lm = exact and config.exact_direct_lm
        # The network fallback (exact_fallback_below) is the learned decoder's: the exact generator's own render, every
        # level at >= 320 px, costs ~6 s a pass for a search's 12-20 hypotheses at 40 px.
        self._fallback = self._linear and not exact
        self._max_iters = list(config.max_iters)
        if exact and self._linear:  # the levels that render the exact generator itself (exact_direct_levels)
            for lv in config.exact_direct_levels:
                self._lin_step_rad[lv] = 0.0
                self._max_iters[lv] = config.exact_direct_iters
        # The 320 px target's blur: fixed, or (None) from each mask's outline. The soft edges of a learned decoder's and of
        # the exact generator's warped crops gain from it, the exact generator's own sharp render loses.
        top = len(decoder.cfg.levels_px) - 1
        self._target_blur_px: float | None = (
            config.target_blur_px if config.target_blur_px >= 0 else 0.0 if exact and not (self._linear and self._lin_step_rad[top] > 0) else None
        )
        self._track_step_rad = [config.track_trust_px * k for k in rad_per_px]
        use_codebook = config.preset == "ours" and config.codebook_size and decoder.cfg.architecture != "paper"
        self._codebook = self._build_codebook() if use_codebook else None
        # The first torch.optim.Adam of a process imports torch._dynamo (3 s on this CPU): here, not in
        # the first estimate a pose node answers.
        torch.optim.Adam([torch.zeros(1, requires_grad=True)])

    @torch.inference_mode()
    def _build_codebook(self) -> _Codebook:
        """G's crops of ``codebook_level`` (its own crop size) for ``codebook_size`` allocentric rotations at
        mid range, kept as the tables that score all of them against a target in one matrix product; with
        the linearised search, G's linearisation at every entry too, where a search level warps that crop."""
        if self.cfg.codebook_turns > 1:  # viewing directions; the starts' turns about the ray are scored per mask
            R = torch.tensor(viewing_rotations(self.cfg.codebook_size), dtype=torch.float32)
        else:
            R = torch.tensor(random_rotations(self.cfg.codebook_size, np.random.default_rng(12345)), dtype=torch.float32)
        near, far = self.dcfg.distance_range_m
        d = torch.full((len(R),), (near + far) / 2)
        cb_level = self.cfg.codebook_level
        # The step of the first search level that warps the codebook's crop (0: none does, or not linearised there).
        lin_step = next((self._lin_step_rad[lv] for lv in self.cfg.levels if self._linear and self.G.source_level(lv) == cb_level), 0.0)
        tables, fg, lins = [], [], []
        for i in range(0, len(R), 250):
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
                if lin_step > 0:
                    lin = self.G.linearize_crops(R[i : i + 250], d[i : i + 250], cb_level, lin_step)
                    lins.append(CropLinearization(cb_level, lin.R_allo, lin.distance_m, lin.logits.half(), lin.jacobian.half()))
                    P = self.G.crop_probs(lin.logits)
                else:
                    P = self.G.crops(R[i : i + 250], d[i : i + 250], cb_level).float()  # (k, C, S, S)
            A = g_counts(P, self.cfg.eq1_ignore_bg_prob).float()  # a valid pixel (Eq. 1) whatever the target
            n = (P**2).sum(dim=1) + 1.0
            tables.append(torch.cat([m.flatten(1) for m in (n, A * n, A * P[:, 0], P[:, 1:])], dim=1).half())
            fg.append(A.flatten(1).half())
        table = CropLinearization(cb_level, *(torch.cat(x) for x in zip(*(lin[1:5] for lin in lins)))) if lins else None
        return _Codebook(R, torch.cat(tables), torch.cat(fg), self.dcfg.crop_px[cb_level], table, lin_step)

    @torch.inference_mode()
    def _codebook_starts(self, t_init: np.ndarray, target320: np.ndarray, n: int, skip: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """(n, 4) quaternions and (n, 3) translations: the codebook rotations (each entry at each of
        ``codebook_turns`` turns about the ray) with the lowest Eq. 1 against the mask on the ray of
        ``t_init``, > 15 deg apart, each at the distance along it where it scores best (``t_init``'s own
        with the default ``codebook_depths`` 1).

        Scored in the crop camera of a centre on that ray (:func:`~c2f_pose_ros.models.warp.crop_view`),
        where every codebook crop is compared with one view of the mask: for a one-hot target T, Eq. 1's
        sum over its valid pixels is linear in T's channels, ``sum_p [T_fg (|P|^2 + 1) + T_0 A (|P|^2 + 1)
        - 2 T_0 A P_0 - 2 sum_c>0 T_c P_c]`` (A: :func:`g_counts`, G's pixels that count whatever the target), so all codebook
        entries cost one matrix product (sandwich, 1000 entries: 1.1 s -> ms). The crop camera turns
        a change of distance along the ray into a zoom of the mask's view, so with ``codebook_depths``
        > 1 the mask is seen at that many distances and each entry keeps its best (the area's depth is
        off wherever a view shows less or more than the mean projected area; measured, it helped
        the exact rice ball and cost the exact sandwich two failures: off by default).
        ``skip``: leave out the first ``skip`` distinct ones (a retry explores the next best).
        """
        cb = self._codebook
        top = len(self.dcfg.levels_px) - 1
        image = torch.from_numpy(one_hot(target320, self.num_classes))
        n_depths = self.cfg.codebook_depths
        if n_depths > 1:
            k = 1.0 + self.cfg.codebook_depth_range
            centres = np.geomspace(1.0 / k, k, n_depths)[:, None] * t_init
        else:
            centres = t_init[None]
        n_turns = self.cfg.codebook_turns
        turns = np.arange(n_turns) * (2.0 * np.pi / n_turns)
        views = torch.cat([crop_view(image, torch.tensor(c), self.dcfg.level_camera(top), cb.crop_px, self.dcfg.diameter_m, self.dcfg.fill,
                                     turn_rad=turns) for c in centres])
        loss, depth = self._codebook_losses(views).unflatten(1, (len(centres), n_turns)).min(dim=1)  # (K, turns): each at its best distance
        loss, depth = loss.flatten(), depth.flatten()  # entry e at turn k: index e * n_turns + k
        Rz = torch.tensor(np.stack([rotation_about([0.0, 0.0, 1.0], a) for a in turns]), dtype=torch.float64)
        R_ray = ray_rotation(torch.tensor(t_init[None], dtype=torch.float64))
        order = torch.argsort(loss)
        # Distinct: more than 15 deg from every one chosen, i.e. trace(R_a^T R_b) = 1 + 2 cos(angle) below the bound.
        max_trace = 1.0 + 2.0 * np.cos(np.radians(15.0))
        want = n + skip
        chosen, R_chosen = [], np.empty((want, 3, 3))  # indices into loss, and their camera-frame rotations, best first
        for lo in range(0, len(order), 512):  # the rotations of the best-scored first, 512 at a time
            idx = order[lo : lo + 512].numpy()
            R = (R_ray @ Rz[idx % n_turns] @ cb.R_allo.double()[idx // n_turns]).numpy()
            flat = R.reshape(len(R), 9)
            # Greedy in score order: a candidate is free while no chosen one is within 15 deg of it.
            free = (flat @ R_chosen[: len(chosen)].reshape(-1, 9).T < max_trace).all(axis=1) if chosen else np.ones(len(R), bool)
            close = flat @ flat.T >= max_trace  # (m, m): within 15 deg
            while len(chosen) < want and free.any():
                j = int(np.argmax(free))
                R_chosen[len(chosen)] = R[j]
                chosen.append(int(idx[j]))
                free &= ~close[j]
            if len(chosen) == want:
                break
        keep = slice(skip, len(chosen)) if len(chosen) > skip else slice(max(len(chosen) - n, 0), len(chosen))
        return matrix_to_quat(R_chosen[keep]), centres[depth[chosen[keep]].numpy()]

    def _codebook_losses(self, T: torch.Tensor) -> torch.Tensor:
        """(K,) Eq. 1 of every codebook crop against ``T`` (C, S, S), a target in the crop camera; (K, D) for
        D targets ``T`` (D, C, S, S)."""
        cb = self._codebook
        views = T.reshape(-1, *T.shape[-3:])
        t_fg = 1.0 - views[:, 0].flatten(1)  # (D, S^2)
        t_bg = views[:, 0].flatten(1)
        g = torch.cat([t_fg, t_bg, -2.0 * t_bg, -2.0 * views[:, 1:].flatten(1)], dim=1).T  # (4 S^2 + ..., D)
        err, valid = [], []
        for i in range(0, len(cb.tables), 500):
            err.append(cb.tables[i : i + 500].float() @ g)
            valid.append(cb.fg[i : i + 500].float() @ t_bg.T)
        loss = torch.cat(err) / (t_fg.sum(dim=1) + torch.cat(valid)).clamp_min(1.0)
        return loss if T.ndim == 4 else loss[:, 0]

    # ------------------------------------------------------------------ inputs
    def prepare_target(self, mask: np.ndarray, camera: PinholeCamera) -> np.ndarray:
        """The destination image at 320 px in the decoder's square view of ``camera``.

        Raises:
            ValueError: wrong mask shape/values, or a camera whose square view is not the decoder's.
        """
        mask = np.asarray(mask)
        if mask.ndim != 2 or not np.issubdtype(mask.dtype, np.integer):
            raise ValueError(f"mask must be an (H, W) integer class-id image, got {mask.shape} {mask.dtype}")
        if mask.size and mask.max() >= self.num_classes:
            raise ValueError(f"mask has class id {int(mask.max())} but the product has {self.num_classes} classes")
        top = self.dcfg.levels_px[-1]
        if (mask.shape[1], mask.shape[0]) != (camera.width, camera.height):
            raise ValueError(f"mask is {mask.shape[1]}x{mask.shape[0]} but camera_info says {camera.width}x{camera.height}")
        view = camera.square_view(top)
        ref = self.dcfg.level_camera(len(self.dcfg.levels_px) - 1)
        if not np.allclose([view.fx, view.fy, view.cx, view.cy], [ref.fx, ref.fy, ref.cx, ref.cy], rtol=0.02, atol=1.0):
            raise ValueError(
                f"the camera's {top}px square view (f={view.fx:.1f}, c=({view.cx:.1f},{view.cy:.1f})) differs from the decoder's "
                f"(f={ref.fx:.1f}, c=({ref.cx:.1f},{ref.cy:.1f})); retrain the decoder for this camera"
            )
        return square_view_image(mask.astype(np.uint8), top, "nearest")

    def _targets(self, target320: np.ndarray, levels=None) -> dict[int, Target]:
        """The destination image at ``levels`` (default: every level an estimate may use)."""
        out = {}
        if levels is None:
            levels = set(self.cfg.levels) | set(self.track_levels)  # the codebook scores target320 itself
        top = self.dcfg.levels_px[-1]
        sigma_top = self.target_blur_sigma(target320) if len(self.dcfg.levels_px) - 1 in set(levels) else 0.0
        for lv in sorted(set(levels)):
            px = self.dcfg.levels_px[lv]
            lab = downsample_labels(target320, self.num_classes, px)
            onehot = one_hot(lab, self.num_classes)
            v, u = np.nonzero(lab)
            box = (int(u.min()), int(v.min()), int(u.max()) + 1, int(v.max()) + 1) if len(u) else None
            sigma = sigma_top if px == top else 0.0
            if sigma > 0 and box is not None:
                onehot = blurred_onehot(onehot, sigma)  # the box grows by the blur's reach
                r = int(np.ceil(2 * sigma))
                box = (max(0, box[0] - r), max(0, box[1] - r), min(px, box[2] + r), min(px, box[3] + r))
            out[lv] = Target(torch.from_numpy(onehot), lab, box)
        return out

    def target_blur_sigma(self, target320: np.ndarray) -> float:
        """The sigma (px) the 320 px target ``target320`` (class ids) is blurred by (``target_blur_px``)."""
        if self._target_blur_px is not None:
            return self._target_blur_px
        return learned_blur_px(target320)

    def _window(self, t: torch.Tensor, lv: int, target: Target) -> tuple[tuple[int, int, int, int], torch.Tensor]:
        """The box of level ``lv`` that holds G's footprint for the centres ``t`` (B, 3) and the target's
        foreground, and the target's one-hot (C, h, w) inside it: Eq. 1 over it is the full image's
        Eq. 1, since every pixel outside is background in both."""
        x0, y0, x1, y1 = self.G.footprint(t, lv)
        if target.box is not None:
            bx0, by0, bx1, by1 = target.box
            x0, y0, x1, y1 = min(x0, bx0), min(y0, by0), max(x1, bx1), max(y1, by1)
        return (x0, y0, x1, y1), target.onehot[:, y0:y1, x0:x1]

    def _init_translation(self, target320: np.ndarray) -> np.ndarray:
        """Translation (3,) from the mask: centroid ray, depth from the area vs the product's mean area."""
        cam = self.dcfg.level_camera(len(self.dcfg.levels_px) - 1)
        v, u = np.nonzero(target320)
        ray = cam.pixel_rays(u.mean(), v.mean())
        z = np.sqrt(self._mean_area_m2 * cam.fx * cam.fy / max(len(u), 1))
        near, far = self.dcfg.distance_range_m
        return ray * np.clip(z, near, far)

    def _initial_rotations(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """(n, 4) well-spread rotations: farthest-point choice among 8n uniform ones."""
        pool = random_rotations(8 * n, rng)
        chosen = [0]
        d = geodesic_angle(pool, np.broadcast_to(pool[0], pool.shape))
        for _ in range(n - 1):
            k = int(np.argmax(d))
            chosen.append(k)
            d = np.minimum(d, geodesic_angle(pool, np.broadcast_to(pool[k], pool.shape)))
        return matrix_to_quat(pool[chosen])

    # ------------------------------------------------------------------ public
    def estimate(self, mask: np.ndarray, camera: PinholeCamera, track: bool = False, init: np.ndarray | None = None) -> EstimateResult:
        """Estimate the pose from a surface-label mask seen by ``camera``.

        Args:
            mask: (H, W) integer class ids at the camera's size (0 = background).
            camera: the camera of the mask.
            track: warm-start from the previous successful result (ours only; a full estimate
                when there is none).
            init: (4, 4) ``T_cam_obj`` to warm-start from instead (ours only), e.g. a prior.
        """
        t0 = time.perf_counter()
        target320 = self.prepare_target(mask, camera)
        n_fg = int((target320 > 0).sum())
        if n_fg < self.cfg.min_mask_px:
            return EstimateResult(np.eye(4), float("inf"), 0.0, 0.0, 0.0, True, f"mask has {n_fg} px (< {self.cfg.min_mask_px})",
                                  has_pose=False, time_s=time.perf_counter() - t0)
        warm = None if self.cfg.preset == "paper" else init if init is not None else self._last if track else None
        # A tracking update needs the destination image at its levels only (the others cost ~40 ms).
        targets = self._targets(target320, self.track_levels if warm is not None else None)
        if self.cfg.preset == "paper":
            res = self._estimate_paper(targets, target320)
        elif warm is not None:
            threads = torch.get_num_threads()
            if self.cfg.track_threads and self.cfg.track_threads < threads:
                torch.set_num_threads(self.cfg.track_threads)
            try:
                res = self._estimate_ours(targets, target320, warm=np.asarray(warm, dtype=np.float64))
            finally:
                torch.set_num_threads(threads)
        else:
            ours = partial(self._estimate_ours, targets, target320)
            res = ours()
            used = min(self.cfg.num_starts, self.cfg.beam[self.cfg.levels[0]])  # the starts the first level ran
            for attempt in range(1, self.cfg.retries + 1):
                if not self._doubtful(res) or self._codebook is None:
                    break
                res = self._better(res, ours(skip=attempt * used))
            # A rough outline lowers the confidence of right poses too, so the searches that a low confidence alone
            # calls for, the doubted result's 15 turns and the network fallback, hold it to bars that fall to 0 with the
            # mask's roughness (the retry above and the close turns' check, which compare losses, stay).
            clean = 1.0 - roughness_weight(target320) if self._doubtful(res) else 1.0
            if res.has_pose and self.cfg.flip_retry:
                # A doubted result's turns are searched from the codebook's level, the close turns of a trusted
                # one from the level that judged them close (the coarser levels cannot tell them apart).
                doubted = self._doubtful(res, clean)
                starts = _flipped(res.T_cam_obj, self._centre_obj, symmetries=self._symmetries) if doubted else self._close_flips(res.T_cam_obj, target320, targets)
                if starts is not None:
                    first = self.cfg.codebook_level if doubted else self.cfg.flip_check_level
                    res = self._better(res, ours(starts=starts, first_level=first))
            if res.has_pose and self._hop_deg > 0:  # the exact generator's neighbouring basins (exact_hop_deg)
                starts = _flipped(res.T_cam_obj, self._centre_obj, angles_deg=(self._hop_deg, -self._hop_deg))
                res = self._better(res, ours(starts=starts, first_level=self.cfg.exact_hop_level, side_by_side=self.cfg.exact_hop_ranked))
            if self._fallback and res.confidence < self.cfg.exact_fallback_below * clean:
                for attempt in range(self.cfg.retries + 1 if self._codebook is not None else 1):
                    again = ours(skip=attempt * used, linear=False)
                    res = self._better(res, again)
                    if not self._doubtful(again):
                        break
            if res.has_pose and not res.failed and self.cfg.ambiguity_px_frac > 0:
                self._check_ambiguity(res, targets, target320)
        res.time_s = time.perf_counter() - t0
        self._last = None if res.failed else res.T_cam_obj.copy()
        return res

    @torch.no_grad()
    def _close_flips(self, T_cam_obj: np.ndarray, target320: np.ndarray, targets: dict[int, Target]) -> tuple[np.ndarray, np.ndarray] | None:
        """The 180 deg turns of ``T_cam_obj`` (:func:`_flipped`) whose Eq. 1 at ``flip_check_level`` is below
        ``flip_check_ratio`` times its own, as ``(K, 4)`` quaternions and ``(K, 3)`` translations (None: none)."""
        if self.cfg.flip_check_ratio <= 0:
            return None
        lv = self.cfg.flip_check_level
        target = targets[lv] if lv in targets else self._targets(target320, [lv])[lv]
        q_flip, t_flip = _flipped(T_cam_obj, self._centre_obj, angles_deg=(180.0,), symmetries=self._symmetries)
        if len(q_flip) == 0:
            return None
        q = torch.tensor(np.vstack([matrix_to_quat(T_cam_obj[:3, :3])[None], q_flip]), dtype=torch.float32)
        t = torch.tensor(np.vstack([T_cam_obj[:3, 3][None], t_flip]), dtype=torch.float32)
        window, tgt = self._window(t, lv, target)
        cb = self._codebook
        if self._linear and cb is not None and cb.lin is not None and self.G.source_level(lv) == cb.lin.level:
            # The codebook's linearisations at the nearest entries: no network.
            pred = self.G.forward_linearized(self._linearize(q, _search_params(t), lv, cb.lin_step_rad), q, t, lv, window)
        else:
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
                pred = self.G(q, t, lv, window).float()
        loss = eq1_loss(pred, tgt, self.cfg.eq1_ignore_bg_prob)
        close = (loss[1:] < self.cfg.flip_check_ratio * loss[0]).numpy()
        if not close.any():
            return None
        return _nudged(T_cam_obj, q_flip[close], self._centre_obj, self.cfg.flip_nudge_deg)

    @torch.no_grad()
    def _check_ambiguity(self, res: EstimateResult, targets: dict[int, Target], target320: np.ndarray) -> None:
        """Flag ``res`` ``ambiguous`` (and ``failed`` with ``reject_ambiguous``) when one of its 180 deg turns
        (:func:`_flipped`, the product's symmetries left out) has G's labels at 160 px on all but ``ambiguity_px_frac``
        of the pixels either covers; that turn becomes the runner-up."""
        q_flip, t_flip = _flipped(res.T_cam_obj, self._centre_obj, angles_deg=(180.0,), symmetries=self._symmetries)
        if len(q_flip) == 0:
            return
        lv = 3
        target = targets[lv] if lv in targets else self._targets(target320, [lv])[lv]
        q = torch.tensor(np.vstack([matrix_to_quat(res.T_cam_obj[:3, :3])[None], q_flip]), dtype=torch.float32)
        t = torch.tensor(np.vstack([res.T_cam_obj[:3, 3][None], t_flip]), dtype=torch.float32)
        window, tgt = self._window(t, lv, target)
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
            pred = self.G(q, t, lv, window).float()
        labels = pred.max(dim=1).indices
        either = (labels[1:] > 0) | (labels[:1] > 0)
        differ = ((labels[1:] != labels[:1]) & either).sum(dim=(1, 2)) / either.sum(dim=(1, 2)).clamp_min(1)
        k = int(torch.argmin(differ))
        if float(differ[k]) > self.cfg.ambiguity_px_frac:
            return
        R = quat_to_matrix(torch.tensor(q_flip[k], dtype=torch.float64)).numpy()
        res.ambiguous = True
        res.runner_up = make_transform(R, t_flip[k])
        res.runner_up_loss = float(eq1_loss(pred[k + 1 : k + 2], tgt, self.cfg.eq1_ignore_bg_prob)[0])
        if self.cfg.reject_ambiguous:
            res.failed = True
            res.reason = (f"ambiguous: the estimate turned 180 deg shows the same labels on {100 * (1 - float(differ[k])):.1f}% "
                          "of the pixels (a view the labels cannot tell from its turn)")

    def _doubtful(self, res: EstimateResult, scale: float = 1.0) -> bool:
        """Worth searching again: flagged, outside the decoder's distances, or a face class (slivers too) matches badly
        (``retry_face_iou``); with ``scale``, against ``confidence_min`` and ``retry_face_iou`` times it."""
        return not res.has_pose or not res.in_range or res.confidence < self.cfg.confidence_min * scale or res.face_iou < self.cfg.retry_face_iou * scale

    @staticmethod
    def _better(res: EstimateResult, again: EstimateResult) -> EstimateResult:
        """The lower-loss of two attempts (one inside the decoder's distances before one outside), with the
        iterations of both."""
        iters = {k: again.iterations.get(k, 0) + res.iterations.get(k, 0) for k in {**res.iterations, **again.iterations}}
        out = again if (not again.in_range, again.loss) < (not res.in_range, res.loss) else res
        out.iterations = iters
        return out

    def reset_tracking(self) -> None:
        """Forget the previous pose (the next ``track=True`` call estimates from scratch)."""
        self._last = None
        self._track_lin = None

    # ------------------------------------------------------------------ ours
    def _estimate_ours(self, targets, target320, warm: np.ndarray | None = None, skip: int = 0,
                       starts: tuple[np.ndarray, np.ndarray] | None = None, linear: bool = True,
                       first_level: int | None = None, side_by_side: bool = False) -> EstimateResult:
        """One search. ``warm``: track from that pose; ``starts``: (K, 4) quaternions and (K, 3) translations to
        start from (levels from ``first_level`` up, by default ``codebook_level``); ``linear`` False: the
        network in every iteration even where the decoder can be linearised; ``side_by_side``: every start is
        kept through the linearised levels and the first level that renders G (``exact_direct_levels``) ranks
        them by its own Eq. 1 (see ``exact_hop_deg``)."""
        cfg = self.cfg
        linear = linear and self._linear
        chords = warm is not None and cfg.track_chords  # a tracking update's relinearisations (track_chords)
        rng = np.random.default_rng(cfg.seed)
        if starts is not None:  # placed already: from the codebook's level up (20 px cannot tell the flips apart)
            q0, t0 = starts
            first = cfg.codebook_level if first_level is None else first_level
            levels = [lv for lv in cfg.levels if lv >= first] or list(cfg.levels)
            iters = {lv: self._max_iters[lv] for lv in levels}
        elif warm is not None:
            q0 = matrix_to_quat(warm[:3, :3])[None]
            t0 = warm[:3, 3][None]
            levels = list(self.track_levels)
            iters = {lv: cfg.track_iters for lv in levels}
        else:
            t_init = self._init_translation(target320)
            if self._codebook is not None:
                q0, t0 = self._codebook_starts(t_init, target320, cfg.num_starts, skip)
            else:
                q0 = self._initial_rotations(cfg.num_starts, rng)
                t0 = np.repeat(t_init[None], len(q0), axis=0)
            levels = list(cfg.levels)
            iters = {lv: self._max_iters[lv] for lv in levels}
        q = torch.tensor(q0, dtype=torch.float32)
        s = _search_params(torch.as_tensor(t0, dtype=torch.float64)).float()
        history, poses, done_iters = [], [], {}
        loss = None
        lin = None
        rendered = [lv for lv in levels if self._linear and self._lin_step_rad[lv] == 0] if side_by_side else []
        for lv in levels:
            beam = cfg.beam[lv] if not rendered or lv >= rendered[0] else len(q)
            if loss is not None and q.shape[0] > beam:
                if rendered and lv == rendered[0]:  # ranked by G's render here, not by the linearised level below
                    loss = self._render_loss(q.detach(), s.detach(), lv, targets[lv])
                q, s, loss, kept = self._prune(q.detach(), s.detach(), loss.detach(), beam)
                lin = lin.select(kept) if lin is not None else None
            elif loss is None and q.shape[0] > cfg.beam[lv] and warm is None and starts is None:
                q, s = q[: cfg.beam[lv]], s[: cfg.beam[lv]]  # the codebook's starts come best first (given ones all run)
            # A tracking update is scored on its linearisation, so it keeps a tighter trust region than a search.
            step = self._track_step_rad[lv] if warm is not None else self._lin_step_rad[lv]
            if linear and step > 0:
                # A linearisation of the same crops carried in (the previous level's: 80 and 160 px warp one
                # crop; or the last tracking update's) is kept where the pose is inside this level's trust region.
                carried = self._track_lin if warm is not None and self._track_lin is not None else lin
                if carried is not None and carried.level == self.G.source_level(lv) and len(carried.logits) == len(q):
                    lin = self._relinearize(carried, q.detach(), s.detach(), lv, torch.arange(len(q)), step, chords)
                else:
                    lin = self._linearize(q.detach(), s.detach(), lv, step)
            else:
                lin = None
            if cfg.moment_match and lv != levels[0] and warm is None:
                s = self._match_moments(q.detach(), s.detach(), lv, targets[lv], lin)
                if lin is not None:  # a depth moved past the trust region
                    lin = self._relinearize(lin, q.detach(), s, lv, torch.arange(len(q)), step)
            if lin is not None and lv in cfg.lm_levels and self.G.source_level(lv) <= lv:  # (a finer crop is area-pooled: Adam)
                q, s, loss, lin, n_it = self._levenberg_marquardt(q.detach(), s.detach(), lv, targets[lv], lin, step, iters[lv], history, poses, chords)
                done_iters[self.dcfg.levels_px[lv]] = n_it
                continue
            if lin is None and self._rendered_lm and lv in cfg.exact_direct_levels and warm is None:
                q, s, loss, n_it = self._lm_rendered(q.detach(), s.detach(), lv, targets[lv], iters[lv], history, poses)
                done_iters[self.dcfg.levels_px[lv]] = n_it
                continue
            q = q.detach().requires_grad_(True)
            s = s.detach().requires_grad_(True)
            opt = torch.optim.Adam([{"params": [q], "lr": cfg.lr_rot[lv]}, {"params": [s], "lr": cfg.lr_trans[lv]}])
            active = torch.ones(q.shape[0], dtype=torch.bool)
            best = torch.full((q.shape[0],), float("inf"))
            stall = torch.zeros(q.shape[0], dtype=torch.long)
            loss = torch.full((q.shape[0],), float("inf"))  # each hypothesis's Eq. 1 at its current pose
            render = active.clone()
            n_it = 0
            for it in range(iters[lv]):
                # Rendered: the hypotheses still running, and those that stopped at the last iteration
                # (once more, for the loss at the pose their last step left them at); the others
                # keep their pose and loss.
                idx = torch.nonzero(render).squeeze(1)
                t = _centres(s[idx])
                window, tgt = self._window(t, lv, targets[lv])
                if lin is not None:
                    pred = self.G.forward_linearized(lin if len(idx) == len(q) else lin.select(idx), q[idx], t, lv, window)
                else:
                    with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
                        pred = self.G(q[idx], t, lv, window)
                run_loss = eq1_loss(pred.float(), tgt, self.cfg.eq1_ignore_bg_prob)
                opt.zero_grad(set_to_none=True)
                run_loss.sum().backward()
                with torch.no_grad():
                    q_prev, s_prev = q.detach().clone(), s.detach().clone()
                opt.step()
                with torch.no_grad():
                    q[~active] = q_prev[~active]
                    s[~active] = s_prev[~active]
                    q.copy_(quat_normalize(q))
                    run_loss = run_loss.detach()
                    loss[idx] = run_loss
                    # Each start stops on its own: no relative improvement of its loss for `patience` iterations.
                    improved = run_loss < best[idx] * (1.0 - cfg.rel_tol)
                    best[idx] = torch.minimum(best[idx], run_loss)
                    stall[idx] = torch.where(improved, torch.zeros_like(stall[idx]), stall[idx] + 1)
                    render = active.clone()
                    active &= stall < cfg.patience
                    if lin is not None:
                        lin = self._relinearize(lin, q.detach(), s.detach(), lv, torch.nonzero(render).squeeze(1), step, chords)
                b = int(torch.argmin(loss))
                zb = float(np.exp(float(s_prev[b, 2])))
                history.append((self.dcfg.levels_px[lv], it, float(loss[b])))
                poses.append((self.dcfg.levels_px[lv], it, q_prev[b].numpy().copy(),
                               np.array([float(s_prev[b, 0]) * zb, float(s_prev[b, 1]) * zb, zb], dtype=np.float32)))
                n_it += 1
                if not active.any():
                    break
            done_iters[self.dcfg.levels_px[lv]] = n_it
        if warm is None:
            return self._finish(q.detach(), s.detach(), levels[-1], targets, history, poses, done_iters)
        # Tracking: the result is scored on the linearised image too (exact at its point, first order within
        # its trust region), so an update whose pose stayed inside runs no network at all.
        self._track_lin = lin
        return self._finish(q.detach(), s.detach(), levels[-1], targets, history, poses, done_iters, lin)

    @torch.no_grad()
    def _lm_rendered(self, q: torch.Tensor, s: torch.Tensor, lv: int, target: Target, iters: int, history: list,
                     poses: list) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, int]:
        """Levenberg-Marquardt on Eq. 1 of G's own image at level ``lv`` (``exact_direct_lm``), for hypotheses ``q`` (B, 4),
        ``s`` (B, 3) = (x/z, y/z, log z), each on its own (``history`` follows the first, the best); returns
        ``(q, s, loss (B,), iterations)``.

        The parameters are a turn about the camera's axes (applied before ``q``) and ``s``. ``J`` comes from
        forward differences of a tenth of a pixel, the pose and its six moves rendered together, at the valid pixels
        of the pose (Eq. 1's ``r = (G - T) sqrt(valid / n_valid)``, as in :meth:`_levenberg_marquardt`). A step solves
        ``(J^T J + lambda diag(J^T J)) d = -J^T r``, times a boost, scaled into the trust region
        (``exact_direct_trust_px``), and is rendered: kept where Eq. 1 drops (lambda / 3, the boost doubled up to
        ``exact_direct_boost_max``, ``J`` built again at the new pose), else lambda x 4, the boost back to 1, and the
        step again from the same model. (A ``J`` kept for three steps, a chord, took 30 iterations where this takes 12:
        the edges it saw have moved.) A hypothesis stops after ``lm_patience`` steps in a row that gain less than
        ``rel_tol``."""
        cfg = self.cfg
        cam = self.dcfg.level_camera(lv)
        k = self._rad_per_px[lv]
        unit = torch.tensor([k, k, k, 1.0 / cam.fx, 1.0 / cam.fy, k])  # each parameter's move of one pixel
        h, trust = 0.1 * unit, cfg.exact_direct_trust_px * unit
        steps = torch.diag(h)

        def moved(q_, s_, d):
            ang = d[:, :3].norm(dim=1, keepdim=True)
            dq = torch.cat([d[:, :3] / ang.clamp_min(1e-12) * torch.sin(ang / 2), torch.cos(ang / 2)], dim=1)
            return quat_normalize(quat_multiply(dq, q_)), s_ + d[:, 3:]

        q, s = q.clone(), s.clone()
        loss = torch.zeros(len(q))
        n_max = 0
        for b in range(len(q)):
            qb, sb = q[b : b + 1], s[b : b + 1]
            lam, boost, stall = 1e-3, 1.0, 0
            model = None  # (J^T J (6, 6), J^T r (6,), Eq. 1) at the pose: r = (G - T) sqrt(valid / n_valid), J its slopes
            n_it = 0
            for it in range(iters):
                if model is None:
                    moves = [moved(qb, sb, steps[j][None]) for j in range(6)]
                    qs, ss = torch.cat([qb] + [m[0] for m in moves]), torch.cat([sb] + [m[1] for m in moves])
                    window, tgt = self._window(_centres(ss), lv, target)
                    with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
                        pred = self.G(qs, _centres(ss), lv, window).float()
                    p0 = pred[0]
                    valid = eq1_valid(p0[None], tgt, self.cfg.eq1_ignore_bg_prob)[0].float()
                    w = (valid / valid.sum().clamp_min(1)).sqrt()
                    r = ((p0 - tgt) * w).flatten()  # (C h w,)
                    J = ((pred[1:] - p0) * w / h[:, None, None, None]).flatten(1).T  # (C h w, 6)
                    model = (J.T @ J, J.T @ r, float(r @ r))
                JtJ, g, err = model
                d = -torch.linalg.solve(JtJ + torch.diag(lam * torch.diagonal(JtJ) + 1e-9), g) * boost
                d = d / float((d.abs() / trust).max().clamp_min(1.0))
                qn, sn = moved(qb, sb, d[None])
                new = float(self._render_loss(qn, sn, lv, target)[0])
                if new < err:
                    gain = (err - new) / max(err, 1e-12)
                    qb, sb, err, model = qn, sn, new, None
                    lam, boost = lam / 3.0, min(2.0 * boost, cfg.exact_direct_boost_max)
                    stall = 0 if gain >= cfg.rel_tol else stall + 1
                else:
                    lam, boost = lam * 4.0, 1.0
                    stall += 1
                n_it += 1
                if b == 0:
                    zb = float(np.exp(float(sb[0, 2])))
                    history.append((self.dcfg.levels_px[lv], it, err))
                    poses.append((self.dcfg.levels_px[lv], it, qb[0].numpy().copy(),
                                  np.array([float(sb[0, 0]) * zb, float(sb[0, 1]) * zb, zb], dtype=np.float32)))
                if stall >= cfg.lm_patience:
                    break
            q[b], s[b], loss[b] = qb[0], sb[0], err
            n_max = max(n_max, n_it)
        return q, s, loss, n_max

    @torch.no_grad()
    def _levenberg_marquardt(self, q: torch.Tensor, s: torch.Tensor, lv: int, target: Target, lin: CropLinearization, step: float,
                             iters: int, history: list, poses: list, chords: bool = False) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, CropLinearization, int]:
        """Levenberg-Marquardt on Eq. 1 through G's linearisation ``lin`` at level ``lv``, for hypotheses ``q`` (B, 4),
        ``s`` (B, 3) = (x/z, y/z, log z); returns ``(q, s, loss (B,), lin, iterations)``.

        The parameters of a hypothesis are its allocentric rotation, turned by small rotations about the crop
        camera's axes, and ``s``: the turns across the ray change the crop (its linear model), the turn about
        the ray and ``s`` only move it (the exact warp). Eq. 1 is a sum of squares, ``|r|^2`` with ``r = (G - T)
        sqrt(valid / n_valid)``, so with the valid pixels held at the current pose its Gauss-Newton model is
        ``J^T J``, ``J`` by forward differences of a twentieth of a pixel (G is bilinear in the crop, so that
        is its one-sided derivative; half a pixel biased the gradient by up to a third, measured against
        autograd), at the valid pixels only: G at the pose, the two crops turned across the ray sampled
        there, the pose's crop sampled where the four moved poses sample. A step solves ``(J^T J + lambda
        diag(J^T J)) d = -J^T r``, times a boost, scaled into the trust region (``step`` radians at the
        product's radius, as many pixels of image shift); it is kept where Eq. 1 drops (then lambda / 3, and
        the boost doubles up to ``lm_boost_max`` while the steps stay in the inner half of the region), else
        lambda x 4, the boost back to 1, and the step again from the same model. The boost is the momentum
        Gauss-Newton lacks: with the label images' large residuals its steps fall short and it settled in
        shallow minima Adam's momentum crosses (cup soup, 16 ground-truth frames, session 15). A hypothesis
        stops after ``lm_patience`` steps in a row that improve Eq. 1 by less than ``rel_tol``; one that
        leaves the trust region of ``lin`` is linearised again (:meth:`_relinearize`) and its model rebuilt.
        """
        cfg = self.cfg
        px = self.dcfg.levels_px[lv]
        S = lin.logits.shape[-1]
        cam = self.dcfg.level_camera(lv)
        k = self._rad_per_px[lv]  # radians of rotation (and of log z) that move the product's radius one pixel
        trust_px = step / k
        h = 0.05 * torch.tensor([k, k, k, 1.0 / cam.fx, 1.0 / cam.fy, k])  # forward-difference steps: a twentieth of a pixel
        turns = torch.tensor(np.stack([rotvec_to_matrix(np.eye(3)[i] * float(h[i])) for i in range(2)]), dtype=torch.float32)
        B = len(q)

        def model(R_allo, s_, idx):
            """Eq. 1 (b,), g = J^T r (b, 6) and J^T J (b, 6, 6) at hypotheses ``idx``'s poses ``(R_allo, s_)``."""
            n = len(idx)
            sub = lin if n == len(lin.logits) else lin.select(idx)
            R3 = torch.cat([R_allo, turns[0] @ R_allo, turns[1] @ R_allo])  # the two turns across the ray
            turn, b = sub.offset(R3, torch.arange(n).repeat(3))
            b = b.view(3, n, 2)
            x = sub.logits + torch.einsum("nk,nkchw->nchw", b[0], sub.jacobian)
            P = self.G.crop_probs(x)  # (n, C, S, S)
            dlogits = torch.einsum("jnk,nkchw->njchw", (b[1:] - b[:1]) / h[:2, None, None], sub.jacobian)  # (n, 2, C, S, S)
            if self.G.linear_in_probs:  # the crop's derivatives in the two turns across the ray: the slopes, unclamped
                dP = dlogits * (x > 0)[:, None]
            else:  # through the softmax: dP = P (dl - sum_c P dl)
                dP = P[:, None] * (dlogits - (P[:, None] * dlogits).sum(dim=2, keepdim=True))
            t0 = _centres(s_)
            s3 = s_.repeat(3, 1)
            for j in range(3):
                s3[j * n : (j + 1) * n, j] += h[3 + j]
            t3 = _centres(s3)
            window, tgt = self._window(torch.cat([t0, t3]), lv, target)
            _, cam_w = self.G.source(lv, window)
            # Where each pixel samples the crop: at the pose, turned about the ray, and moved by each of s's steps.
            maps = crop_maps(torch.cat([t0, t0, t3]), S, self.dcfg.diameter_m, self.dcfg.fill,
                             torch.cat([turn[:n], turn[:n] + h[2], turn[:n].repeat(3)]))
            rays = ray_grid(cam_w, t0.device)
            p0 = sample_crops(P, grid_at_rays(maps[:n], rays))  # (n, C, h, w): G at the pose
            valid = eq1_valid(p0, tgt, self.cfg.eq1_ignore_bg_prob)
            n_valid = valid.sum(dim=(1, 2)).clamp_min(1)
            loss = (((p0 - tgt[None]) ** 2).sum(dim=1) * valid).sum(dim=(1, 2)) / n_valid
            # The six derivatives at the valid pixels only (those of any hypothesis): the crop's derivatives where the
            # pose samples (the background's is minus the others' sum), and the crop where the four moved poses
            # sample, by forward differences (G is bilinear in the crop's position).
            pix = torch.nonzero(valid.any(dim=0).flatten()).squeeze(1)
            g_pix = grid_at_rays(maps, rays.flatten(0, 1)[pix]).unflatten(0, (5, n))  # (5, n, V, 2)
            C = P.shape[1]
            d_fg = F.grid_sample(dP[:, :, 1:].flatten(1, 2), g_pix[0][:, None], mode="bilinear", padding_mode="zeros", align_corners=True)
            d_fg = d_fg[:, :, 0].unflatten(1, (2, C - 1))  # (n, 2, C - 1, V)
            base = p0.flatten(2)[:, :, pix]  # (n, C, V)
            moved = (sample_crops(P, g_pix[1:].transpose(0, 1)).transpose(1, 2) - base[:, None]) / h[2:, None, None]  # (n, 4, C, V)
            w = valid.flatten(1)[:, pix] / n_valid.sqrt()[:, None]  # (n, V)
            J = (torch.cat([torch.cat([-d_fg.sum(dim=2, keepdim=True), d_fg], dim=2), moved], dim=1) * w[:, None, None]).flatten(2)  # (n, 6, C V)
            r = ((base - tgt.flatten(1)[None, :, pix]) * w[:, None]).flatten(1)  # (n, C V)
            return loss, torch.bmm(J, r[:, :, None])[:, :, 0], torch.bmm(J, J.transpose(1, 2))

        t = _centres(s)
        R = allocentric(quat_to_matrix(q.float()), t.float())
        everyone = torch.arange(B)
        loss, g, H = model(R, s, everyone)
        lam = torch.full((B,), 1e-3)
        boost = torch.ones(B)
        stall = torch.zeros(B, dtype=torch.long)
        active = torch.ones(B, dtype=torch.bool)
        n_it = 0
        best_poses = []  # (R_allo (3, 3), s (3,)) of the best hypothesis after each iteration
        for it in range(iters):
            idx = torch.nonzero(active).squeeze(1)
            Hd = H[idx].double()
            A = Hd + (lam[idx, None, None].double() * torch.diag_embed(torch.diagonal(Hd, dim1=-2, dim2=-1))) + 1e-12 * torch.eye(6, dtype=torch.float64)
            d = -torch.linalg.solve(A, g[idx].double()[..., None])[..., 0]
            if cfg.lm_predicted_stop:
                # The model's own decrease for the damped step, |r|^2 - |r + J d|^2: too small to count, the
                # hypothesis has converged on its model and stops without paying for the trial.
                gain = -(2.0 * (g[idx].double() * d).sum(dim=1) + torch.einsum("bi,bij,bj->b", d, Hd, d))
                done = gain < cfg.rel_tol * loss[idx].double()
                if done.any():
                    active[idx[done]] = False
                    idx, d = idx[~done], d[~done]
                    if len(idx) == 0:
                        break
            d = d.float() * boost[idx, None]
            # Into the trust region: the rotation and the scale at the product's radius, the centre's image shift.
            reach = torch.stack([d[:, :3].norm(dim=1) / step, d[:, 3:5].mul(torch.tensor([cam.fx, cam.fy])).norm(dim=1) / trust_px,
                                 d[:, 5].abs() / step], dim=1).amax(dim=1)
            d = d / reach.clamp_min(1.0)[:, None]
            dq = torch.cat([0.5 * d[:, :3], torch.ones(len(idx), 1)], dim=1)
            R_try = quat_to_matrix(quat_normalize(dq)) @ R[idx]
            s_try = s[idx] + d[:, 3:]
            loss_try, g_try, H_try = model(R_try, s_try, idx)
            better = loss_try < loss[idx]
            improved = loss_try < loss[idx] * (1.0 - cfg.rel_tol)
            keep = idx[better]
            R[keep], s[keep], loss[keep], g[keep], H[keep] = R_try[better], s_try[better], loss_try[better], g_try[better], H_try[better]
            lam[idx] = torch.where(better, (lam[idx] / 3.0).clamp_min(1e-6), lam[idx] * 4.0)
            boost[idx] = torch.where(better & (reach < 0.5), (boost[idx] * 2.0).clamp_max(cfg.lm_boost_max), torch.where(better, boost[idx], torch.ones_like(boost[idx])))
            stall[idx] = torch.where(improved, torch.zeros_like(stall[idx]), stall[idx] + 1)
            active &= stall < cfg.lm_patience
            n_it += 1
            if len(keep):  # those that left the trust region: linearised again, their model rebuilt
                old = lin
                lin = self._relinearize(lin, None, s, lv, keep, step, chords, R_allo=R)
                moved = keep[(lin.R_allo[keep] != old.R_allo[keep]).flatten(1).any(dim=1)]
                if len(moved):
                    loss[moved], g[moved], H[moved] = model(R[moved], s[moved], moved)
            bi = int(torch.argmin(loss))
            history.append((px, it, float(loss[bi])))
            best_poses.append((R[bi].clone(), s[bi].clone()))
            if not active.any():
                break
        if best_poses:  # the best hypothesis's pose at each iteration, converted once
            R_b, s_b = (torch.stack(x) for x in zip(*best_poses))
            t_b = _centres(s_b)
            for (lv_px, it, _), q_b, t_i in zip(history[-len(best_poses):], matrix_to_quat(ray_rotation(t_b) @ R_b).numpy(), t_b.numpy().astype(np.float32)):
                poses.append((lv_px, it, q_b, t_i))
        q = matrix_to_quat(ray_rotation(_centres(s)) @ R).float()
        return q, s, loss, lin, n_it

    @torch.no_grad()
    def _linearize(self, q: torch.Tensor, s: torch.Tensor, lv: int, step: float | None = None):
        """G's crops for level ``lv`` linearised around hypotheses ``q`` (B, 4), ``s`` (B, 3) = (x/z, y/z, log z).

        Where level ``lv`` warps the codebook's crop, with the codebook's step: the codebook's linearisation
        at the entry whose viewing direction is nearest each hypothesis's (no network; the Fibonacci
        lattice of 1000 directions puts every direction within 4.9 deg of one, inside every product's
        step there, 6.4-15 deg), counted as made at the hypothesis's distance: the codebook's crops are
        at mid range, and the distance changes only the perspective inside a crop (the warp does the
        scale)."""
        step = self._lin_step_rad[lv] if step is None else step
        t = _centres(s)
        cb = self._codebook
        if cb is not None and cb.lin is not None and step == cb.lin_step_rad and self.G.source_level(lv) == cb.lin.level:
            view = allocentric(quat_to_matrix(q.float()), t.float())[:, 2]  # the viewing ray in the object frame
            k = torch.argmax(view @ cb.lin.R_allo[:, 2].T, dim=1)
            return CropLinearization(cb.lin.level, cb.lin.R_allo[k], t.float().norm(dim=-1), cb.lin.logits[k].float(), cb.lin.jacobian[k].float())
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
            return self.G.linearize(q, t, lv, step)

    @torch.no_grad()
    def _relinearize(self, lin, q: torch.Tensor | None, s: torch.Tensor, lv: int, idx: torch.Tensor, step: float, chords: bool = False,
                     R_allo: torch.Tensor | None = None):
        """``lin`` with the hypotheses among ``idx`` that have left its trust region linearised again at their poses
        ``q`` (B, 4) (or their allocentric rotations ``R_allo`` (B, 3, 3)), ``s`` (B, 3); with ``chords``, those that
        moved across the ray or in depth (not turned about it) by chords instead."""
        if len(idx) == 0:
            return lin
        t = _centres(s[idx])
        R = allocentric(quat_to_matrix(q[idx]), t) if R_allo is None else R_allo[idx]
        turn, b = lin.offset(R, idx)
        moved = (b.norm(dim=-1) > step) | ((t.norm(dim=-1) - lin.distance_m[idx]).abs() > self.cfg.linear_trust_m)
        turned = turn.abs() > max(np.radians(self.cfg.linear_trust_turn_deg), step)
        cb = self._codebook
        if chords and not (cb is not None and cb.lin is not None and lin.level == cb.lin.level):
            # Chords: the logits at the pose without its turn about the ray, Rz(-turn) R (one network pose instead of
            # three; the pose is then the point turned, exactly), the slopes kept from where they were taken while
            # that is within CHORD_REACH_STEPS trust steps of the new point.
            c, s_ = torch.cos(turn), torch.sin(turn)
            o, z = torch.ones_like(c), torch.zeros_like(c)
            R0 = torch.stack([c, s_, z, -s_, c, z, z, z, o], dim=1).view(-1, 3, 3) @ R
            chord = moved & ~turned & (rotation_offset(R0, lin.slopes_at[idx])[1].norm(dim=-1) <= CHORD_REACH_STEPS * step)
            if chord.any():
                d0 = t[chord].norm(dim=-1)
                with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
                    logits = self.G.crop_logits(R0[chord], d0, lin.level)
                ch = idx[chord]
                lin = lin.updated(ch, CropLinearization(lin.level, R0[chord], d0, logits, lin.jacobian[ch], lin.slopes_at[ch]))
            moved = moved & ~chord
        far = moved | turned
        if not far.any():
            return lin
        q_far = q[idx[far]] if q is not None else torch.as_tensor(matrix_to_quat(ray_rotation(t[far]) @ R[far]), dtype=torch.float32)
        return lin.updated(idx[far], self._linearize(q_far, s[idx[far]], lv, step))

    @torch.no_grad()
    def _match_moments(self, q: torch.Tensor, s: torch.Tensor, lv: int, target: Target, lin=None) -> torch.Tensor:
        """``s`` (B, 3) = (x/z, y/z, log z) corrected so that G's silhouette area and centroid at level
        ``lv`` match the target's; per hypothesis only where Eq. 1 drops. ``lin``: G's linearisation
        at ``(q, s)`` to render with (``linear_trust_px``)."""
        cam = self.dcfg.level_camera(lv)

        def render(s_):
            """Eq. 1 (B,), G's image in its window, the target there and the window's corner."""
            t = _centres(s_)
            (x0, y0, x1, y1), tgt = self._window(t, lv, target)
            if lin is not None:
                pred = self.G.forward_linearized(lin, q, t, lv, (x0, y0, x1, y1))
            else:
                with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
                    pred = self.G(q, t, lv, (x0, y0, x1, y1)).float()
            return eq1_loss(pred, tgt, self.cfg.eq1_ignore_bg_prob), pred, tgt, (x0, y0)

        loss, pred, tgt, (x0, y0) = render(s)
        h, w = tgt.shape[-2:]
        v, u = torch.meshgrid(torch.arange(y0, y0 + h, dtype=torch.float32), torch.arange(x0, x0 + w, dtype=torch.float32), indexing="ij")
        fg_p, fg_t = 1.0 - pred[:, 0], 1.0 - tgt[0]
        a_p, a_t = fg_p.sum(dim=(1, 2)).clamp_min(1e-3), fg_t.sum().clamp_min(1e-3)
        cu_p, cv_p = (fg_p * u).sum(dim=(1, 2)) / a_p, (fg_p * v).sum(dim=(1, 2)) / a_p
        cu_t, cv_t = (fg_t * u).sum() / a_t, (fg_t * v).sum() / a_t
        k = torch.sqrt(a_t / a_p).clamp(0.85, 1.18)  # z_old / z_new: the image grows by k
        pu, pv = cam.fx * s[:, 0] + cam.cx, cam.fy * s[:, 1] + cam.cy  # projected centre
        new = s.clone()
        new[:, 2] = s[:, 2] - torch.log(k)
        new[:, 0] = s[:, 0] + (cu_t - (pu + (cu_p - pu) * k)) / cam.fx
        new[:, 1] = s[:, 1] + (cv_t - (pv + (cv_p - pv) * k)) / cam.fy
        better = render(new)[0] < loss
        return torch.where(better[:, None], new, s)

    @torch.no_grad()
    def _render_loss(self, q: torch.Tensor, s: torch.Tensor, lv: int, target: Target) -> torch.Tensor:
        """(B,) Eq. 1 of G's own image at level ``lv`` for hypotheses ``q`` (B, 4), ``s`` (B, 3) = (x/z, y/z, log z)."""
        t = _centres(s)
        window, tgt = self._window(t, lv, target)
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self._bf16):
            pred = self.G(q, t, lv, window)
        return eq1_loss(pred.float(), tgt, self.cfg.eq1_ignore_bg_prob)

    def _prune(self, q, s, loss, keep):
        """The ``keep`` lowest-loss hypotheses that are > 20 deg apart (fewer if not enough distinct), and their indices."""
        order = torch.argsort(loss)
        R = quat_to_matrix(q.double()).numpy()
        chosen = []
        for i in order.tolist():
            if all(np.degrees(geodesic_angle(R[i], R[j])) > 20.0 for j in chosen):
                chosen.append(i)
            if len(chosen) == keep:
                break
        idx = torch.tensor(chosen)
        return q[idx], s[idx], loss[idx], idx

    def _finish(self, q, s, lv, targets, history, poses, done_iters, lin=None) -> EstimateResult:
        with torch.no_grad():
            t = _centres(s)
        return self._result(q, t, lv, targets[lv], history, poses, done_iters, lin)

    @torch.no_grad()
    def _result(self, q, t, lv, target: Target, history, poses, done_iters, lin=None) -> EstimateResult:
        """The result of hypotheses ``(q, t)`` at level ``lv``: the lowest Eq. 1 wins (G's image, or ``lin``'s)."""
        (x0, y0, x1, y1), tgt = self._window(t, lv, target)
        pred = self.G(q, t, lv, (x0, y0, x1, y1)) if lin is None else self.G.forward_linearized(lin, q, t, lv, (x0, y0, x1, y1))
        loss = eq1_loss(pred, tgt, self.cfg.eq1_ignore_bg_prob)
        order = torch.argsort(loss).tolist()
        b = order[0]
        T = make_transform(quat_to_matrix(q[b].double()).numpy(), t[b].double().numpy())
        labels = pred[b].max(0).indices.numpy()  # (argmax over a leading dim is 8x slower here)
        sil, face = _ious(labels, target.labels[y0:y1, x0:x1], self.num_classes)
        confidence = pose_confidence(labels, target.labels[y0:y1, x0:x1], self.num_classes)
        runner, runner_loss = None, None
        for i in order[1:]:
            Ti = make_transform(quat_to_matrix(q[i].double()).numpy(), t[i].double().numpy())
            if np.degrees(geodesic_angle(T[:3, :3], Ti[:3, :3])) > 30.0 and float(loss[i]) <= self.cfg.runner_up_ratio * float(loss[b]):
                runner, runner_loss = Ti, float(loss[i])
                break
        far_off = distance_rejection(T[:3, 3], self.G.trained_distances_m, self.cfg.distance_margin_m)
        reason = far_off or (f"confidence {confidence:.2f} < {self.cfg.confidence_min}" if confidence < self.cfg.confidence_min
                             else silhouette_rejection(sil, self.cfg.silhouette_min))
        return EstimateResult(
            T_cam_obj=T,
            loss=float(loss[b]),
            iou=sil,
            face_iou=face,
            confidence=confidence,
            failed=bool(reason),
            reason=reason,
            runner_up=runner,
            runner_up_loss=runner_loss,
            in_range=not far_off,
            iterations=done_iters,
            loss_history=history,
            pose_history=poses,
        )

    # ------------------------------------------------------------------ the paper
    def _estimate_paper(self, targets, target320) -> EstimateResult:
        cfg = self.cfg
        rng = np.random.default_rng(cfg.seed)
        # The best of num_starts random poses in the picking area, by Eq. 1 at the first level.
        T0 = cfg.area.sample_free(cfg.num_starts, rng)
        q = torch.tensor(matrix_to_quat(T0[:, :3, :3]), dtype=torch.float32)
        t = torch.tensor(T0[:, :3, 3], dtype=torch.float32)
        lv0 = cfg.levels[0]
        with torch.no_grad():
            window, tgt = self._window(t, lv0, targets[lv0])
            b = int(torch.argmin(eq1_loss(self.G(q, t, lv0, window), tgt, self.cfg.eq1_ignore_bg_prob)))
        q, t = q[b : b + 1].clone(), t[b : b + 1].clone()
        history, poses, done_iters = [], [], {}
        for lv in cfg.levels:
            frozen_q = torch.zeros(4, dtype=torch.bool)
            frozen_t = torch.zeros(3, dtype=torch.bool)
            n_it = 0
            for it in range(cfg.max_iters[lv]):
                q.requires_grad_(True)
                t.requires_grad_(True)
                window, tgt = self._window(t, lv, targets[lv])
                loss = eq1_loss(self.G(q, t, lv, window), tgt, self.cfg.eq1_ignore_bg_prob)
                gq, gt = torch.autograd.grad(loss.sum(), (q, t))  # Eq. 2
                with torch.no_grad():
                    q, t, fq, ft = paper_update(q, t, gq, gt, lv, float(loss), frozen_q[None], frozen_t[None])  # Eq. 3
                    frozen_q, frozen_t = fq[0], ft[0]
                history.append((self.dcfg.levels_px[lv], it, float(loss.detach())))
                poses.append((self.dcfg.levels_px[lv], it, q[0].numpy().copy(), t[0].numpy().copy()))
                n_it += 1
                if bool(frozen_q.all() and frozen_t.all()):
                    break
            done_iters[self.dcfg.levels_px[lv]] = n_it
        return self._result(q.detach(), t.detach(), cfg.levels[-1], targets[cfg.levels[-1]], history, poses, done_iters)


def paper_update(q, t, grad_q, grad_t, level: int, loss: float, frozen_q, frozen_t):
    """One step of the paper's rule (Eq. 3 with Tables I-II); NumPy arrays or torch tensors.

    Args:
        q: (B, 4) XYZW; t: (B, 3) metres; grad_q, grad_t: their Eq. 2 gradients.
        level: level index (0..4 for 20..320 px); loss: the current Eq. 1 value.
        frozen_q: (B, 4) bool, frozen_t: (B, 3) bool: parameters already frozen.

    Returns:
        ``(q, t, frozen_q, frozen_t)``: a parameter whose gradient magnitude is below Table II's
        threshold is frozen from now on; the others step by Table I's rate; q is renormalised.
    """
    hi = loss >= 0.2
    eta_q = PAPER_ETA_Q[level][0 if hi else 1]
    eta_t = PAPER_ETA_T[level][0 if hi else 1]
    frozen_q = frozen_q | (abs(grad_q) < PAPER_THRESH[level])
    frozen_t = frozen_t | (abs(grad_t) < PAPER_THRESH[level])
    q = quat_normalize(q - eta_q * grad_q * ~frozen_q)
    t = t - eta_t * grad_t * ~frozen_t
    return q, t, frozen_q, frozen_t
