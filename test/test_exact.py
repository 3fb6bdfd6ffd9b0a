"""The exact generator: the soft rasteriser against the ray cast, its gradients, its outputs."""

import numpy as np
import pytest
import torch

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import matrix_to_quat, rotation_about
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.estimation.estimator import eq1_loss
from c2f_pose_ros.models.decoder import downsample_labels, exact_decoder
from c2f_pose_ros.models.exact import SoftRasterizer, decimated
from c2f_pose_ros.models.warp import ray_rotation
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer, one_hot


def _poses(n, seed):
    T = PickingArea().sample_free(n, np.random.default_rng(seed))
    return T, torch.tensor(matrix_to_quat(T[:, :3, :3])), torch.tensor(T[:, :3, 3])


@pytest.mark.parametrize("name", SHIPPED)
def test_hard_limit_is_the_ray_cast(name):
    p = load_product(name)
    sr = SoftRasterizer(p.mesh.vertices, p.mesh.faces, p.face_labels, p.num_classes)
    cam = PinholeCamera.realsense_d435_color().square_view(160)
    T, q, t = _poses(4, 11)
    hard = sr(q, t, cam, softness_px=0.0, depth_softness=0.0).argmax(1).numpy()
    ref = np.stack([LabelRenderer(p).render_labels(Ti, cam) for Ti in T])
    seen = (ref > 0) | (hard > 0)
    agree = (hard[seen] == ref[seen]).mean()
    # Exact where the mesh is kept whole (the shipped products but the cup soup, decimated by class).
    assert agree > (0.999 if len(sr.faces) == len(p.mesh.faces) else 0.97), agree


@pytest.mark.parametrize("name", SHIPPED)
def test_decimation_keeps_the_labels_it_shows(name):
    """Whole-mesh quadric decimation does not see class borders: at 64 triangles the cup soup's lid mark
    vanished and at 300 its label / back-panel borders moved (2% of its pixels mislabelled); decimated by
    class with the borders kept it is right at 408. The budget grows until the decimated mesh's label
    images match the full mesh's on 99% of the product's pixels."""
    from c2f_pose_ros.models.exact import label_views

    p = load_product(name)
    reference = label_views(p.mesh.vertices, p.mesh.faces, p.face_labels)
    for budget in (64, 300):
        v, f, c = decimated(p.mesh.vertices, p.mesh.faces, p.face_labels, budget)
        views = label_views(v, f, c, like=p.mesh.vertices)
        assert np.count_nonzero(views != reference) <= 0.01 * np.logical_or(views > 0, reference > 0).sum()
        np.testing.assert_array_equal(np.unique(c), np.unique(p.face_labels))
    G = exact_decoder(p)
    assert len(G.net.faces) <= len(p.mesh.faces)
    if name == "cupsoup":  # whole-mesh decimation kept it whole; by class it shrinks
        assert len(G.net.faces) <= 0.75 * len(p.mesh.faces), len(G.net.faces)


def test_decimation_of_a_finely_tessellated_box_is_large():
    """A planar box subdivided into 768 triangles, one class per side: decimation keeps its labels and
    takes it far under the budget's doubling (the criterion does not undo decimation where it is free)."""
    import trimesh

    box = trimesh.creation.box((0.2, 0.15, 0.07)).subdivide().subdivide().subdivide()
    classes = np.argmax(np.abs(box.face_normals), axis=1) * 2 + (box.face_normals.sum(1) > 0) + 1
    v, f, c = decimated(box.vertices, box.faces, classes, 64)
    assert len(f) <= 64 and set(np.unique(c)) == set(np.unique(classes))


def test_soft_output_is_a_probability_image_close_to_the_ray_cast():
    p = load_product("lunchbox")
    G = exact_decoder(p)
    T, q, t = _poses(3, 5)
    top = np.stack([LabelRenderer(p).render_labels(Ti, G.cfg.level_camera(4)) for Ti in T])
    for level, n in enumerate(G.cfg.levels_px):
        out = G(q.float(), t.float(), level)
        assert out.shape == (3, p.num_classes, n, n)
        assert float(out.min()) >= 0 and float(out.max()) <= 1 + 1e-6
        torch.testing.assert_close(out.sum(1), torch.ones(3, n, n), atol=1e-5, rtol=0)
        gt = downsample_labels(top, p.num_classes, n)
        pred = out.argmax(1).numpy()
        seen = (gt > 0) | (pred > 0)
        assert (pred[seen] == gt[seen]).mean() > 0.95, n  # every level rendered at >= 320 px and area-pooled


def test_gradients_match_finite_differences():
    p = load_product("sandwich")
    sr = SoftRasterizer(p.mesh.vertices, p.mesh.faces, p.face_labels, p.num_classes)
    cam = PinholeCamera.realsense_d435_color().square_view(40)
    _, q, t = _poses(1, 2)
    weights = torch.rand(1, p.num_classes, 40, 40, dtype=torch.float64, generator=torch.Generator().manual_seed(0))

    def f(q, t):
        return (sr(q, t, cam, softness_px=0.6, depth_softness=0.02) * weights).sum()

    qq, tt = q.clone().requires_grad_(True), t.clone().requires_grad_(True)
    gq, gt = torch.autograd.grad(f(qq, tt), (qq, tt))
    num_q, num_t = torch.zeros_like(q), torch.zeros_like(t)
    for i in range(4):
        e = torch.zeros_like(q)
        e[0, i] = 1e-6
        num_q[0, i] = (f(q + e, t) - f(q - e, t)) / 2e-6
    for i in range(3):
        e = torch.zeros_like(t)
        e[0, i] = 1e-7
        num_t[0, i] = (f(q, t + e) - f(q, t - e)) / 2e-7
    assert gq.abs().max() > 0 and gt.abs().max() > 0
    torch.testing.assert_close(gq, num_q, rtol=2e-3, atol=1e-3 * float(gq.abs().max()))
    torch.testing.assert_close(gt, num_t, rtol=2e-3, atol=1e-3 * float(gt.abs().max()))


def test_loss_minimum_at_the_truth():
    """Descending Eq. 1 from the true pose at 320 px stays there (the learned decoders drift ~2 mm in depth)."""
    p = load_product("riceball")
    G = exact_decoder(p)
    T, q, t = _poses(2, 8)
    for i in range(2):
        tgt = torch.from_numpy(one_hot(LabelRenderer(p).render_labels(T[i], G.cfg.level_camera(4)), p.num_classes))
        qq, tt = q[i : i + 1].float().clone().requires_grad_(True), t[i : i + 1].float().clone().requires_grad_(True)
        opt = torch.optim.Adam([{"params": [qq], "lr": 2e-3}, {"params": [tt], "lr": 3e-4}])
        for _ in range(20):
            loss = eq1_loss(G(qq, tt, 4), tgt)
            opt.zero_grad()
            loss.sum().backward()
            opt.step()
        assert float((tt.detach() - t[i : i + 1].float()).abs().max()) < 1.5e-3


def test_outside_the_image_is_background_and_classes_are_checked():
    p = load_product("sandwich")
    sr = SoftRasterizer(p.mesh.vertices, p.mesh.faces, p.face_labels, p.num_classes)
    cam = PinholeCamera.realsense_d435_color().square_view(40)
    out = sr(torch.tensor([[0.0, 0.0, 0.0, 1.0]]), torch.tensor([[2.0, 0.0, 0.5]]), cam)
    assert torch.equal(out[:, 0], torch.ones(1, 40, 40))
    with pytest.raises(ValueError, match="face classes"):
        SoftRasterizer(p.mesh.vertices, p.mesh.faces, np.zeros(len(p.mesh.faces), int), p.num_classes)


def test_load_generator_chooses_learned_or_exact(tmp_path):
    from dataclasses import replace

    from c2f_pose_ros.models.decoder_training import load_generator
    from c2f_pose_ros.products.model import load_product_folder

    assert load_generator("sandwich").cfg.architecture == "crop"  # shipped weights
    assert load_generator("sandwich").trained_distances_m == (0.36, 0.58)  # what the estimator's distance gate keeps to
    assert load_generator("sandwich", "exact").cfg.architecture == "exact"
    assert load_generator("sandwich", "exact").trained_distances_m is None  # renders any distance: no gate
    assert load_generator("sandwich", "auto", weights_dir=tmp_path).cfg.architecture == "exact"  # no weights there
    with pytest.raises(FileNotFoundError, match="generator 'exact'"):
        load_generator("sandwich", "learned", weights_dir=tmp_path)
    with pytest.raises(ValueError, match="generator must be"):
        load_generator("sandwich", "magic")
    # A product can ask for the exact generator in its product.yaml; "auto" follows it.
    folder = replace(load_product("lunchbox"), generator="exact").save(tmp_path / "lunchbox")
    p = load_product_folder(folder)
    assert p.generator == "exact" and load_generator(p).cfg.architecture == "exact"
    assert load_generator(p, "learned").cfg.architecture == "crop"
    # Weights trained before the product's surface classes changed are refused, not misread.
    from c2f_pose_ros.products.model import SurfaceClass

    relabelled = replace(p, classes=(*p.classes, SurfaceClass(p.num_classes, "sticker", (9, 9, 9), "label")))
    with pytest.raises(ValueError, match="6 classes, product 'lunchbox' has 7"):
        load_generator(relabelled, "learned")


def test_the_linearised_exact_generator_is_its_render_at_the_point_and_first_order_near_it():
    """The exact generator in the estimator's linearised search: its crops are ray cast and area-pooled, the
    linearisation's image at its point is the soft rasteriser's own image of that pose (to the warp's
    resampling), and half a step away, in any direction across the ray (central differences), the linear
    model is nearer the crops there than the crops at the point are."""
    p = load_product("riceball")
    G = exact_decoder(p)
    R = rotation_about([0.3, -1.0, 0.4], 2.0)
    q = torch.tensor(matrix_to_quat(R)[None], dtype=torch.float32)
    t = torch.tensor([[0.02, -0.01, 0.45]])
    step = 0.03
    Rr = ray_rotation(t.double())[0].numpy()
    for level in (2, 3):
        lin = G.linearize(q, t, level, step)
        crops = torch.softmax(lin.logits, dim=1)
        torch.testing.assert_close(crops.sum(1), torch.ones_like(crops[:, 0]))
        w = G.footprint(t, level)
        with torch.no_grad():
            at = G.forward_linearized(lin, q, t, level, w)
            direct = G(q, t, level, w)
        seen = (at.argmax(1) > 0) | (direct.argmax(1) > 0)
        assert (at.argmax(1) == direct.argmax(1))[seen].float().mean() > 0.95, level
        moved, stayed = 0.0, 0.0
        for angle in np.radians([0.0, 100.0, 200.0, 300.0]):
            b = 0.5 * step * np.array([np.cos(angle), np.sin(angle)])
            q2 = torch.tensor(matrix_to_quat(Rr @ rotation_about([*b, 0.0], np.linalg.norm(b)) @ Rr.T @ R)[None], dtype=torch.float32)
            with torch.no_grad():
                there = G.forward_linearized(G.linearize(q2, t, level, step), q2, t, level, w)  # the crops at q2, warped
                moved += float((G.forward_linearized(lin, q2, t, level, w) - there).abs().sum())
                stayed += float((at - there).abs().sum())
        assert moved < 0.8 * stayed, (level, moved, stayed)


def test_levenberg_marquardt_on_the_render_lands_nearer_than_adam():
    """At the level that renders the exact generator (320 px), Levenberg-Marquardt on its own image (J by forward
    differences, every step checked on the render) lowers Eq. 1 from a pose 0.7 deg and 1-2 mm off (where the 160 px
    level leaves it), lands nearer the truth than it started, and lower than Adam's iterations from the same start."""
    from c2f_pose_ros.core.geometry import geodesic_angle, quat_to_matrix
    from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _centres, _search_params

    p = load_product("sandwich")
    G = exact_decoder(p)
    cam = G.cfg.native_camera
    R = rotation_about([0.4, -1.0, 0.3], 2.2)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, [0.02, -0.015, 0.46]
    mask = LabelRenderer(p).render_labels(T, cam)
    R0 = rotation_about([1.0, 0.5, 0.0], np.radians(0.7)) @ R
    q0 = torch.tensor(matrix_to_quat(R0)[None], dtype=torch.float32)
    s0 = _search_params(torch.tensor([[0.021, -0.014, 0.462]], dtype=torch.float64)).float()
    out = {}
    for lm in (True, False):
        est = CoarseToFineEstimator(G, EstimatorConfig(codebook_size=0, exact_direct_lm=lm))
        tg = est._targets(est.prepare_target(mask, cam), levels=[4])[4]
        start = float(est._render_loss(q0, s0, 4, tg)[0])
        if lm:
            q, s, loss, n = est._lm_rendered(q0.clone(), s0.clone(), 4, tg, 10, [], [])
        else:
            res = est._estimate_ours({4: tg}, None, starts=(q0.numpy(), _centres(s0).numpy()), first_level=4)
            q, s, loss = torch.tensor(matrix_to_quat(res.T_cam_obj[:3, :3])[None]), _search_params(torch.tensor(res.T_cam_obj[None, :3, 3])), res.loss
        err_deg = float(np.degrees(geodesic_angle(quat_to_matrix(q.double()[0]).numpy(), R)))
        out[lm] = (float(est._render_loss(q.float(), s.float(), 4, tg)[0]), err_deg, float(np.linalg.norm(_centres(s.double())[0].numpy() - T[:3, 3])))
        if lm:
            assert abs(float(loss[0]) - out[lm][0]) < 1e-4 * max(1.0, out[lm][0]) + 1e-5  # its loss is the render's at its pose
    assert out[True][0] < 0.5 * start, (out, start)
    assert out[True][1] < 1.0 and out[True][2] < 2e-3, out
    assert out[True][0] < out[False][0], out


def test_a_view_the_labels_cannot_tell_from_its_turn_is_flagged_ambiguous():
    """A box seen on one face only looks the same turned 180 deg about that face's normal: the estimate is flagged
    ambiguous, failed (not published), its turn the runner-up; tilted to show a second face it is not, and neither is
    the lunchbox's top view, whose turn about +y is one of its declared symmetries."""
    import trimesh

    from c2f_pose_ros.core.geometry import geodesic_angle, make_transform
    from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimateResult, EstimatorConfig
    from c2f_pose_ros.tools.add_product import product_from_mesh

    box = product_from_mesh(trimesh.creation.box(extents=(0.21, 0.158, 0.072)), "box")
    assert box.symmetries == ()
    cases = [(box, rotation_about([1.0, 0.0, 0.0], np.pi), True),  # +z, its largest face, towards the camera
             (box, rotation_about([1.0, 0.2, 0.0], np.pi - 0.5), False),
             (load_product("lunchbox"), rotation_about([1.0, 0.0, 0.0], -np.pi / 2), False)]  # +y (the lid) towards the camera
    for product, R, ambiguous in cases:
        G = exact_decoder(product)
        cam = G.cfg.native_camera
        T = make_transform(R, [0.005, -0.004, 0.5])
        mask = LabelRenderer(product).render_labels(T, cam)
        if ambiguous:
            assert len(np.unique(mask[mask > 0])) == 1  # one face
        est = CoarseToFineEstimator(G, EstimatorConfig(codebook_size=0))
        t320 = est.prepare_target(mask, cam)
        res = EstimateResult(T, 0.0, 1.0, 1.0, 1.0, False)
        est._check_ambiguity(res, est._targets(t320, [3]), t320)
        assert res.ambiguous == ambiguous and res.failed == ambiguous, (product.name, res.reason)
        if ambiguous:
            assert "ambiguous" in res.reason
            assert abs(float(np.degrees(geodesic_angle(res.runner_up[:3, :3], R))) - 180.0) < 1.0
            lax = CoarseToFineEstimator(G, EstimatorConfig(codebook_size=0, reject_ambiguous=False))
            res = EstimateResult(T, 0.0, 1.0, 1.0, 1.0, False)
            lax._check_ambiguity(res, lax._targets(t320, [3]), t320)
            assert res.ambiguous and not res.failed
