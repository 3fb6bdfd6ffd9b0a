"""The ICP baseline: D435-like depth corruption and point-to-plane ICP (Open3D) on rendered depth."""

import numpy as np
import pytest

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, rotation_about
from c2f_pose_ros.core.metrics import per_axis_errors, rotation_error_deg
from c2f_pose_ros.estimation.evaluation import evaluate, make_test_set
from c2f_pose_ros.estimation.icp import DepthNoise, ICPBaseline, noisy_depth
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer

CAM = PinholeCamera.realsense_d435_color()
CLEAN = DepthNoise(sigma_base_m=0.0, sigma_quad_per_m=0.0, lateral_px=0.0, edge_px=0, hole_prob=0.0, quant_m=0.0)


def test_depth_noise_grows_with_distance_and_leaves_holes():
    rng = np.random.default_rng(0)
    for z, want_mm in ((0.45, 0.8 + 4 * 0.45**2), (0.9, 0.8 + 4 * 0.9**2)):
        plane = np.zeros((120, 160), np.float32)
        plane[20:100, 30:130] = z
        d = noisy_depth(plane, DepthNoise(lateral_px=0.0, edge_px=0, hole_prob=0.0, quant_m=0.0), rng)
        assert (d[plane == 0] == 0).all()
        assert np.std(d[plane > 0] - z) * 1000 == pytest.approx(want_mm, rel=0.1)
    d = noisy_depth(plane, DepthNoise(), rng)
    valid = (d > 0).sum() / (plane > 0).sum()
    assert 0.3 < valid < 0.97  # edges and film holes dropped
    assert np.allclose(d[d > 0] * 1000, np.round(d[d > 0] * 1000), atol=1e-3)  # 1 mm depth unit


def _frame(product, T):
    r = LabelRenderer(product).render(T, CAM)
    return r.labels, r.depth_m


def test_icp_converges_from_a_nearby_pose_on_clean_and_noisy_depth():
    p = load_product("lunchbox")
    T = make_transform(rotation_about([0.3, 1.0, 0.2], np.radians(40.0)), [0.02, -0.01, 0.46])
    init = T.copy()
    init[:3, :3] = rotation_about([1.0, 0.0, 0.0], np.radians(8.0)) @ T[:3, :3]
    init[:3, 3] += [0.004, -0.003, 0.006]
    labels, depth = _frame(p, T)
    icp = ICPBaseline(p)
    S = p.symmetry_transforms()
    for noise, max_deg, max_mm in ((CLEAN, 0.5, 0.7), (DepthNoise(), 2.0, 2.5)):
        res = icp.estimate(labels, CAM, noisy_depth(depth, noise, np.random.default_rng(1)), init=init)
        e = per_axis_errors(res.T_cam_obj, T, S)
        assert not res.failed and rotation_error_deg(res.T_cam_obj, T, S) < max_deg, e
        assert max(e["tx_mm"], e["ty_mm"], e["tz_mm"]) < max_mm, e


def test_icp_bad_inputs():
    p = load_product("sandwich")
    icp = ICPBaseline(p)
    with pytest.raises(ValueError, match="differ in shape"):
        icp.estimate(np.zeros((480, 640), np.uint8), CAM, np.zeros((240, 320), np.float32))
    res = icp.estimate(np.zeros((480, 640), np.uint8), CAM, np.zeros((480, 640), np.float32))
    assert res.failed and not res.has_pose
    frames = make_test_set(p, CAM, n=2)  # no depth
    with pytest.raises(ValueError, match="needs depth"):
        evaluate(icp, p, frames, CAM)
    frames = make_test_set(p, CAM, n=2, depth_noise=DepthNoise())
    assert all(f.depth_m.shape == f.mask.shape and (f.depth_m[f.mask == 0] == 0).all() for f in frames)
    assert [(f.mask == g.mask).all() for f, g in zip(frames, make_test_set(p, CAM, n=2))] == [True, True]  # depth leaves masks alone
    rows = evaluate(icp, p, frames, CAM)
    assert len(rows) == 2 and all(r["time_s"] > 0 for r in rows)
    for r, f in zip(rows, frames):  # each row carries the estimate's distance and the truth's
        assert r["true_distance_m"] == pytest.approx(np.linalg.norm(f.T_cam_obj[:3, 3])) and 0.38 <= r["true_distance_m"] < 0.58
        shift_m = np.linalg.norm([r["tx_mm"], r["ty_mm"], r["tz_mm"]]) / 1000  # |(|t| - |t_true|)| <= |t - t_true|
        assert r["distance_m"] > 0 and abs(r["distance_m"] - r["true_distance_m"]) <= shift_m + 1e-9
