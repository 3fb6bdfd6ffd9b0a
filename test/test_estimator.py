"""The estimator with the shipped sandwich decoder on rendered targets."""

import dataclasses

import numpy as np
import pytest
import torch

from c2f_pose_ros.core.geometry import make_transform, matrix_to_quat, matrix_to_rotvec, quat_to_matrix, rotation_about
from c2f_pose_ros.core.metrics import per_axis_errors, rotation_error_deg
from c2f_pose_ros.estimation.estimator import (
    SILHOUETTE_MIN,
    CoarseToFineEstimator,
    EstimateResult,
    EstimatorConfig,
    _flipped,
    _nudged,
    distance_rejection,
    pose_confidence,
    silhouette_bar,
    silhouette_rejection,
)
from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.decoder_training import load_decoder
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer, one_hot

WEIGHTS = WEIGHTS_DIR / "sandwich_crop.pt"


@pytest.fixture(scope="module")
def decoder():
    torch.manual_seed(0)
    return load_decoder(WEIGHTS)


@pytest.fixture(scope="module")
def scene():
    p = load_product("sandwich")
    T = make_transform(rotation_about([0.3, 1.0, 0.2], 0.9), [0.015, -0.01, 0.45])
    return p, T


def test_an_outline_no_view_casts_is_flagged(decoder, scene, native_camera):
    """The silhouette gate: a result whose outline misses the mask's on more than a quarter of their union
    is flagged, whatever its faces' confidence (an occluded or mis-segmented mask fitted at a wrong depth)."""
    assert silhouette_rejection(0.9, 0.75) == ""
    assert "silhouette IoU 0.70 < 0.75" in silhouette_rejection(0.7, 0.75)
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    cfg = dict(track_levels=(3,), track_iters=3, codebook_size=0)
    res = CoarseToFineEstimator(decoder, EstimatorConfig(**cfg)).estimate(mask, native_camera, init=T)
    assert not res.failed and 0.9 < res.iou < 1.0 and res.confidence > 0.7, (res.iou, res.reason)
    strict = CoarseToFineEstimator(decoder, EstimatorConfig(**cfg, silhouette_min=0.999)).estimate(mask, native_camera, init=T)
    assert strict.failed and strict.reason.startswith("silhouette IoU") and strict.confidence > 0.7, strict.reason


def test_the_silhouette_bar_is_the_products_own_unless_set(decoder, scene, native_camera):
    """A product's product.yaml ``min_silhouette_iou`` is the estimator's bar by default (SILHOUETTE_MIN where it
    has none); an explicit ``silhouette_min`` overrides it."""
    p, T = scene
    assert silhouette_bar(dataclasses.replace(p, min_silhouette_iou=None)) == SILHOUETTE_MIN
    strict_product = load_decoder(WEIGHTS, product=dataclasses.replace(p, min_silhouette_iou=0.999))
    cfg = dict(track_levels=(3,), track_iters=3, codebook_size=0)
    assert CoarseToFineEstimator(decoder, EstimatorConfig(**cfg)).cfg.silhouette_min == silhouette_bar(p)
    est = CoarseToFineEstimator(strict_product, EstimatorConfig(**cfg))
    assert est.cfg.silhouette_min == 0.999
    res = est.estimate(LabelRenderer(p).render_labels(T, native_camera), native_camera, init=T)
    assert res.failed and "< 0.999" in res.reason, res.reason
    assert CoarseToFineEstimator(strict_product, EstimatorConfig(**cfg, silhouette_min=0.5)).cfg.silhouette_min == 0.5


def test_a_fit_outside_the_decoders_distances_is_flagged_and_ranked_last(decoder, scene, native_camera):
    """The distance gate: G is trained on 0.36-0.58 m only, so a result beyond that range (widened by
    ``distance_margin_m``) is flagged and doubted whatever its confidence, and a retry inside the range wins
    over it even at a higher loss."""
    near, far = decoder.trained_distances_m
    assert distance_rejection(np.array([0.0, 0.0, far + 0.019]), (near, far), 0.02) == ""
    assert distance_rejection(np.array([0.3, 0.0, 0.4]), (near, far), 0.02) == ""  # |t| (0.5 m), not z
    assert distance_rejection(np.array([0.0, 0.0, near - 0.021]), (near, far), 0.02).startswith("distance 0.339 m outside")
    assert "outside" in distance_rejection(np.array([0.0, 0.3, 0.55]), (near, far), 0.02)  # |t| 0.627 m
    assert distance_rejection(np.array([0.0, 0.0, 2.0]), None, 0.02) == ""  # the exact generator's: any distance
    p, T = scene
    cfg = dict(track_levels=(3,), track_iters=3, codebook_size=0)
    est = CoarseToFineEstimator(decoder, EstimatorConfig(**cfg))
    far_T = make_transform(T[:3, :3], [0.015, -0.01, far + 0.06])
    res = est.estimate(LabelRenderer(p).render_labels(far_T, native_camera), native_camera, init=far_T)
    assert res.failed and not res.in_range and res.reason.startswith("distance") and res.confidence > 0.7, res.reason
    assert est._doubtful(res)
    inside = est.estimate(LabelRenderer(p).render_labels(T, native_camera), native_camera, init=T)
    assert not inside.failed and inside.in_range and not est._doubtful(inside)
    worse_inside = EstimateResult(T, loss=2 * res.loss, iou=0.9, face_iou=0.9, confidence=0.9, failed=False)
    assert est._better(res, worse_inside) is worse_inside and est._better(worse_inside, res) is worse_inside
    off = CoarseToFineEstimator(decoder, EstimatorConfig(**cfg, distance_margin_m=float("inf")))
    assert off.estimate(LabelRenderer(p).render_labels(far_T, native_camera), native_camera, init=far_T).in_range


def test_converges_from_a_nearby_pose(decoder, scene, native_camera):
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    start = make_transform(rotation_about([1.0, 0.0, 0.5], np.radians(8.0)) @ T[:3, :3], T[:3, 3] + [0.006, -0.004, 0.015])
    cfg = EstimatorConfig(track_levels=(1, 2, 3), track_iters=15, codebook_size=0)
    res = CoarseToFineEstimator(decoder, cfg).estimate(mask, native_camera, init=start)
    before = rotation_error_deg(start, T)
    after = rotation_error_deg(res.T_cam_obj, T)
    e = per_axis_errors(res.T_cam_obj, T)
    assert after < 0.5 * before, (before, after)
    assert e["tx_mm"] < 3 and e["ty_mm"] < 3 and e["tz_mm"] < 10, e
    assert not res.failed and res.confidence > 0.7
    assert res.loss_history[-1][2] < res.loss_history[0][2]


def test_the_flip_search_turns_a_face_flipped_pose_back(decoder, scene, native_camera):
    """A flagged estimate is searched again from itself turned about each object axis through the
    centre of mass; one of those starts is the truth when the estimate is a 180 deg face flip."""
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    com = p.center_of_mass_m
    F = rotation_about([0.0, 1.0, 0.0], np.pi)
    R = T[:3, :3]
    wrong = make_transform(R @ F, T[:3, 3] + R @ com - R @ F @ com)
    q, t = _flipped(wrong, com)
    assert q.shape == (15, 4) and t.shape == (15, 3)
    centre = wrong[:3, :3] @ com + wrong[:3, 3]
    for qi, ti in zip(q, t):  # every start keeps the centre of mass where the wrong pose had it
        np.testing.assert_allclose(quat_to_matrix(qi) @ com + ti, centre, atol=1e-9)
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0))
    target320 = est.prepare_target(mask, native_camera)
    res = est._estimate_ours(est._targets(target320), target320, starts=(q, t))
    assert rotation_error_deg(res.T_cam_obj, T) < 3.0 and not res.failed


def test_the_flip_check_offers_the_truth_for_a_flip_and_nothing_for_the_truth(decoder, scene, native_camera):
    """A result 180 deg off scores its own turns above the truth's, so the check hands the truth to the
    flip search; the truth's turns score far above it on this unambiguous view, so it hands none."""
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    com = p.center_of_mass_m
    F = rotation_about([0.0, 1.0, 0.0], np.pi)
    wrong = make_transform(T[:3, :3] @ F, T[:3, 3] + T[:3, :3] @ com - T[:3, :3] @ F @ com)
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0))
    target320 = est.prepare_target(mask, native_camera)
    targets = est._targets(target320)
    assert est._close_flips(T, target320, targets) is None
    q, t = est._close_flips(wrong, target320, targets)
    assert len(q) % (1 + 4 * len(est.cfg.flip_nudge_deg)) == 0  # each close turn and its nudges
    errors = [rotation_error_deg(make_transform(quat_to_matrix(qi), ti), T) for qi, ti in zip(q, t)]
    assert min(errors) < 1e-6, errors
    assert CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0, flip_check_ratio=0))._close_flips(wrong, target320, targets) is None


def test_the_nudged_turns_reach_a_flip_about_an_axis_off_the_object_axes():
    """A mask's face flip is seldom a turn about an object axis exactly: a 180 deg turn about an axis 7 deg off y
    lies 14 deg from the exact y turn, and one of the turn's nudges (the default +-16 / +-32 deg about x and z) within
    2.5 deg.
    Every start keeps the centre of mass where the result had it."""
    rng = np.random.default_rng(4)
    com = np.array([0.0, -0.02, 0.01])
    R = quat_to_matrix(rng.normal(size=4))  # normalised there
    T = make_transform(R, np.array([0.02, -0.01, 0.55]))
    tilted = rotation_about([np.sin(np.radians(7.0)), np.cos(np.radians(7.0)), 0.0], np.pi)
    truth = make_transform(R @ tilted, T[:3, 3] + R @ com - R @ tilted @ com)
    q_turns, _ = _flipped(T, com, angles_deg=(180.0,))
    exact = [rotation_error_deg(make_transform(quat_to_matrix(q), np.zeros(3)), truth) for q in q_turns]
    assert 13.5 < min(exact) < 14.5
    assert EstimatorConfig.flip_nudge_deg == (16.0, 32.0)
    q, t = _nudged(T, q_turns[1:2], com, EstimatorConfig.flip_nudge_deg)
    assert q.shape == (9, 4) and t.shape == (9, 3)
    np.testing.assert_allclose(q[0], q_turns[1])
    centre = R @ com + T[:3, 3]
    for qi, ti in zip(q, t):
        np.testing.assert_allclose(quat_to_matrix(qi) @ com + ti, centre, atol=1e-9)
    errors = [rotation_error_deg(make_transform(quat_to_matrix(qi), ti), truth) for qi, ti in zip(q, t)]
    assert min(errors) < 2.5, errors
    # The nudges turn about the axes across the turn's, not about its own (y): each lies 16 or 32 deg from the turn.
    assert sorted(round(e) for e in (rotation_error_deg(make_transform(quat_to_matrix(qi), ti), make_transform(quat_to_matrix(q[0]), t[0]))
                                     for qi, ti in zip(q[1:], t[1:]))) == [16] * 4 + [32] * 4
    R_turn = quat_to_matrix(q[0])
    for qi in q[1:]:
        assert abs(matrix_to_rotvec(R_turn.T @ quat_to_matrix(qi))[1]) < 1e-9
    assert len(_nudged(T, q_turns, com, ())[0]) == 3  # no nudges: the turns alone


@pytest.mark.parametrize("linearized", [False, True])
def test_moment_matching_corrects_a_depth_and_position_left_off(decoder, scene, native_camera, linearized):
    """Right rotation, 8% too far and 6 mm aside: matching the silhouette's area and centroid brings both
    back, rendering with G or with its linearisation at the pose left off."""
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0))
    targets = est._targets(est.prepare_target(mask, native_camera))
    x, y, z = T[:3, 3]
    q = torch.tensor(matrix_to_quat(T[:3, :3])[None], dtype=torch.float32)
    off = torch.tensor([[x / z + 0.006 / z, y / z, np.log(z * 1.08)]], dtype=torch.float32)
    lin = est._linearize(q, off, 3) if linearized else None
    new = est._match_moments(q, off, 3, targets[3], lin)[0].double().numpy()
    assert abs(np.exp(new[2]) - z) < 0.3 * 0.08 * z
    assert abs(new[0] - x / z) * z < 0.3 * 0.006 and abs(new[1] - y / z) * z < 0.002


def test_levenberg_marquardt_converges_from_a_nearby_pose_in_fewer_iterations_than_adam(decoder, scene, native_camera):
    """4 deg and a few mm off at 160 and 320 px: Levenberg-Marquardt on the linearised decoder lands as near the truth
    as Adam's steps, at a loss no higher, in fewer iterations; the loss it reports is Eq. 1 of the linearised G
    at the pose it returns."""
    from c2f_pose_ros.estimation.estimator import eq1_loss

    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    start = make_transform(rotation_about([1.0, -0.5, 0.5], np.radians(4.0)) @ T[:3, :3], T[:3, 3] + [0.003, -0.002, 0.008])
    out = {}
    for name, lm in (("adam", ()), ("lm", (3, 4))):
        cfg = EstimatorConfig(codebook_size=0, track_levels=(3, 4), track_max_span_px=0.0, track_iters=30, track_trust_px=3.0, lm_levels=lm)
        res = CoarseToFineEstimator(decoder, cfg).estimate(mask, native_camera, init=start)
        out[name] = (rotation_error_deg(res.T_cam_obj, T), per_axis_errors(res.T_cam_obj, T), res.loss, sum(res.iterations.values()))
    (rot_a, _, loss_a, it_a), (rot_l, e_l, loss_l, it_l) = out["adam"], out["lm"]
    assert rot_l < 0.5 * rotation_error_deg(start, T) and rot_l < rot_a + 0.5, out
    assert e_l["tz_mm"] < 4 and e_l["tx_mm"] < 1.5 and e_l["ty_mm"] < 1.5, out
    assert loss_l < 1.05 * loss_a and it_l < it_a, out

    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0))
    targets = est._targets(est.prepare_target(mask, native_camera))
    q0 = torch.tensor(matrix_to_quat(start[:3, :3])[None], dtype=torch.float32)
    x, y, z = start[:3, 3]
    s0 = torch.tensor([[x / z, y / z, np.log(z)]], dtype=torch.float32)
    lin = est._linearize(q0, s0, 4, est._lin_step_rad[4])
    q, s, loss, lin, n_it = est._levenberg_marquardt(q0, s0, 4, targets[4], lin, est._lin_step_rad[4], 10, [], [])
    assert 1 <= n_it <= 10 and float(loss[0]) < 0.9 * float(est._levenberg_marquardt(q0, s0, 4, targets[4], lin, est._lin_step_rad[4], 0, [], [])[2][0])
    z = torch.exp(s[:, 2:3])
    t = torch.cat([s[:, :2] * z, z], dim=1)
    window, tgt = est._window(t, 4, targets[4])
    with torch.no_grad():
        direct = eq1_loss(est.G.forward_linearized(lin, q, t, 4, window), tgt)
    torch.testing.assert_close(loss, direct, rtol=1e-4, atol=1e-6)


def test_tracking_on_the_linearised_decoder_runs_no_network_while_the_pose_stays_in_its_trust_region(decoder, scene, native_camera, monkeypatch):
    """A tracking update starts from the last one's linearisation: at an unchanged view the second update
    runs no network pass, and its loss is the exact G's at its pose (first order). The linearised update
    lands where the network-in-every-iteration one does."""
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    start = make_transform(rotation_about([1.0, 0.0, 0.5], np.radians(3.0)) @ T[:3, :3], T[:3, 3] + [0.002, -0.001, 0.004])
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0))
    first = est.estimate(mask, native_camera, init=start)
    exact = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0, linear_trust_px=0.0)).estimate(mask, native_camera, init=start)
    adam = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0, lm_levels=())).estimate(mask, native_camera, init=start)
    assert rotation_error_deg(adam.T_cam_obj, exact.T_cam_obj) < 1.0  # Adam's steps on the linearisation and on G land together
    # Levenberg-Marquardt's (the default) lands nearer the truth than either, at a lower loss.
    assert rotation_error_deg(first.T_cam_obj, T) < min([rotation_error_deg(start, T)] + [rotation_error_deg(x.T_cam_obj, T) for x in (exact, adam)])
    assert first.loss < exact.loss
    calls = []
    forward = decoder.net.forward
    monkeypatch.setattr(decoder.net, "forward", lambda *a, **k: calls.append(1) or forward(*a, **k))
    second = est.estimate(mask, native_camera, track=True)
    assert calls == [] and not second.failed
    lv = est.track_levels[-1]

    def network_loss(res):
        q = torch.tensor(matrix_to_quat(res.T_cam_obj[:3, :3])[None], dtype=torch.float32)
        t = torch.tensor(res.T_cam_obj[None, :3, 3], dtype=torch.float32)
        return est._result(q, t, lv, est._targets(est.prepare_target(mask, native_camera))[lv], [], [], {}).loss

    # Scored on its linearisation: G's loss at its pose to first order; the chords' slopes, taken up to two trust
    # steps away, leave it further off (measured 10% here) than fresh slopes do (under 5%).
    truth = network_loss(second)
    assert abs(second.loss - truth) < 0.15 * truth + 1e-4, (second.loss, truth)
    fresh = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0, track_chords=False))
    fresh.estimate(mask, native_camera, init=start)
    again = fresh.estimate(mask, native_camera, track=True)
    truth = network_loss(again)
    assert abs(again.loss - truth) < 0.05 * truth + 1e-4, (again.loss, truth)
    calls.clear()
    est.reset_tracking()
    est.estimate(mask, native_camera, init=second.T_cam_obj)
    assert calls, "after reset_tracking the update linearises afresh"


def test_a_tracking_update_that_leaves_its_trust_region_moves_by_chords(decoder, scene, native_camera, monkeypatch):
    """Past its trust region a tracking update takes the logits at its new point from one network pose per hypothesis
    and keeps the slopes (a chord), where a fresh linearisation takes three; both follow the product."""
    p, T = scene
    renderer = LabelRenderer(p)
    moved = make_transform(rotation_about([0.2, 1.0, 0.0], np.radians(4.0)) @ T[:3, :3], T[:3, 3] + [0.002, 0.001, -0.003])
    batches, errors = {}, {}
    forward = decoder.net.forward
    for chords in (True, False):
        est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0, track_chords=chords))
        est.estimate(renderer.render_labels(T, native_camera), native_camera, init=T)
        batches[chords] = []
        monkeypatch.setattr(decoder.net, "forward", lambda R, *a, _calls=batches[chords], **k: _calls.append(len(R)) or forward(R, *a, **k))
        res = est.estimate(renderer.render_labels(moved, native_camera), native_camera, track=True)
        monkeypatch.setattr(decoder.net, "forward", forward)
        errors[chords] = rotation_error_deg(res.T_cam_obj, moved)
        assert not res.failed
    # One update from 4 deg away lands within half a degree of the decoder's own minimum (an estimate started at the
    # truth: 1.1-1.3 deg with the weights shipped so far), the chords' as near as fresh slopes'.
    own = rotation_error_deg(CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0)).estimate(
        renderer.render_labels(moved, native_camera), native_camera, init=moved).T_cam_obj, moved)
    assert errors[False] < min(own + 0.5, 2.5) and errors[True] < errors[False] + 0.5, (errors, own)
    assert batches[True] and set(batches[True]) == {1}, batches
    assert batches[False] and set(batches[False]) == {3}, batches


def test_empty_mask_fails_cleanly(decoder, native_camera):
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0))
    res = est.estimate(np.zeros((480, 640), np.uint8), native_camera)
    assert res.failed and res.confidence == 0.0 and "mask" in res.reason


def test_confidence_ignores_faces_seen_edge_on_and_drops_on_a_swapped_face():
    """A face seen edge-on (a 1 px strip) is off by a pixel even at the true pose: it must not drag the
    confidence down, while the big faces' classes swapped (a flip) must."""
    target = np.zeros((100, 100), np.uint8)
    target[20:60, 20:80] = 1  # lid, 2400 px
    target[60:80, 20:80] = 2  # long side, 1200 px
    target[80, 20:70] = 3  # short side edge-on, 50 px: with its 1 px offset, a 100 px union, under 3% of the product
    pred = target.copy()
    pred[80, 20:70], pred[81, 20:70] = 0, 3  # the strip one pixel off: its IoU is 0
    assert pose_confidence(pred, target, 4) == pytest.approx(1.0)
    swapped = pred.copy()
    swapped[target == 1], swapped[target == 2] = 2, 1
    assert pose_confidence(swapped, target, 4) < 0.3
    assert pose_confidence(np.zeros_like(target), target, 4) == 0.0


def test_another_products_mask_gives_low_confidence(decoder, native_camera):
    """A lunchbox's labels (same class ids, other shape) cannot be explained by the sandwich decoder."""
    other = load_product("lunchbox")
    T = make_transform(rotation_about([1.0, 0.0, 0.0], 0.5), [0.0, 0.0, 0.42])
    mask = LabelRenderer(other).render_labels(T, native_camera)
    cfg = EstimatorConfig(codebook_size=200, max_iters=(10, 5, 4, 3, 3), retries=0)
    res = CoarseToFineEstimator(decoder, cfg).estimate(mask, native_camera)
    assert res.confidence < 0.6 and res.failed
    # A flagged estimate is run again from the codebook's next-best starts; the lower loss is kept. (The flip
    # search and the network fallback start from whichever result that leaves, so they are off for this.)
    alone = dict(codebook_size=200, max_iters=(10, 5, 4, 3, 3), flip_retry=False, exact_fallback_below=0.0)
    first = CoarseToFineEstimator(decoder, EstimatorConfig(**alone, retries=0)).estimate(mask, native_camera)
    again = CoarseToFineEstimator(decoder, EstimatorConfig(**alone, retries=1)).estimate(mask, native_camera)
    assert sum(again.iterations.values()) > sum(first.iterations.values())
    assert again.loss <= first.loss and again.failed


def test_bad_inputs_raise_clear_errors(decoder, native_camera):
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0))
    with pytest.raises(ValueError, match="integer class-id"):
        est.estimate(np.zeros((480, 640), np.float32), native_camera)
    with pytest.raises(ValueError, match="camera_info says"):
        est.estimate(np.zeros((240, 320), np.uint8), native_camera)
    with pytest.raises(ValueError, match="class id 9"):
        est.estimate(np.full((480, 640), 9, np.uint8), native_camera)
    with pytest.raises(ValueError, match="retrain the decoder"):
        est.estimate(np.zeros((480, 640), np.uint8), native_camera.resized(640, 480).cropped(100, 0, 640, 480))


def test_paper_preset_runs_and_records_its_levels(decoder, scene, native_camera):
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    cfg = EstimatorConfig.paper(levels=(0, 1), max_iters=(8, 8, 8, 8, 8))
    res = CoarseToFineEstimator(decoder, cfg).estimate(mask, native_camera)
    assert set(res.iterations) == {20, 40} and all(0 < n <= 8 for n in res.iterations.values())
    assert np.isfinite(res.loss) and res.T_cam_obj.shape == (4, 4)


def test_the_paper_preset_named_alone_takes_the_papers_defaults(decoder):
    """``preset="paper"`` (as the pose node sets it) is the paper's preset, not ours with its update rule:
    all five levels, the caps, hard labels, the decoder's finest crops; a field set to something else stays."""
    cfg = EstimatorConfig(preset="paper", num_starts=7)
    assert cfg.resolved() == EstimatorConfig.paper(num_starts=7)
    assert cfg.resolved().levels == (0, 1, 2, 3, 4) and cfg.resolved().target_blur_px == 0.0
    assert EstimatorConfig().resolved() == EstimatorConfig()
    est = CoarseToFineEstimator(decoder, EstimatorConfig(preset="paper", codebook_size=0))
    assert est.cfg.max_iters == (150,) * 5 and est.G.source_level(1) == 2 and est.G.net is decoder.net
    assert CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0)).G.source_level(1) == 1


def test_single_level_configs_for_table_iv(decoder, scene, native_camera, tmp_path, monkeypatch):
    """``single_level``: ours at one level with its first level's beam and all its levels' iterations, the paper's
    preset at one level by its own rule; c2f_evaluate --table4 reports every level beside coarse to fine."""
    import functools

    from c2f_pose_ros.tools import evaluate

    monkeypatch.setattr(evaluate, "EstimatorConfig", functools.partial(EstimatorConfig, codebook_size=200))  # a quicker build

    ours = EstimatorConfig()
    one = ours.single_level(4)
    assert one.levels == (4,) and one.beam[4] == ours.beam[ours.levels[0]] and one.max_iters[4] == sum(ours.max_iters[lv] for lv in ours.levels)
    assert EstimatorConfig(preset="paper").single_level(0) == EstimatorConfig.paper(levels=(0,))
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    res = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=300).single_level(2)).estimate(mask, native_camera)
    assert set(res.iterations) == {80} and rotation_error_deg(res.T_cam_obj, T) < 10.0
    assert evaluate.main(["--products", "riceball", "--cases", "gt", "--frames", "1", "--table4", "--out", str(tmp_path)]) == 0
    report = (tmp_path / "report.md").read_text()
    section = report[report.index("(Table IV)"):]
    assert "ours, c2f 40-320 px" in section and all(f"ours, {px} px only" in section for px in (20, 40, 80, 160, 320))
    assert (tmp_path / "riceball_gt_ours_320px.csv").is_file()


def test_the_convergence_plot_skips_an_estimate_that_never_ran(decoder, scene, native_camera, tmp_path):
    """c2f_evaluate plots the first frame whose estimate ran: an empty mask (a segmenter that found nothing)
    leaves no history, and plotting it writes nothing instead of failing the whole run."""
    from c2f_pose_ros.tools.evaluate import convergence_plot

    p, T = scene
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0, num_starts=2))
    empty = est.estimate(np.zeros((native_camera.height, native_camera.width), np.uint8), native_camera)
    assert not empty.has_pose and not convergence_plot(empty, tmp_path / "none.png", "empty")
    assert not (tmp_path / "none.png").exists()
    ran = est.estimate(LabelRenderer(p).render_labels(T, native_camera), native_camera, init=T)
    assert convergence_plot(ran, tmp_path / "ran.png", "ran") and (tmp_path / "ran.png").stat().st_size > 0


@pytest.mark.parametrize("generator", ["learned", "exact"])
def test_the_window_around_the_product_gives_the_full_images_loss_and_gradients(decoder, native_camera, generator):
    """Eq. 1 is computed in a window (G's footprint and the target's foreground): outside it G draws
    only background, and inside it the image, the loss and its gradients are the full image's."""
    from c2f_pose_ros.core.sampling import PickingArea
    from c2f_pose_ros.estimation.estimator import eq1_loss
    from c2f_pose_ros.models.decoder import exact_decoder

    G = decoder if generator == "learned" else exact_decoder("sandwich")
    p = load_product("sandwich")
    T = PickingArea().sample_free(5, np.random.default_rng(3))
    T[4, :3, 3] = [0.17, -0.12, 0.40]  # partly outside the square view
    mask = LabelRenderer(p).render_labels(T[0], native_camera)
    est = CoarseToFineEstimator(G, EstimatorConfig(codebook_size=0))
    targets = est._targets(est.prepare_target(mask, native_camera), levels=range(5))
    for lv in range(5):
        for sel in ([1], [2], [4], [1, 3]):  # each alone, and a batch (its window is the union)
            q = torch.tensor(matrix_to_quat(T[sel, :3, :3]), dtype=torch.float32, requires_grad=True)
            t = torch.tensor(T[sel, :3, 3], dtype=torch.float32, requires_grad=True)
            full = G(q, t, lv)
            (x0, y0, x1, y1), tgt = est._window(t, lv, targets[lv])
            n = full.shape[-1]
            outside = torch.ones(n, n, dtype=torch.bool)
            outside[y0:y1, x0:x1] = False
            if sel == [1] and lv >= 2:
                assert outside.float().mean() > 0.3, (lv, (x0, y0, x1, y1))
            if outside.any():
                assert float(full.detach()[:, 1:].sum(1)[:, outside].max()) < 1e-6, (lv, sel)
            part = G(q, t, lv, (x0, y0, x1, y1))
            # (the soft rasteriser's tiles start at the window's corner: which far triangles a tile
            # considers changes, by < 1e-4)
            torch.testing.assert_close(part, full[..., y0:y1, x0:x1], atol=1e-4, rtol=1e-4)
            l_full = eq1_loss(full, targets[lv].onehot)
            l_part = eq1_loss(part, tgt)
            torch.testing.assert_close(l_part, l_full, atol=1e-6, rtol=1e-5)
            g_full = torch.autograd.grad(l_full.sum(), (q, t))
            g_part = torch.autograd.grad(l_part.sum(), (q, t))
            for a, b in zip(g_part, g_full):
                torch.testing.assert_close(a, b, atol=1e-4, rtol=5e-3)


@pytest.mark.parametrize("turns,ignore_bg_prob", [(1, 0.0), (36, 0.0), (36, 0.95)])
def test_codebook_scores_are_eq1_of_each_crop(decoder, scene, native_camera, turns, ignore_bg_prob):
    """The codebook's one matrix product gives each entry's Eq. 1 against the mask's crop view, and the
    starts it picks for a rendered mask include one near the truth, with random rotations scored as
    they are and with viewing directions scored at 36 turns about the ray (the crop view turned)."""
    from c2f_pose_ros.estimation.estimator import eq1_loss
    from c2f_pose_ros.models.warp import crop_view

    p, T_gt = scene
    # float32: under bf16 autocast (where the CPU has it) the codebook's crops are rounded to ~3 digits.
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=300, codebook_depths=5, codebook_turns=turns, bf16=False,
                                                         eq1_ignore_bg_prob=ignore_bg_prob))
    cb = est._codebook
    target = est.prepare_target(LabelRenderer(p).render_labels(T_gt, native_camera), native_camera)
    view = crop_view(torch.from_numpy(one_hot(target, p.num_classes)), torch.tensor(T_gt[:3, 3]), decoder.cfg.level_camera(4),
                     cb.crop_px, decoder.cfg.diameter_m, decoder.cfg.fill)
    binary = torch.nn.functional.one_hot(view.argmax(0), p.num_classes).permute(2, 0, 1).float()
    near, far = decoder.cfg.distance_range_m
    with torch.no_grad():
        crops = decoder.crops(cb.R_allo, torch.full((len(cb.R_allo),), (near + far) / 2), est.cfg.codebook_level)
    torch.testing.assert_close(est._codebook_losses(binary), eq1_loss(crops, binary, ignore_bg_prob), atol=2e-3, rtol=2e-3)
    q, t = est._codebook_starts(T_gt[:3, 3], target, 5)
    starts = quat_to_matrix(torch.tensor(q, dtype=torch.float64)).numpy()
    errs = [rotation_error_deg(make_transform(R, T_gt[:3, 3]), T_gt) for R in starts]
    assert min(errs) < 15.0, errs
    # Every start lies on the mask's ray, and the one nearest the truth at about its distance.
    rays = t / np.linalg.norm(t, axis=1, keepdims=True)
    np.testing.assert_allclose(rays, np.broadcast_to(T_gt[:3, 3] / np.linalg.norm(T_gt[:3, 3]), rays.shape), atol=1e-9)
    best = int(np.argmin(errs))
    assert abs(np.linalg.norm(t[best]) / np.linalg.norm(T_gt[:3, 3]) - 1.0) < 0.08, np.linalg.norm(t, axis=1)
    # D views at once give each view's scores.
    both = est._codebook_losses(torch.stack([binary, binary.flip(-1)]))
    torch.testing.assert_close(both[:, 0], est._codebook_losses(binary))
    torch.testing.assert_close(both[:, 1], est._codebook_losses(binary.flip(-1)))


def test_the_flip_searches_skip_the_turns_that_are_symmetries():
    """The lunchbox is symmetric under 180 deg about +y (through its centre of mass): that turn shows the same
    image, so neither the flip check's three 180 deg turns nor the flip search's 15 turns include it."""
    p = load_product("lunchbox")
    sym = p.symmetry_transforms()[1:, :3, :3]
    T = make_transform(rotation_about([0.3, 1.0, 0.2], 0.9), [0.015, -0.01, 0.45])
    q, t = _flipped(T, p.center_of_mass_m, angles_deg=(180.0,), symmetries=sym)
    q_all, _ = _flipped(T, p.center_of_mass_m, angles_deg=(180.0,))
    assert len(q) == 2 and len(q_all) == 3 and len(_flipped(T, p.center_of_mass_m, symmetries=sym)[0]) == 14
    turn_y = T[:3, :3] @ rotation_about([0.0, 1.0, 0.0], np.pi)
    kept = [quat_to_matrix(qi) for qi in q]
    assert all(rotation_error_deg(make_transform(R, [0, 0, 0]), make_transform(turn_y, [0, 0, 0])) > 90.0 for R in kept)
    assert any(rotation_error_deg(make_transform(quat_to_matrix(qi), [0, 0, 0]), make_transform(turn_y, [0, 0, 0])) < 1e-6 for qi in q_all)


def test_the_codebook_level_looks_its_linearisations_up(decoder):
    """Where a search level warps the codebook's crop, a linearisation is the codebook's at the entry with
    the nearest viewing direction: at an entry it is G's own there (float16), whatever the turn about the
    ray and the place in the image; a pose between entries takes the nearest one, counted at its own
    distance; other levels (and no linearised search) run the network."""
    from c2f_pose_ros.models.warp import ray_rotation

    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=200, bf16=False))  # float32, as the reference
    cb = est._codebook
    assert cb.lin is not None and cb.lin.level == est.G.source_level(1) == est.cfg.codebook_level
    assert cb.lin_step_rad == est._lin_step_rad[1] and len(cb.lin.logits) == 200
    near, far = decoder.cfg.distance_range_m
    t = torch.tensor([[0.04, -0.03, 0.0]], dtype=torch.float64)
    t[0, 2] = ((near + far) ** 2 / 4 - 0.04**2 - 0.03**2) ** 0.5  # mid range, off the optical axis
    k = 17
    R = ray_rotation(t)[0] @ torch.tensor(rotation_about([0.0, 0.0, 1.0], 0.7)) @ cb.R_allo[k].double()  # entry k turned about the ray
    q = torch.tensor(matrix_to_quat(R.numpy()), dtype=torch.float32)[None]
    s = torch.cat([t[:, :2] / t[:, 2:], t[:, 2:].log()], dim=1).float()
    lin = est._linearize(q, s, 1)
    ref = est.G.linearize_crops(cb.R_allo[k : k + 1], torch.tensor([(near + far) / 2]), cb.lin.level, cb.lin_step_rad)
    torch.testing.assert_close(lin.R_allo, cb.R_allo[k : k + 1])
    torch.testing.assert_close(lin.logits, ref.logits, atol=0.02, rtol=0.01)
    torch.testing.assert_close(lin.jacobian, ref.jacobian, atol=0.05 / cb.lin_step_rad, rtol=0.01)
    # 2 deg away across the ray and nearer: entry k still, at the pose's distance.
    R2 = R @ torch.tensor(rotation_about([1.0, 0.0, 0.0], np.radians(2.0)))
    q2 = torch.tensor(matrix_to_quat(R2.numpy()), dtype=torch.float32)[None]
    s2 = s.clone()
    s2[0, 2] -= 0.05
    lin2 = est._linearize(q2, s2, 1)
    torch.testing.assert_close(lin2.logits, lin.logits)
    torch.testing.assert_close(lin2.distance_m, torch.exp(s2[:, 2]) * torch.linalg.norm(torch.tensor([s2[0, 0], s2[0, 1], 1.0])))
    # 160 px warps its own 64 px crop: the network, at the pose itself.
    assert torch.equal(est._linearize(q, s, 3).R_allo, est.G.linearize(q, torch.cat([s[:, :2] * s[:, 2:].exp(), s[:, 2:].exp()], 1), 3, est._lin_step_rad[3]).R_allo)
    assert CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=50, linear_trust_px=0.0))._codebook.lin is None


def test_the_blurred_target_keeps_the_labels_and_gives_eq1_a_minimum_over_a_noisy_outline(decoder, native_camera):
    """``target_blur_px`` (by default with a learned decoder only): each level's target stays a partition
    of unity whose argmax is the labels away from class borders, inside its box; the paper's preset keeps
    hard labels. Against an outline moved 2 px out in some places and 2 px in at others (a segmenter's),
    the hard target's Eq. 1 is nearly flat over +-1% of depth at the true rotation, the blurred one's
    is not."""
    import cv2

    from c2f_pose_ros.estimation.estimator import eq1_loss

    p = load_product("sandwich")
    rng = np.random.default_rng(0)
    hard = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0, target_blur_px=0.0))
    blurred = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0))
    from c2f_pose_ros.models.decoder import exact_decoder

    exact = CoarseToFineEstimator(exact_decoder("sandwich"), EstimatorConfig(codebook_size=0))
    assert EstimatorConfig.paper().target_blur_px == 0.0
    ratios = []
    for view in range(3):
        T = make_transform(rotation_about(rng.normal(size=3), rng.uniform(0.3, 2.5)), [0.015, -0.01, 0.45])
        mask = LabelRenderer(p).render_labels(T, native_camera)
        fg = (mask > 0).astype(np.uint8)
        kernel = np.ones((5, 5), np.uint8)
        dil, ero = cv2.dilate(mask, kernel), cv2.erode(fg, kernel)
        side = cv2.GaussianBlur(np.random.default_rng(view).random(mask.shape).astype(np.float32), (0, 0), 4) > 0.5
        noisy = mask.copy()
        grow = (fg == 0) & (dil > 0) & side
        noisy[grow] = dil[grow]
        noisy[(fg > 0) & (ero == 0) & ~side] = 0
        target320 = hard.prepare_target(noisy, native_camera)
        clean320 = hard.prepare_target(mask, native_camera)
        assert blurred.target_blur_sigma(clean320) == 1.0 and blurred.target_blur_sigma(target320) > 1.0
        assert exact.target_blur_sigma(target320) == 0.0 and hard.target_blur_sigma(target320) == 0.0
        for lv, tg in blurred._targets(target320).items():
            oh = tg.onehot.numpy()
            np.testing.assert_allclose(oh.sum(0), 1.0, atol=1e-5)
            uniform = cv2.erode(tg.labels, np.ones((3, 3), np.uint8)) == cv2.dilate(tg.labels, np.ones((3, 3), np.uint8))
            assert (oh.argmax(0) == tg.labels)[uniform].all()
            x0, y0, x1, y1 = tg.box
            outside = np.ones(oh.shape[1:], bool)
            outside[y0:y1, x0:x1] = False
            assert (oh[0][outside] > 0.5).all(), lv  # every pixel Eq. 1 counts for the target is in the box
            np.testing.assert_array_equal(hard._targets(target320, [lv])[lv].onehot.numpy(), one_hot(tg.labels, p.num_classes))
        ds = np.linspace(-0.01, 0.01, 11)
        q = torch.tensor(np.repeat(matrix_to_quat(T[:3, :3])[None], len(ds), 0), dtype=torch.float32)
        t = torch.tensor(T[:3, 3][None] * (1 + ds[:, None]), dtype=torch.float32)
        spans = []
        for est in (hard, blurred):
            window, tgt = est._window(t, 4, est._targets(target320, [4])[4])
            with torch.no_grad():
                loss = eq1_loss(decoder(q, t, 4, window), tgt).numpy()
            spans.append(np.ptp(loss) / loss.min())
        ratios.append(spans[1] / spans[0])
    assert np.mean(ratios) > 1.5, ratios


def test_outline_roughness_tells_a_segmenters_outline_from_a_rendered_one(native_camera):
    """The blur's sigma follows the mask's outline: rendered outlines score at the blur's lower end (1 px),
    the evaluation's corrupted ones well above it; an empty mask scores 0."""
    from c2f_pose_ros.core.camera import square_view_image
    from c2f_pose_ros.core.sampling import PickingArea
    from c2f_pose_ros.estimation.estimator import BLUR_ROUGHNESS_PX, outline_roughness_px
    from c2f_pose_ros.estimation.evaluation import corrupt_labels

    rng = np.random.default_rng(5)
    for name in ("sandwich", "riceball"):
        p = load_product(name)
        for T in PickingArea().sample_free(4, rng):
            mask = LabelRenderer(p).render_labels(T, native_camera)
            clean = outline_roughness_px(square_view_image(mask, 320, "nearest"))
            rough = outline_roughness_px(square_view_image(corrupt_labels(mask, p.num_classes, rng), 320, "nearest"))
            lo, hi = BLUR_ROUGHNESS_PX
            # sigma: at most a fifth of the way from 1 px to 2 px for a rendered outline, past a third for a corrupted one
            assert clean < lo + 0.2 * (hi - lo) and rough > lo + 0.33 * (hi - lo), (name, clean, rough)
    assert outline_roughness_px(np.zeros((320, 320), np.uint8)) == 0.0


def test_the_network_fallback_skips_masks_whose_rough_outline_lowers_every_confidence(decoder, native_camera, monkeypatch):
    """An estimate whose confidence stays low is searched again with the network in every iteration, unless the mask's
    outline is rough (a segmenter's noise lowers the confidence of right poses too): the bar falls to 0 with it."""
    import cv2

    from c2f_pose_ros.estimation.estimator import roughness_weight

    other = load_product("lunchbox")  # another product's labels: no pose of the sandwich explains them
    mask = LabelRenderer(other).render_labels(make_transform(rotation_about([1.0, 0.0, 0.0], 0.5), [0.0, 0.0, 0.42]), native_camera)
    fg = (mask > 0).astype(np.uint8)
    band = (cv2.dilate(fg, np.ones((7, 7), np.uint8)) - cv2.erode(fg, np.ones((7, 7), np.uint8))) > 0
    rough = mask.copy()
    flip = band & (np.random.default_rng(0).random(mask.shape) < 0.5)
    rough[flip] = np.where(mask[flip] > 0, 0, 1)  # the outline's band speckled
    cfg = EstimatorConfig(codebook_size=100, num_starts=2, levels=(1, 2), max_iters=(4, 3, 2, 2, 2), retries=0, flip_retry=False)
    est = CoarseToFineEstimator(decoder, cfg)
    assert roughness_weight(est.prepare_target(mask, native_camera)) == 0.0
    assert roughness_weight(est.prepare_target(rough, native_camera)) == 1.0
    searches = []
    search = est._estimate_ours
    monkeypatch.setattr(est, "_estimate_ours", lambda *a, **k: searches.append(k.get("linear", True)) or search(*a, **k))
    for m, fallback in ((mask, True), (rough, False)):
        searches.clear()
        res = est.estimate(m, native_camera)
        assert res.confidence < cfg.exact_fallback_below and res.failed
        assert (False in searches) == fallback, (fallback, searches)


def test_a_tracking_update_runs_on_track_threads_and_restores_torchs(decoder, scene, native_camera, monkeypatch):
    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    est = CoarseToFineEstimator(decoder, EstimatorConfig(codebook_size=0, track_threads=1))
    seen = []
    search = est._estimate_ours
    monkeypatch.setattr(est, "_estimate_ours", lambda *a, **k: seen.append(torch.get_num_threads()) or search(*a, **k))
    before = torch.get_num_threads()
    torch.set_num_threads(2)
    try:
        res = est.estimate(mask, native_camera, init=T)
        assert seen == [1] and torch.get_num_threads() == 2 and not res.failed
    finally:
        torch.set_num_threads(before)


def test_the_exact_generator_searches_its_linearised_crops_and_renders_itself_at_320_px(scene, native_camera, monkeypatch):
    """With the exact generator the search runs on linearisations of its ray-cast crops, as with a learned decoder,
    and only the 320 px level (``exact_direct_levels``) iterates on G's own render (Levenberg-Marquardt, seven poses a
    model), against the sharp target; the 160 px render is the ambiguity check's, once; the estimate is as exact as
    the mesh (ground-truth mask)."""
    from c2f_pose_ros.models.decoder import PoseDecoder, exact_decoder

    p, T = scene
    mask = LabelRenderer(p).render_labels(T, native_camera)
    est = CoarseToFineEstimator(exact_decoder(p), EstimatorConfig())
    assert est._lin_step_rad[4] == 0 and min(est._lin_step_rad[1:4]) > 0 and est._hop_deg > 0
    assert not est._fallback  # its own render of a search's hypotheses at every level would take seconds a pass
    assert est.target_blur_sigma(est.prepare_target(mask, native_camera)) == 0.0
    rendered = []
    forward = PoseDecoder.forward

    def spy(self, q, t, level, window=None):
        rendered.append((level, len(q)))
        return forward(self, q, t, level, window)

    monkeypatch.setattr(PoseDecoder, "forward", spy)
    res = est.estimate(mask, native_camera)
    e = per_axis_errors(res.T_cam_obj, T)
    assert rotation_error_deg(res.T_cam_obj, T) < 1.0 and max(e["tx_mm"], e["ty_mm"]) < 1.0 and e["tz_mm"] < 1.5, e
    levels = [lv for lv, _ in rendered]
    assert set(levels) == {3, 4} and levels.count(3) == 1, sorted(rendered)
    assert sum(n == 7 for lv, n in rendered if lv == 4) >= 2, rendered  # LM's models: the pose and its six moves
    assert res.iterations[320] <= est.cfg.exact_direct_iters * 4  # the search, a hop search and at most a retry and turns
