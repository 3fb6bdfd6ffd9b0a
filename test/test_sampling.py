"""Random poses in the picking area."""

import numpy as np
import pytest

from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.products import load_product


def test_translations_stay_in_the_box(rng):
    area = PickingArea()
    T = area.sample_free(500, rng)
    for axis, (lo, hi) in enumerate((area.x_range_m, area.y_range_m, area.z_range_m)):
        assert lo <= T[:, axis, 3].min() and T[:, axis, 3].max() <= hi
    np.testing.assert_allclose(np.linalg.det(T[:, :3, :3]), 1.0, atol=1e-9)


def test_resting_poses_put_a_resting_face_on_the_table(rng, product):
    area = PickingArea()
    T = area.sample_resting(200, rng, product.resting_normals)
    down = -np.asarray(area.table_up_cam)
    normals_cam = np.einsum("nij,kj->nki", T[:, :3, :3], product.resting_normals)
    best = (normals_cam @ down).max(axis=1)
    np.testing.assert_allclose(best, 1.0, atol=1e-9)


def test_mixed_sampling_and_validation(rng):
    p = load_product("sandwich")
    T = PickingArea(resting_fraction=0.5).sample(10, rng, p.resting_normals)
    assert T.shape == (10, 4, 4)
    with pytest.raises(ValueError, match="z_range_m"):
        PickingArea(z_range_m=(0.0, 0.3))
    with pytest.raises(ValueError, match="unit"):
        PickingArea(table_up_cam=(0.0, 0.0, -2.0))
