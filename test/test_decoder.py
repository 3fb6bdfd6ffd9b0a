"""The pose decoder: shapes, gradients, the exact warp, checkpoints, resume, and learning."""


from dataclasses import replace

import numpy as np
import pytest
import torch

from c2f_pose_ros.core.geometry import make_transform, matrix_to_quat, quat_to_matrix, rotation_about
from c2f_pose_ros.models.decoder import CropDecoder, DecoderConfig, PoseDecoder, crop_label_renders, downsample_labels, half_turn_features
from c2f_pose_ros.models.decoder_training import (
    DecoderData,
    TrainConfig,
    check_grow_at,
    class_balance_weights,
    crop_sides,
    decoder_config_for,
    grown_level,
    iou_scores,
    level_loss,
    load_decoder,
    model_outputs,
    train_decoder,
)
from c2f_pose_ros.models.warp import allocentric, crop_camera, crop_view, egocentric, ray_rotation, warp_crops
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer, one_hot

TINY = {"channels": (32, 16, 16, 8, 8, 4), "fc_dim": 64}


def _tiny(product, architecture="crop"):
    return decoder_config_for(product, architecture, **TINY)


@pytest.mark.parametrize("architecture", ["crop", "paper"])
def test_output_shapes_ranges_and_gradients(architecture):
    p = load_product("sandwich")
    model = PoseDecoder(_tiny(p, architecture))
    q = torch.tensor([[0.1, 0.2, 0.3, 0.9], [0.0, 0.0, 0.0, -1.0]], requires_grad=True)
    t = torch.tensor([[0.01, -0.02, 0.45], [0.0, 0.0, 0.5]], requires_grad=True)
    for level, n in enumerate(model.cfg.levels_px):
        out = model(q, t, level)
        assert out.shape == (2, p.num_classes, n, n)
        assert out.min() >= 0 and torch.allclose(out.sum(1), torch.ones(2, n, n), atol=1e-4)
        gq, gt = torch.autograd.grad(out[:, 1:].sum(), (q, t))
        assert torch.isfinite(gq).all() and torch.isfinite(gt).all()
        assert gq.abs().sum() > 0 and gt.abs().sum() > 0
    with pytest.raises(ValueError, match=r"\(B, 4\)"):
        model(q[0], t, 0)


def test_q_and_minus_q_give_one_image():
    model = PoseDecoder(_tiny(load_product("riceball")))
    q = torch.tensor([[0.3, -0.2, 0.5, 0.78]])
    t = torch.tensor([[0.02, 0.01, 0.44]])
    torch.testing.assert_close(model(q, t, 2), model(-q, t, 2))


def test_a_half_turn_symmetric_product_gets_an_input_blind_to_exactly_that_turn(rng):
    """The lunchbox looks the same turned 180 deg about its +y axis: its crop decoder's input is invariant under
    that turn and no other, so its images are exactly symmetric; a product without the symmetry keeps the matrix."""
    box = load_product("lunchbox")
    S = torch.as_tensor(box.symmetry_transforms()[1][:3, :3], dtype=torch.float32)
    assert _tiny(box).half_turn_axis == (0.0, 1.0, 0.0) and _tiny(load_product("sandwich")).half_turn_axis == ()
    R = quat_to_matrix(torch.as_tensor(rng.normal(size=(64, 4)), dtype=torch.float32))
    axis = _tiny(box).half_turn_axis
    torch.testing.assert_close(half_turn_features(R, axis), half_turn_features(R @ S, axis))
    # Any other turn changes the features: R and R Q, Q a turn of 1..179 deg about a random axis, or 180 deg about x.
    Q = torch.as_tensor(np.stack([rotation_about(rng.normal(size=3), np.radians(rng.uniform(1, 179))) for _ in range(64)]), dtype=torch.float32)
    Q[0] = torch.as_tensor(rotation_about([1.0, 0.0, 0.0], np.pi))
    assert (half_turn_features(R, axis) - half_turn_features(R @ Q, axis)).abs().amax(-1).min() > 1e-3
    model = PoseDecoder(_tiny(box)).eval()
    q, t = torch.tensor([[0.3, -0.2, 0.5, 0.78]]), torch.tensor([[0.02, 0.01, 0.44]])
    Rq = quat_to_matrix(q)
    q_turned = torch.as_tensor(matrix_to_quat((Rq @ S).numpy()), dtype=torch.float32)
    q_other = torch.as_tensor(matrix_to_quat((Rq @ Q[0]).numpy()), dtype=torch.float32)
    torch.testing.assert_close(model(q, t, 3), model(q_turned, t, 3))
    assert (model(q, t, 3) - model(q_other, t, 3)).abs().max() > 1e-4
    plain = PoseDecoder(DecoderConfig.from_dict({**_tiny(box).to_dict(), "half_turn_axis": []})).eval()
    assert (plain(q, t, 3) - plain(q_turned, t, 3)).abs().max() > 1e-4
    # Configs saved before the field existed load as the matrix input.
    old = _tiny(box).to_dict()
    del old["half_turn_axis"]
    assert DecoderConfig.from_dict(old).half_turn_axis == ()
    with pytest.raises(ValueError, match="half_turn_axis"):
        DecoderConfig(product="x", num_classes=3, half_turn_axis=(0.0, 0.0, 0.0))


def test_ray_rotation_and_allocentric_roundtrip(rng):
    t = torch.tensor(np.column_stack([rng.uniform(-0.2, 0.2, 20), rng.uniform(-0.2, 0.2, 20), rng.uniform(0.3, 0.8, 20)]))
    Rr = ray_rotation(t)
    torch.testing.assert_close(Rr @ torch.tensor([0.0, 0.0, 1.0], dtype=torch.float64), t / t.norm(dim=-1, keepdim=True))
    torch.testing.assert_close(Rr.transpose(-1, -2) @ Rr, torch.eye(3, dtype=torch.float64).expand(20, 3, 3))
    R = torch.tensor(np.stack([rotation_about(rng.normal(size=3), rng.uniform(0, 3)) for _ in range(20)]))
    np.testing.assert_allclose(egocentric(allocentric(R, t).numpy(), t.numpy()), R.numpy(), atol=1e-12)


@pytest.mark.parametrize("name", ["sandwich", "lunchbox"])
def test_warp_is_exact_against_the_renderer_for_translations(name):
    """One rendered crop at fixed allocentric rotation, warped to several translations, matches rendering there."""
    p = load_product(name)
    cfg = decoder_config_for(p)
    r = LabelRenderer(p)
    R_allo = rotation_about([0.4, 1.0, 0.2], 1.1)
    for t in ([0.0, 0.0, 0.45], [0.05, -0.04, 0.40], [-0.06, 0.05, 0.55]):
        t = np.array(t)
        d = np.linalg.norm(t)
        crop = r.render_labels(make_transform(R_allo, [0, 0, d]), crop_camera(d, 4 * cfg.crop_px[-1], cfg.diameter_m, cfg.fill))
        crop_oh = torch.nn.functional.avg_pool2d(torch.from_numpy(one_hot(crop, p.num_classes))[None], 4)
        R = egocentric(R_allo, t)[0]
        cam = cfg.level_camera(4)
        warped = warp_crops(crop_oh, torch.tensor(t[None], dtype=torch.float32), cam, cfg.diameter_m, cfg.fill).argmax(1)[0].numpy()
        truth = r.render_labels(make_transform(R, t), cam)
        sil, face = iou_scores(warped[None], truth[None], p.num_classes)
        assert sil > 0.985 and face > 0.97, (t, sil, face)


def test_a_turned_crop_is_the_crop_of_the_product_turned_about_the_viewing_ray(monkeypatch):
    """warp_crops(crops(R_allo), turn) is warp_crops(crops(Rz(turn) R_allo)): exact crops of the mesh (unblurred)."""
    from c2f_pose_ros.models import decoder as decoder_module
    from c2f_pose_ros.models.decoder import exact_decoder

    monkeypatch.setattr(decoder_module, "EXACT_CROP_BLUR_PX", 0.0)
    G = exact_decoder("sandwich")
    R_allo = rotation_about([0.4, 1.0, 0.2], 1.1)
    t = torch.tensor([[0.03, -0.02, 0.45]])
    cam = G.cfg.level_camera(3)
    d = t.norm(dim=-1)
    for turn in (0.3, -1.2, 2.5):
        turned = torch.tensor((rotation_about([0, 0, 1], turn) @ R_allo)[None], dtype=torch.float32)
        a = warp_crops(G.crops(torch.tensor(R_allo[None], dtype=torch.float32), d, 3), t, cam, G.cfg.diameter_m, G.cfg.fill, torch.tensor([turn]))
        b = warp_crops(G.crops(turned, d, 3), t, cam, G.cfg.diameter_m, G.cfg.fill)
        sil, face = iou_scores(a.argmax(1).numpy(), b.argmax(1).numpy(), G.cfg.num_classes)
        assert sil > 0.985 and face > 0.97, (turn, sil, face)  # 2x ray-cast crops, resampled by the turn


def test_the_linearised_decoder_is_exact_at_its_point_and_first_order_near_it(rng):
    """forward_linearized: G itself at the linearisation point; nearby (a turn about the viewing ray
    and out of it, a step in depth) closer to G than G at the old pose; gradients flow to q and t;
    CropLinearization.offset recovers the turn and the rest."""
    from c2f_pose_ros.core.geometry import matrix_to_quat
    from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR

    G = load_decoder(WEIGHTS_DIR / "riceball_crop.pt")
    R = rotation_about([0.3, -1.0, 0.4], 2.0)
    q = torch.tensor(matrix_to_quat(R)[None], dtype=torch.float32)
    t = torch.tensor([[0.02, -0.01, 0.45]])
    step = 0.03
    for level in (2, 4):
        lin = G.linearize(q, t, level, step)
        assert lin.level == G.source_level(level) and lin.jacobian.shape[1] == 2
        w = G.footprint(t, level)
        with torch.no_grad():
            torch.testing.assert_close(G.forward_linearized(lin, q, t, level, w), G(q, t, level, w), atol=1e-5, rtol=0)
        Rr = ray_rotation(t.double())[0].numpy()
        for _ in range(3):
            b = rng.normal(size=2)
            b = b / np.linalg.norm(b) * step
            turn = rng.uniform(-0.15, 0.15)
            A = rotation_about([0, 0, 1], turn) @ rotation_about([*b, 0.0], np.linalg.norm(b))
            q2 = torch.tensor(matrix_to_quat(Rr @ A @ Rr.T @ R)[None], dtype=torch.float32).requires_grad_(True)
            t2 = (t * 1.01).requires_grad_(True)
            got_turn, got_b = lin.offset(allocentric(torch.tensor(Rr @ A @ Rr.T @ R, dtype=torch.float32)[None], t))
            assert abs(float(got_turn[0]) - turn) < 1e-3 and np.allclose(got_b[0].numpy(), b, atol=2e-3)
            out = G.forward_linearized(lin, q2, t2, level, w)
            with torch.no_grad():
                truth, old = G(q2, t2, level, w), G(q, t2, level, w)
            assert (out - truth).abs().sum() < 0.5 * (old - truth).abs().sum()
            gq, gt = torch.autograd.grad(out[:, 1:].sum(), (q2, t2))
            assert gq.abs().sum() > 0 and gt.abs().sum() > 0
    with pytest.raises(ValueError, match="crop level"):
        G.forward_linearized(G.linearize(q, t, 0, step), q, t, 4)


def test_with_finer_crop_below_shares_the_network_and_only_changes_which_crop_a_level_warps():
    """The estimator's cheaper view of a decoder: the same modules, the 40 and 80 px levels from their own
    crops (warped directly, not the finer one pooled), the original untouched; both images of the
    product agree where the crops do (silhouette IoU against the rendered labels within a few percent)."""
    from c2f_pose_ros.core.geometry import matrix_to_quat
    from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR

    G = load_decoder(WEIGHTS_DIR / "riceball_crop.pt")
    own = G.with_finer_crop_below(40)
    assert own.net is G.net and [G.source_level(i) for i in range(5)] == [1, 2, 3, 3, 4]
    assert [own.source_level(i) for i in range(5)] == [1, 1, 2, 3, 4]
    p = load_product("riceball")
    R = rotation_about([0.3, -1.0, 0.4], 2.0)
    t = np.array([0.02, -0.01, 0.45])
    q = torch.tensor(matrix_to_quat(R)[None], dtype=torch.float32)
    for level in (1, 2):
        with torch.no_grad():
            fine, coarse = G(q, torch.tensor(t[None], dtype=torch.float32), level), own(q, torch.tensor(t[None], dtype=torch.float32), level)
        direct = warp_crops(own.crops(allocentric(quat_to_matrix(q), torch.tensor(t[None], dtype=torch.float32)),
                                      torch.tensor([np.linalg.norm(t)], dtype=torch.float32), level),
                            torch.tensor(t[None], dtype=torch.float32), G.cfg.level_camera(level), G.cfg.diameter_m, G.cfg.fill)
        torch.testing.assert_close(coarse, direct)
        assert not torch.allclose(fine, coarse)
        truth = downsample_labels(LabelRenderer(p).render_labels(make_transform(R, t), G.cfg.level_camera(4)), p.num_classes, G.cfg.levels_px[level])
        for img in (fine, coarse):
            sil, _ = iou_scores(img.argmax(1).numpy(), truth[None], p.num_classes)
            assert sil > 0.9, (level, sil)


def test_a_level_can_warp_the_next_coarser_crop_and_share_its_linearisation():
    """``with_finer_crop_below(40, 320)``: the 320 px image is the 160 px level's crop warped by the exact warp
    into the 320 px camera (no pooling), near the own crop's image (silhouette IoU against the rendered
    labels), and a linearisation for 160 px serves 320 px too, exact at its point."""
    from c2f_pose_ros.core.geometry import matrix_to_quat
    from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR

    G = load_decoder(WEIGHTS_DIR / "riceball_crop.pt")
    view = G.with_finer_crop_below(40, 320)
    assert view.net is G.net and [view.source_level(i) for i in range(5)] == [1, 1, 2, 3, 3] and G.coarser_crop_from_px is None
    p = load_product("riceball")
    R = rotation_about([0.3, -1.0, 0.4], 2.0)
    t = torch.tensor([[0.02, -0.01, 0.45]], dtype=torch.float32)
    q = torch.tensor(matrix_to_quat(R)[None], dtype=torch.float32)
    window = view.footprint(t, 4)
    with torch.no_grad():
        img = view(q, t, 4, window)
        direct = warp_crops(view.crops(allocentric(quat_to_matrix(q), t), t.norm(dim=-1), 3), t, G.cfg.level_camera(4).cropped(window[0], window[1], window[2] - window[0], window[3] - window[1]),
                            G.cfg.diameter_m, G.cfg.fill)
        lin = view.linearize(q, t, 3, 0.02)
        torch.testing.assert_close(view.forward_linearized(lin, q, t, 4, window), img, atol=1e-4, rtol=1e-4)
    torch.testing.assert_close(img, direct)
    full = torch.zeros(1, p.num_classes, 320, 320)
    full[:, 0] = 1.0
    full[..., window[1] : window[3], window[0] : window[2]] = img
    truth = LabelRenderer(p).render_labels(make_transform(R, t[0].double().numpy()), G.cfg.level_camera(4))
    for image in (full, G(q, t, 4).detach()):
        sil, _ = iou_scores(image.argmax(1).numpy(), truth[None], p.num_classes)
        assert sil > 0.93, sil


def test_crop_view_is_what_the_crop_camera_sees():
    """crop_view of a rendered label image is the crop rendered by the virtual camera of its centre
    (the inverse of the warp), off the optical axis too; turned by ``a``, the view of the product turned
    by ``a`` about the viewing ray is the unturned product's crop (what the codebook's turns rely on)."""
    p = load_product("sandwich")
    cfg = decoder_config_for(p)
    r = LabelRenderer(p)
    R_allo = rotation_about([0.4, 1.0, 0.2], 1.1)
    S = cfg.crop_px[2]
    for t in ([0.0, 0.0, 0.45], [0.06, -0.05, 0.40]):
        t = np.array(t)
        d = np.linalg.norm(t)
        image = r.render_labels(make_transform(egocentric(R_allo, t)[0], t), cfg.level_camera(4))
        view = crop_view(torch.from_numpy(one_hot(image, p.num_classes)), torch.tensor(t), cfg.level_camera(4), S, cfg.diameter_m, cfg.fill)
        assert view.shape == (p.num_classes, S, S)
        torch.testing.assert_close(view.sum(0), torch.ones(S, S))
        crop = r.render_labels(make_transform(R_allo, [0, 0, d]), crop_camera(d, S, cfg.diameter_m, cfg.fill))
        sil, face = iou_scores(view.argmax(0).numpy()[None], crop[None], p.num_classes)
        assert sil > 0.95 and face > 0.9, (t, sil, face)
        for a in (0.7, -2.4):
            turned = r.render_labels(make_transform(egocentric(rotation_about([0, 0, 1], a) @ R_allo, t)[0], t), cfg.level_camera(4))
            view = crop_view(torch.from_numpy(one_hot(turned, p.num_classes)), torch.tensor(t), cfg.level_camera(4), S, cfg.diameter_m,
                             cfg.fill, turn_rad=a)
            sil, face = iou_scores(view.argmax(0).numpy()[None], crop[None], p.num_classes)
            assert sil > 0.95 and face > 0.9, (t, a, sil, face)
            wrong = crop_view(torch.from_numpy(one_hot(turned, p.num_classes)), torch.tensor(t), cfg.level_camera(4), S, cfg.diameter_m,
                              cfg.fill, turn_rad=-a)
            assert iou_scores(wrong.argmax(0).numpy()[None], crop[None], p.num_classes)[1] < 0.8


def test_downsample_labels_is_area_majority():
    lab = np.zeros((4, 4), np.uint8)
    lab[:2, :2] = 3
    lab[0, 2] = 2  # a minority pixel in its 2x2 block
    np.testing.assert_array_equal(downsample_labels(lab, 4, 2), [[3, 0], [0, 0]])


def test_downsample_labels_pools_only_the_products_blocks_with_the_same_result(rng):
    """The one-image path (pooling the product's bounding blocks only) equals pooling the whole image."""
    p = load_product("cupsoup")
    cam = decoder_config_for(p).level_camera(4)
    mask = LabelRenderer(p).render_labels(make_transform(rotation_about([1.0, 0.3, 0.0], 0.8), [0.05, -0.03, 0.45]), cam)
    noisy = mask.copy()
    flip = rng.random(mask.shape) < 0.02  # stray labels anywhere, background included
    noisy[flip] = rng.integers(0, p.num_classes, int(flip.sum()))
    for image in (mask, noisy, np.zeros_like(mask)):
        for size in (20, 40, 80, 160):
            np.testing.assert_array_equal(downsample_labels(image, p.num_classes, size), downsample_labels(image[None], p.num_classes, size)[0])


def test_tiny_training_lowers_the_loss():
    torch.manual_seed(0)
    p = load_product("riceball")
    cfg = _tiny(p)
    model = PoseDecoder(cfg)
    data = DecoderData(p, cfg)
    batch = data.batch(8, np.random.default_rng(0))
    opt = torch.optim.AdamW(model.parameters(), lr=3e-3)
    losses = []
    for _ in range(40):
        outs = model_outputs(model, *batch[:4])
        loss = torch.stack([level_loss(o, g) for o, g in zip(outs, batch[4])]).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert losses[-1] < 0.6 * losses[0], losses[::10]


def test_a_blocks_first_layer_is_the_3x3_convolution_of_the_upsampled_features_and_distance(rng):
    """CropDecoder._up_conv (a stride-2 transposed convolution) against the layer it replaces: nearest 2x
    upsampling, the distance appended as a constant channel, a 3x3 convolution; values and gradients."""
    conv = torch.nn.Conv2d(6, 4, 3, padding=1).double()
    h = torch.tensor(rng.normal(size=(3, 5, 7, 7)), requires_grad=True)
    d = torch.tensor(rng.normal(size=(3, 1)), requires_grad=True)
    up = torch.nn.functional.interpolate(h, scale_factor=2, mode="nearest")
    ref = conv(torch.cat([up, d[:, :, None, None].expand(-1, -1, 14, 14)], dim=1))
    out = CropDecoder._up_conv(conv, h, d)
    torch.testing.assert_close(out, ref)
    g = torch.tensor(rng.normal(size=ref.shape))
    grads = torch.autograd.grad(ref, (h, d, conv.weight, conv.bias), g)
    for a, b in zip(torch.autograd.grad(out, (h, d, conv.weight, conv.bias), g), grads):
        torch.testing.assert_close(a, b)


def test_finest_batch_computes_only_the_first_poses_finest_crops_and_the_same_values():
    p = load_product("riceball")
    model = PoseDecoder(_tiny(p)).eval()
    q, t, R_allo, dist, _ = DecoderData(p, model.cfg).batch(6, np.random.default_rng(3))
    full = model_outputs(model, q, t, R_allo, dist)
    part = model_outputs(model, q, t, R_allo, dist, finest_batch=2)
    assert [o.shape[0] for o in part] == [6, 6, 6, 6, 2]
    for a, b in zip(full, part):
        torch.testing.assert_close(a[: len(b)], b)


def test_progressive_growing_trains_the_coarse_levels_first_and_leaves_the_rest_untouched():
    p = load_product("riceball")
    model = PoseDecoder(_tiny(p))
    q, t, R_allo, dist, tg = DecoderData(p, model.cfg).batch(4, np.random.default_rng(5))
    assert [grown_level((0.3, 0.55), 5, f) for f in (0.0, 0.29, 0.3, 0.5, 0.56, 0.99)] == [2, 2, 3, 3, 4, 4]
    assert grown_level((), 5, 0.0) == 4
    outs = model_outputs(model, q, t, R_allo, dist, finest_batch=2, max_level=2)
    assert [o.shape[-1] for o in outs] == list(model.cfg.crop_px[:3]) and outs[-1].shape[0] == 4  # finest_batch: the finest level only
    opt = torch.optim.AdamW(model.parameters(), 1e-3)
    before = {k: v.clone() for k, v in model.state_dict().items()}
    torch.stack([level_loss(o, g) for o, g in zip(outs, tg)]).mean().backward()
    opt.step()
    after = model.state_dict()
    changed = {k for k in before if not torch.equal(before[k], after[k])}
    assert changed and all(k.split(".")[2] in "012" for k in changed if k.startswith(("net.blocks", "net.heads")))
    for bad in ((0.5, 0.3), (0.0,), (1.0,), (0.1, 0.2, 0.3, 0.4, 0.5)):
        with pytest.raises(ValueError, match="grow_at"):
            check_grow_at(bad, 5)


def test_a_grown_runs_targets_render_the_next_finer_level_and_pool_it(rng):
    """DecoderData.targets up to a level: the next finer level's side rendered and area-pooled (a coarse phase
    renders 2x, not the finest crop's 4-16x); every level: the finest level's own render, pooled as before."""
    p = load_product("lunchbox")
    cfg = decoder_config_for(p, crop_px=crop_sides(96))
    data = DecoderData(p, cfg)
    T = data.poses(3, rng)
    R_allo = allocentric(torch.as_tensor(T[:, :3, :3]), torch.as_tensor(T[:, :3, 3])).numpy()

    def pooled(side, sizes):
        hot = torch.from_numpy(one_hot(crop_label_renders(data.renderer, R_allo, np.linalg.norm(T[:, :3, 3], axis=1), cfg, side), p.num_classes))
        return [torch.nn.functional.avg_pool2d(hot, side // s).numpy() for s in sizes]

    coarse = data.targets(T, max_level=2)
    assert [x.shape[-1] for x in coarse] == [6, 12, 24]
    for a, b in zip(coarse, pooled(48, (6, 12, 24))):
        np.testing.assert_allclose(a, b, atol=1e-6)
    full = data.targets(T)
    for a, b in zip(full, pooled(96, cfg.crop_px)):
        np.testing.assert_allclose(a, b, atol=1e-6)
    assert 0 < np.abs(coarse[2] - full[2]).max() < 0.5  # 2x against 4x supersampling: close, not equal
    assert [x.shape[-1] for x in data.batch(2, rng, max_level=3)[4]] == [6, 12, 24, 48]


def test_class_balance_weights_the_thin_faces_up_and_scales_each_class_term():
    p = load_product("lunchbox")
    cfg = _tiny(p)
    w = class_balance_weights(p, cfg, 0.5, n=64)
    names = dict(zip(p.class_names, w))
    assert names["background"] == 1.0 and names["lid_rim"] > 1.2 > 0.7 > names["lid"]  # the rim: 3% of a crop, the lid 30%
    assert class_balance_weights(p, cfg, 0.0, n=16) == (1.0,) * p.num_classes
    full = class_balance_weights(p, cfg, 1.0, n=64)
    np.testing.assert_allclose(np.array(full[1:]) ** 0.5, w[1:], rtol=2e-3)
    logits, target = torch.randn(2, p.num_classes, 5, 5), torch.softmax(torch.randn(2, p.num_classes, 5, 5), 1)
    torch.testing.assert_close(level_loss(logits, target, 0.1, torch.ones(p.num_classes)), level_loss(logits, target, 0.1))
    cw = torch.tensor(w)
    prob, logp = torch.softmax(logits, 1), torch.log_softmax(logits, 1)
    manual = (cw.view(1, -1, 1, 1) * ((prob - target) ** 2 - 0.1 * target * logp)).sum(1).mean()
    torch.testing.assert_close(level_loss(logits, target, 0.1, cw), manual)


def test_checkpoint_roundtrip_resume_and_export(tmp_path, monkeypatch):
    import c2f_pose_ros.models.decoder_training as dt

    monkeypatch.setattr(dt, "decoder_config_for", lambda product, architecture="crop": _tiny(product, architecture))
    train = TrainConfig(batch=4, eval_every_s=1e9, checkpoint_every_s=1e9, eval_poses=4)
    ck = train_decoder("riceball", tmp_path / "dec.pt", budget_s=2.0, train=replace(train, class_balance=0.5), progress=False)
    first = load_decoder(ck)
    import yaml

    steps1 = yaml.safe_load(open(tmp_path / "dec.yaml"))["step"]
    weights = yaml.safe_load(open(tmp_path / "dec.yaml"))["train"]["class_weights"]
    assert len(weights) == load_product("riceball").num_classes and weights[0] == 1.0 and len(set(weights)) > 2
    assert steps1 > 0
    rows1 = (tmp_path / "dec.csv").read_text().splitlines()
    # The resumed run grows progressively (its own schedule): the finest level joins at half its budget.
    train_decoder("riceball", tmp_path / "dec.pt", budget_s=2.0, resume=ck, train=replace(train, grow_at=(0.5,)), progress=False)
    meta = yaml.safe_load(open(tmp_path / "dec.yaml"))
    assert meta["step"] > steps1 and meta["train_time_s"] > 0 and meta["train"]["grow_at"] == [0.5]
    assert meta["train"]["class_weights"] == weights and meta["train"]["class_balance"] == 0.5  # kept from the checkpoint
    rows = (tmp_path / "dec.csv").read_text().splitlines()
    finest = [r.split(",")[rows[0].split(",").index("loss_320")] for r in rows[len(rows1):]]
    assert len(finest) >= 2 and finest[0] == "nan" and finest[-1] != "nan", finest
    # The frozen, loaded decoder reproduces itself and has no trainable parameters.
    q, t = torch.tensor([[0.0, 0.0, 0.0, 1.0]]), torch.tensor([[0.0, 0.0, 0.45]])
    again = load_decoder(ck)
    torch.testing.assert_close(again(q, t, 3), again(q, t, 3))
    assert not any(p.requires_grad for p in again.parameters())
    assert not torch.equal(first(q, t, 3), again(q, t, 3))  # resumed training changed the weights
    from c2f_pose_ros.models.checkpoint import load_checkpoint, save_checkpoint

    w, c, _ = load_checkpoint(ck)
    save_checkpoint(tmp_path / "half.pt", w, c, half=True)
    half = load_decoder(tmp_path / "half.pt")
    # fp16 weights (11-bit mantissa, ~5e-4 relative each) through the network's layers: a few 1e-3 on the output
    # (2e-3 was once exceeded by 0.0002 at 2 of 153600 pixels: the run's step count, and so its weights, follow the
    # time budget), and the same labels.
    torch.testing.assert_close(half(q, t, 3), again(q, t, 3), atol=5e-3, rtol=0)
    assert (half(q, t, 3).argmax(1) == again(q, t, 3).argmax(1)).float().mean() > 0.995


def test_crop_sides_from_the_finest_and_the_default_per_product():
    """``--crop-top-px``: the sides halve per level from the finest; the default follows the product's size."""
    assert crop_sides(192) == (12, 24, 48, 96, 192)
    for bad in (0, 200, -64):
        with pytest.raises(ValueError, match="multiple of 32"):
            crop_sides(bad)
    assert decoder_config_for(load_product("lunchbox")).crop_px == (16, 32, 64, 128, 256)
    assert decoder_config_for(load_product("riceball")).crop_px == (8, 16, 32, 64, 128)
    assert decoder_config_for(load_product("lunchbox"), crop_px=crop_sides(192)).crop_px == (12, 24, 48, 96, 192)


@pytest.mark.parametrize("args", [["--crop-top-px", "200"], ["--crop-top-px", "192", "--resume", "x.pt"], ["--no-half-turn", "--resume", "x.pt"],
                                  ["--finest-batch", "17"], ["--grow-at", "0.6", "0.4"], ["--class-balance", "-1"],
                                  ["--class-balance", "0.5", "--resume", "x.pt"]])
def test_train_decoder_cli_refuses_bad_or_ignored_options(tmp_path, args, capsys):
    from c2f_pose_ros.tools.train_decoder import main

    with pytest.raises(SystemExit) as e:
        main(["--product", "lunchbox", "--out", str(tmp_path / "d"), *args])
    assert e.value.code == 2 and args[0] in capsys.readouterr().err


def test_config_validation():
    with pytest.raises(ValueError, match="architecture"):
        DecoderConfig(product="x", num_classes=3, architecture="gan")
    with pytest.raises(ValueError, match="double"):
        DecoderConfig(product="x", num_classes=3, crop_px=(8, 16, 30, 64, 128))
    cfg = decoder_config_for(load_product("lunchbox"))
    assert DecoderConfig.from_dict(cfg.to_dict()) == cfg
    assert cfg.crop_px[-1] >= 0.246 * 410 / 0.47 / 0.95  # the top crop holds the product at mid range


def test_bf16_only_where_the_cpu_has_it():
    from c2f_pose_ros.models.precision import cpuinfo_has_bf16, native_bf16_cpu, use_bf16

    intel = "processor\t: 0\nflags\t\t: fpu sse avx2 avx512f avx512bw\nprocessor\t: 1\n"
    epyc = "flags\t\t: fpu avx2 avx512f avx512_bf16 avx512_vnni\n"
    assert not cpuinfo_has_bf16(intel) and cpuinfo_has_bf16(epyc) and not cpuinfo_has_bf16("")
    assert use_bf16(True) == native_bf16_cpu() and not use_bf16(False)
    assert use_bf16(True, "cuda") and not use_bf16(False, "cuda")

