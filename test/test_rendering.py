"""Rendered labels and depth against projected geometry; synthetic RGB frames."""

import cv2
import numpy as np
import pytest
import trimesh

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, rotation_about, transform_points
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer, colorize, one_hot
from c2f_pose_ros.rendering.rgb import RGBConfig, RGBSynthesizer


def _rasterize(product, T, cam):
    """Reference labels by projecting the camera-facing triangles, far to near (painter's algorithm)."""
    V = transform_points(T, product.mesh.vertices)
    tri = V[product.mesh.faces]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    facing = np.nonzero(np.sum(n * tri.mean(1), axis=1) < 0)[0]
    order = facing[np.argsort(-tri[facing].mean(1)[:, 2])]
    img = np.zeros((cam.height, cam.width), np.uint8)
    for f in order:
        uv = cam.project(tri[f])
        cv2.fillPoly(img, [np.round(uv * 16).astype(np.int32)], int(product.face_labels[f]), shift=4)
    return img


@pytest.mark.parametrize("name", ["riceball", "cupsoup", "lunchbox", "sandwich"])
def test_labels_match_projected_triangles(name, view320, rng):
    """Away from class boundaries (+-1 px), ray-cast labels equal the projected triangles."""
    p = load_product(name)
    r = LabelRenderer(p)
    for T in PickingArea().sample(6, rng, p.resting_normals):
        ref = _rasterize(p, T, view320)
        out = r.render_labels(T, view320)
        edges = cv2.dilate((cv2.Laplacian(ref.astype(np.float32), cv2.CV_32F) != 0).astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
        inner = ~edges & ((ref > 0) | (out > 0))
        agree = (ref[inner] == out[inner]).mean()
        assert agree > 0.995, agree
        assert abs(int((ref > 0).sum()) - int((out > 0).sum())) < 0.05 * (ref > 0).sum() + 20


def test_depth_matches_exact_ray_intersections(view320, rng):
    p = load_product("lunchbox")
    T = PickingArea().sample_resting(1, rng, p.resting_normals)[0]
    out = LabelRenderer(p).render(T, view320)
    vs, us = np.nonzero(out.labels)
    pick = rng.choice(len(us), 40, replace=False)
    rays = view320.pixel_rays(us[pick].astype(float), vs[pick].astype(float))
    mesh_cam = p.mesh.copy().apply_transform(T)
    locs, idx, _ = mesh_cam.ray.intersects_location(np.zeros_like(rays), rays, multiple_hits=False)
    z = np.zeros(len(pick))
    z[idx] = locs[:, 2]
    np.testing.assert_allclose(out.depth_m[vs[pick], us[pick]], z, atol=1e-5)
    assert np.all(out.depth_m[out.labels == 0] == 0)


def test_resolutions_agree_and_one_hot(native_camera):
    p = load_product("sandwich")
    r = LabelRenderer(p)
    T = make_transform(rotation_about([1, 1, 0], 0.9), [0.0, 0.0, 0.45])
    fractions = []
    for size in (20, 40, 80, 160, 320):
        lab = r.render_labels(T, native_camera.square_view(size))
        assert lab.shape == (size, size) and lab.dtype == np.uint8
        fractions.append((lab > 0).mean())
        oh = one_hot(lab, p.num_classes)
        assert oh.shape == (p.num_classes, size, size)
        np.testing.assert_array_equal(oh.sum(0), 1.0)
        np.testing.assert_array_equal(oh.argmax(0), lab)
    # The silhouette covers the same share of the view at every resolution.
    assert np.ptp(fractions[1:]) < 0.01
    with pytest.raises(ValueError, match="labels must be in"):
        one_hot(np.array([[7]]), 7)


def test_out_of_view_and_bad_pose(view320):
    r = LabelRenderer(load_product("riceball"))
    behind = make_transform(np.eye(3), [0.0, 0.0, -0.5])
    assert r.render_labels(behind, view320).max() == 0
    aside = make_transform(np.eye(3), [5.0, 0.0, 0.5])
    assert r.render_labels(aside, view320).max() == 0
    with pytest.raises(ValueError, match="finite"):
        r.render(np.full((4, 4), np.nan), view320)


@pytest.mark.parametrize("name", SHIPPED)
def test_rgb_frames_have_exact_labels(name, view320):
    p = load_product(name)
    others = tuple(load_product(n) for n in SHIPPED if n != name)
    synth = RGBSynthesizer(p, RGBConfig(max_distractors=0))
    rng = np.random.default_rng(3)
    f = synth.sample(view320, rng, border_prob=0.0)
    assert f.rgb.shape == (320, 320, 3) and f.rgb.dtype == np.uint8
    np.testing.assert_array_equal(f.labels, LabelRenderer(p).render_labels(f.T_cam_obj, view320))
    # Same seed, same frame.
    g = synth.sample(view320, np.random.default_rng(3), border_prob=0.0)
    np.testing.assert_array_equal(f.rgb, g.rgb)
    # Distractors only ever remove target labels (occlusion), never add them.
    occl = RGBSynthesizer(p, RGBConfig(max_distractors=3), distractors=others).render(f.T_cam_obj, view320, np.random.default_rng(9))
    assert np.all((occl.labels == 0) | (occl.labels == f.labels))


def test_rgb_texture_changes_image_not_labels(view320):
    p = load_product("sandwich")
    synth = RGBSynthesizer(p, RGBConfig(max_distractors=0))
    T = make_transform(rotation_about([1, 0, 0], 0.6), [0, 0, 0.45])
    a = synth.render(T, view320, np.random.default_rng(1))
    b = synth.render(T, view320, np.random.default_rng(2))
    np.testing.assert_array_equal(a.labels, b.labels)
    assert np.abs(a.rgb.astype(int) - b.rgb.astype(int)).mean() > 10


def test_colorize_uses_the_palette():
    p = load_product("sandwich")
    img = colorize(np.array([[0, 1], [6, 3]]), p.palette)
    np.testing.assert_array_equal(img[1, 0], p.palette[6])


def test_training_and_heldout_appearances_do_not_overlap():
    from c2f_pose_ros.rendering.textures import APPEARANCE_STYLES, BACKGROUND_SPLIT, procedural_texture

    for appearance, (train, held) in APPEARANCE_STYLES.items():
        assert train and held and not set(train) & set(held), appearance
        for style in train + held:
            tex = procedural_texture(np.random.default_rng(0), style, size=64)
            assert tex.shape == (64, 64, 3) and 0 <= tex.min() and tex.max() <= 1
    assert not set(BACKGROUND_SPLIT["train"]) & set(BACKGROUND_SPLIT["heldout"])
    tr, ho = RGBConfig.training(), RGBConfig.heldout()
    assert tr.ambient[0] > ho.ambient[1], "held-out lighting must be outside the training range"


def test_training_backgrounds_carry_flat_shapes_and_heldout_ones_do_not():
    from c2f_pose_ros.rendering.textures import background, scatter_shapes

    base = background(np.random.default_rng(1), 96, 128, style="table")
    img = scatter_shapes(np.random.default_rng(2), base, ("solid", "stripes"), count=(8, 8))
    assert img.shape == base.shape and img.dtype == np.float32 and 0 <= img.min() and img.max() <= 1
    changed = np.abs(img - base).max(axis=2) > 1e-3
    assert 0.05 < changed.mean() < 1.0, "shapes cover part of the background, not none or all"
    # Hard edges: the changed region has sharp steps a blurred background never has.
    assert np.abs(np.diff(img, axis=1)).max() > 0.2
    np.testing.assert_array_equal(img, scatter_shapes(np.random.default_rng(2), base, ("solid", "stripes"), count=(8, 8)))

    assert RGBConfig.training().shapes_prob > 0 and RGBConfig.heldout().shapes_prob == 0
    cam = PinholeCamera(128, 96, 100.0, 100.0, 63.5, 47.5)
    held = RGBSynthesizer(load_product("sandwich"), RGBConfig.heldout())
    # shapes_prob 0 draws nothing from the generator: the held-out frames are the ones every earlier benchmark used.
    np.testing.assert_array_equal(held._background(np.random.default_rng(3), cam),
                                  background(np.random.default_rng(3), 96, 128, styles=RGBConfig.heldout().background_styles))
    train = RGBSynthesizer(load_product("sandwich"), RGBConfig.training(shapes_prob=1.0))
    assert not np.array_equal(train._background(np.random.default_rng(3), cam),
                              background(np.random.default_rng(3), 96, 128, styles=RGBConfig.training().background_styles))


def test_training_frames_get_a_camera_response_curve_and_heldout_ones_do_not():
    """gamma > 1 darkens the shaded faces against the lit ones (the held-out lights' contrast); with
    gamma_prob 0 (held out) the post-processing draws what it always did, so held-out frames are unchanged."""
    from c2f_pose_ros.rendering.rgb import RGBConfig, RGBSynthesizer

    assert RGBConfig.training().gamma_prob > 0 and RGBConfig.heldout().gamma_prob == 0
    plain = dict(jitter_prob=0.0, blur_prob=0.0, noise_std=(0.0, 0.0), jpeg_prob=0.0)
    img = np.zeros((4, 4, 3), np.float32)
    img[:, :2], img[:, 2:] = 0.2, 0.8  # a shaded and a lit face
    out = RGBSynthesizer._post(img, np.random.default_rng(0), RGBConfig(**plain, gamma_prob=1.0, gamma=(2.0, 2.0)))
    assert out[0, 0, 0] == round(0.04 * 255) and out[0, 3, 0] == round(0.64 * 255)  # lit / shaded 4 -> 16
    np.testing.assert_array_equal(RGBSynthesizer._post(img, np.random.default_rng(0), RGBConfig(**plain)), np.round(img * 255))
    # What the post-processing of a held-out frame gave before the curve existed (session 23's code, commit 0f11a3d):
    # the same pixels, and the same draws taken from the generator.
    rng = np.random.default_rng(1)
    held = RGBSynthesizer._post(img, rng, RGBConfig.heldout())
    assert held[0, 0].tolist() == [8, 6, 6] and held[0, 3].tolist() == [198, 195, 191]
    assert rng.random() == 0.8612834961776684


def test_training_frames_shade_the_product_face_by_face_and_heldout_ones_do_not():
    """With face shading each surface class keeps its light or gets it scaled by the drawn factor, the
    same for every pixel of the class; the textures drawn before it are unchanged, and with
    face_shade_prob 0 (held out) nothing is drawn for it."""
    assert RGBConfig.heldout().face_shade_prob == 0
    p = load_product("sandwich")
    cam = PinholeCamera.realsense_d435_color().square_view(96)
    T = make_transform(np.array([[1.0, 0, 0], [0, 0.6, -0.8], [0, 0.8, 0.6]]), [0.0, 0.0, 0.45])
    light = (np.array([0.3, -0.4, -0.866]), 0.8, 0.4, 0.0, 20.0)  # no highlight
    layers = {}
    for prob in (0.0, 1.0):
        synth = RGBSynthesizer(p, RGBConfig(texture_split="train", face_shade_prob=prob, face_shade=(0.25, 0.25)))
        layers[prob] = synth._shade_product(p, T, cam, np.random.default_rng(0), light)
    plain, shaded = layers[0.0], layers[1.0]
    np.testing.assert_array_equal(plain.labels, shaded.labels)
    seen = plain.labels > 0
    bright = seen & (plain.color.max(-1) > 0.02)
    ratio = shaded.color.max(-1)[bright] / plain.color.max(-1)[bright]
    factors = {}
    for c in np.unique(plain.labels[bright]):
        r = ratio[plain.labels[bright] == c]
        np.testing.assert_allclose(r, r[0], rtol=1e-4)  # one factor per class
        factors[int(c)] = round(float(r[0]), 4)
    assert set(factors.values()) == {0.25, 1.0}, factors  # some faces darkened, some not


def test_product_look_is_fixed_and_takes_the_users_photos(tmp_path):
    import cv2

    from c2f_pose_ros.rendering.rgb import RGBConfig, RGBSynthesizer
    from c2f_pose_ros.rendering.textures import product_look
    from c2f_pose_ros.tools.add_product import product_from_mesh

    box = trimesh.creation.box(extents=(0.12, 0.08, 0.05))
    p = product_from_mesh(box, "look_box")
    folder = p.save(tmp_path / "look_box")
    (folder / "look").mkdir()
    cv2.imwrite(str(folder / "look" / "1.png"), np.full((40, 60, 3), (0, 0, 255), np.uint8))  # BGR red
    from c2f_pose_ros.products.model import load_product_folder

    p = load_product_folder(folder)
    a, b = product_look(p, seed=3), product_look(p, seed=3)
    assert set(a) == {c.id for c in p.classes}
    np.testing.assert_allclose(a[1], np.broadcast_to([1.0, 0.0, 0.0], a[1].shape))  # the photo, as RGB
    assert all(np.array_equal(a[k], b[k]) for k in a)  # reproducible
    assert not np.array_equal(product_look(p, seed=4)[2], a[2])
    # With look_prob 1 the face shows the photo: class 1 (one of the two large faces) renders red.
    synth = RGBSynthesizer(p, RGBConfig(look_prob=1.0, jitter_prob=0, blur_prob=0, noise_std=(0, 0), jpeg_prob=0, specular_prob=0))
    cam = PinholeCamera.realsense_d435_color().square_view(160)
    seen = 0
    for flip in (np.eye(3), rotation_about([1.0, 0.0, 0.0], np.pi)):
        f = synth.render(make_transform(flip, [0.0, 0.0, 0.4]), cam, np.random.default_rng(0))
        front = f.labels == 1
        if front.sum() > 50:
            rgb = f.rgb[front].astype(float)
            assert (rgb[:, 0] > 3 * rgb[:, 1] + 1).mean() > 0.95
            seen += 1
    assert seen == 1
