"""Quaternions and transforms against SciPy, on both the NumPy and the torch path."""

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from c2f_pose_ros.core import geometry as g


def _edge_quats(rng):
    """Random rotations plus the edge cases: identity, tiny angles, and angles at and near pi."""
    q = list(Rotation.random(200, random_state=1).as_quat())
    for axis in np.eye(3):
        for angle in (0.0, 1e-7, 1e-3, np.pi - 1e-6, np.pi):
            q.append(Rotation.from_rotvec(axis * angle).as_quat())
    q.append(Rotation.from_rotvec(np.array([1.0, 1.0, 1.0]) / np.sqrt(3) * np.pi).as_quat())
    return np.array(q)


def test_quat_to_matrix_matches_scipy(rng):
    q = _edge_quats(rng)
    np.testing.assert_allclose(g.quat_to_matrix(q), Rotation.from_quat(q).as_matrix(), atol=1e-12)


def test_matrix_to_quat_roundtrip_and_scipy(rng):
    q = _edge_quats(rng)
    R = Rotation.from_quat(q).as_matrix()
    q2 = g.matrix_to_quat(R)
    assert np.all(q2[..., 3] >= 0)
    np.testing.assert_allclose(g.quat_to_matrix(q2), R, atol=1e-12)
    ref = Rotation.from_matrix(R).as_quat()
    ref = np.where(ref[:, 3:4] < 0, -ref, ref)
    # Same rotation, same sign convention except where w == 0 (q and -q both valid).
    same = np.minimum(np.abs(q2 - ref).max(1), np.abs(q2 + ref).max(1))
    assert same.max() < 1e-9


def test_quat_multiply_composes_like_matrices():
    a, b = Rotation.random(50, random_state=2), Rotation.random(50, random_state=3)
    qab = g.quat_multiply(a.as_quat(), b.as_quat())
    np.testing.assert_allclose(g.quat_to_matrix(qab), (a * b).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(g.quat_to_matrix(g.quat_conjugate(a.as_quat())), a.inv().as_matrix(), atol=1e-12)


def test_transform_roundtrip(rng):
    R = Rotation.random(20, random_state=4).as_matrix()
    t = rng.normal(size=(20, 3))
    T = g.make_transform(R, t)
    np.testing.assert_allclose(g.invert_transform(T) @ T, np.broadcast_to(np.eye(4), T.shape), atol=1e-12)
    q, t2 = g.transform_to_pose(T)
    np.testing.assert_allclose(g.pose_to_transform(q, t2), T, atol=1e-12)
    p = rng.normal(size=(20, 7, 3))
    np.testing.assert_allclose(g.transform_points(T, p), np.einsum("nij,nkj->nki", R, p) + t[:, None], atol=1e-12)


def test_euler_matches_scipy_and_inverts():
    rot = Rotation.random(100, random_state=5)
    e = g.euler_xyz_from_matrix(rot.as_matrix())
    np.testing.assert_allclose(e, rot.as_euler("xyz"), atol=1e-9)
    np.testing.assert_allclose(g.matrix_from_euler_xyz(e), rot.as_matrix(), atol=1e-12)


def test_rotvec_roundtrip_near_zero_and_pi():
    for v in (np.array([1e-9, 0, 0]), np.array([0.0, 0.3, -0.2]), np.array([0.0, 0.0, np.pi - 1e-7])):
        np.testing.assert_allclose(g.rotvec_to_matrix(v), Rotation.from_rotvec(v).as_matrix(), atol=1e-9)
        np.testing.assert_allclose(g.rotvec_to_matrix(g.matrix_to_rotvec(g.rotvec_to_matrix(v))), g.rotvec_to_matrix(v), atol=1e-9)


def test_torch_path_equals_numpy_and_has_gradients():
    q = Rotation.random(10, random_state=6).as_quat() * 1.7  # not unit: quat_to_matrix normalises
    Rn = g.quat_to_matrix(q)
    qt = torch.tensor(q, dtype=torch.float64, requires_grad=True)
    Rt = g.quat_to_matrix(qt)
    np.testing.assert_allclose(Rt.detach().numpy(), Rn, atol=1e-12)
    assert torch.autograd.gradcheck(lambda x: g.quat_to_matrix(x), (qt,))
    np.testing.assert_allclose(g.geodesic_angle(Rt, Rt).detach().numpy(), 0.0, atol=1e-6)


def test_look_at_rotation_is_a_rotation_with_forward_z():
    for f in ([0, 0, 1], [0, 0, -1], [0, -1, 0], [0.3, -0.2, 0.9]):
        R = g.look_at_rotation(f)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
        np.testing.assert_allclose(R[:, 2], np.asarray(f) / np.linalg.norm(f), atol=1e-12)


def test_viewing_rotations_look_from_evenly_spread_directions():
    """Their optical axes in the object frame are the sphere's directions; every direction of the sphere
    has one within the lattice's spacing (the codebook covers every view)."""
    R = g.viewing_rotations(500)
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(R), 1.0)
    axes = np.swapaxes(R, -1, -2) @ np.array([0.0, 0.0, 1.0])
    np.testing.assert_allclose(axes, g.sphere_directions(500), atol=1e-12)
    probe = Rotation.random(2000, random_state=0).apply([0.0, 0.0, 1.0])
    worst = np.degrees(np.arccos(np.clip((probe @ axes.T).max(axis=1), -1.0, 1.0))).max()
    spacing = np.degrees(np.sqrt(4 * np.pi / 500))  # the side of a cell of equal area
    assert worst < spacing, (worst, spacing)


def test_bad_shapes_raise_clear_errors():
    with pytest.raises(ValueError, match=r"\(\.\.\., 4\)"):
        g.quat_to_matrix(np.zeros(3))
    with pytest.raises(ValueError, match="3, 3"):
        g.matrix_to_quat(np.zeros((2, 3)))


def test_quat_to_matrix_first_called_under_inference_mode_still_back_propagates():
    """The constant matrix it keeps per dtype is made as a normal tensor even under inference mode (the
    estimator's codebook runs there first), so autograd can save it later."""
    g._QUAT_OUTER_TO_MATRIX_T.clear()
    with torch.inference_mode():
        g.quat_to_matrix(torch.randn(3, 4))
    q = torch.randn(3, 4, requires_grad=True)
    g.quat_to_matrix(q).sum().backward()
    assert torch.isfinite(q.grad).all()


def test_geodesic_angle_is_exact_near_zero_and_pi():
    R = Rotation.random(20, random_state=3).as_matrix()
    for angle in (1e-9, 1e-4, 0.5, np.pi - 1e-6):
        turn = Rotation.from_rotvec(np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8]) * angle).as_matrix()
        np.testing.assert_allclose(g.geodesic_angle(R, R @ turn), angle, rtol=1e-6, atol=1e-12)
        torch.testing.assert_close(g.geodesic_angle(torch.tensor(R), torch.tensor(R @ turn)), torch.full((20,), angle, dtype=torch.float64), rtol=1e-6, atol=1e-12)
