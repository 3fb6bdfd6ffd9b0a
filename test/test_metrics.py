"""Pose errors on hand-made cases, including symmetric products."""

import numpy as np
import pytest

from c2f_pose_ros.core.geometry import make_transform, rotation_about
from c2f_pose_ros.core.metrics import add, add_s, class_ious, mspd, mssd, per_axis_errors, rotation_error_deg, score_pose
from c2f_pose_ros.products import load_product

T_GT = make_transform(rotation_about([0.2, 1.0, 0.3], 0.7), [0.01, -0.02, 0.45])


def test_identical_poses_score_zero(view320):
    p = load_product("sandwich")
    s = score_pose(T_GT, T_GT, p.sample_points(500), view320)
    assert max(abs(v) for v in vars(s).values()) < 1e-6


@pytest.mark.parametrize("axis,key", [([1, 0, 0], "rx_deg"), ([0, 1, 0], "ry_deg"), ([0, 0, 1], "rz_deg")])
def test_per_axis_rotation_error_on_one_axis(axis, key):
    T_gt = make_transform(np.eye(3), [0, 0, 0.5])
    T_est = make_transform(rotation_about(axis, np.radians(10.0)), [0, 0, 0.5])
    e = per_axis_errors(T_est, T_gt)
    assert e[key] == pytest.approx(10.0, abs=1e-6)
    assert sum(v for k, v in e.items() if k != key) == pytest.approx(0.0, abs=1e-6)


def test_per_axis_errors_wrap_around_180():
    T_gt = make_transform(rotation_about([0, 0, 1], np.radians(175.0)), [0, 0, 0.5])
    T_est = make_transform(rotation_about([0, 0, 1], np.radians(-175.0)), [0, 0, 0.5])
    assert per_axis_errors(T_est, T_gt)["rz_deg"] == pytest.approx(10.0, abs=1e-6)


def test_per_axis_errors_are_small_for_a_small_error_at_gimbal_lock():
    """A pose pitched 89 deg (x-y-z Euler angles ill-conditioned) estimated 3 deg off: no axis may
    show more than the 3 deg (differencing each pose's Euler angles gave tens of degrees)."""
    T_gt = make_transform(rotation_about([0, 1, 0], np.radians(89.0)) @ rotation_about([1, 0, 0], 0.4), [0, 0, 0.5])
    T_est = make_transform(rotation_about([0.3, 0.2, 1.0], np.radians(3.0)) @ T_gt[:3, :3], [0, 0, 0.5])
    e = per_axis_errors(T_est, T_gt)
    assert max(e["rx_deg"], e["ry_deg"], e["rz_deg"]) <= 3.0 + 1e-6
    assert rotation_error_deg(T_est, T_gt) == pytest.approx(3.0, abs=1e-6)


def test_translation_errors_in_mm():
    T_est = T_GT.copy()
    T_est[:3, 3] += [0.001, -0.002, 0.004]
    e = per_axis_errors(T_est, T_GT)
    assert (e["tx_mm"], e["ty_mm"], e["tz_mm"]) == pytest.approx((1.0, 2.0, 4.0))


def test_symmetric_lunchbox_half_turn_is_no_error(view320):
    p = load_product("lunchbox")
    S = p.symmetry_transforms()
    flipped = T_GT @ make_transform(rotation_about([0, 1, 0], np.pi), [0, 0, 0])
    pts = p.sample_points(800)
    assert rotation_error_deg(flipped, T_GT) == pytest.approx(180.0, abs=1e-6)
    assert rotation_error_deg(flipped, T_GT, S) == pytest.approx(0.0, abs=1e-6)
    assert max(per_axis_errors(flipped, T_GT, S).values()) < 1e-6
    assert mssd(flipped, T_GT, pts, S) == pytest.approx(0.0, abs=1e-9)
    assert mspd(flipped, T_GT, pts, view320, S) == pytest.approx(0.0, abs=1e-6)
    assert mssd(flipped, T_GT, pts) > 0.15  # without symmetries: about the box length
    # ADD punishes the flip, ADD-S does not (the surface maps onto itself).
    assert add(flipped, T_GT, pts) > 0.05
    assert add_s(flipped, T_GT, pts) < 0.1 * add(flipped, T_GT, pts)  # sample spacing only


def test_add_of_a_pure_translation_is_its_length():
    pts = load_product("riceball").sample_points(300)
    T_est = T_GT.copy()
    T_est[:3, 3] += [0.003, 0.004, 0.0]
    assert add(T_est, T_GT, pts) == pytest.approx(0.005)
    assert mssd(T_est, T_GT, pts) == pytest.approx(0.005)


def test_mspd_of_a_lateral_shift(view320):
    pts = load_product("riceball").sample_points(300)
    T_gt = make_transform(np.eye(3), [0.0, 0.0, 0.41])
    T_est = make_transform(np.eye(3), [0.001, 0.0, 0.41])
    # 1 mm at depth z is f / z px; the maximum is at the nearest point.
    z_near = 0.41 + pts[:, 2].min()
    assert mspd(T_est, T_gt, pts, view320) == pytest.approx(410.0 * 0.001 / z_near)


def test_symmetries_shape_checked():
    with pytest.raises(ValueError, match="K, 4, 4"):
        rotation_error_deg(T_GT, T_GT, np.eye(3))


def test_class_ious_sum_over_the_set_and_skip_background():
    pred = np.array([[[0, 1, 1], [2, 2, 0]], [[1, 0, 0], [3, 3, 3]]])
    gt = np.array([[[0, 1, 2], [2, 2, 2]], [[1, 1, 0], [3, 0, 0]]])
    ious, unions = class_ious(pred, gt, 5)
    # class 1: 2 shared of 4 pixels; class 2: 2 of 4; class 3: 1 of 3; class 4: absent from both
    np.testing.assert_allclose(ious, [2 / 4, 2 / 4, 1 / 3, 0.0])
    np.testing.assert_array_equal(unions, [4, 4, 3, 0])
