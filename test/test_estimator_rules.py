"""The estimator's decision rules on hand-made cases: Eq. 1, the paper's update rule, input checks."""

import numpy as np
import pytest
import torch

from c2f_pose_ros.estimation.estimator import PAPER_THRESH, EstimatorConfig, eq1_loss, paper_update


def test_eq1_ignores_background_background_pixels():
    target = torch.zeros(3, 2, 2)
    target[0] = 1.0
    target[:, 0, 0] = torch.tensor([0.0, 1.0, 0.0])  # one object pixel of class 1
    pred = torch.zeros(1, 3, 2, 2)
    pred[0, 0] = 1.0  # all background
    # Only the object pixel is valid: error (0-1)^2 + (1-0)^2 = 2, over 1 valid pixel.
    assert eq1_loss(pred, target).item() == pytest.approx(2.0)
    pred2 = pred.clone()
    pred2[0, :, 1, 1] = torch.tensor([0.0, 0.0, 1.0])  # a false class-2 pixel becomes valid too
    assert eq1_loss(pred2, target).item() == pytest.approx((2.0 + 2.0) / 2)
    assert eq1_loss(torch.cat([pred, pred2]), target).shape == (2,)


def test_eq1_counts_a_soft_outline_outside_the_target_only_when_asked():
    """The paper's rule leaves out a target-background pixel wherever G's argmax is background, however much
    product probability G puts there; ``ignore_bg_prob`` counts it while G's background is below that."""
    target = torch.zeros(2, 1, 2)
    target[0, 0, 0] = 1.0  # background
    target[1, 0, 1] = 1.0  # product
    pred = torch.zeros(1, 2, 1, 2)
    pred[0, :, 0, 0] = torch.tensor([0.6, 0.4])  # G's soft outline outside the target: argmax background
    pred[0, :, 0, 1] = torch.tensor([0.4, 0.6])  # and inside it
    inside = 2 * 0.4**2
    assert eq1_loss(pred, target).item() == pytest.approx(inside)  # paper: only the inside pixel
    assert eq1_loss(pred, target, 0.95).item() == pytest.approx((inside + inside) / 2)
    assert eq1_loss(pred, target, 0.5).item() == pytest.approx(inside)  # 0.6 >= 0.5: left out again
    with pytest.raises(ValueError, match="eq1_ignore_bg_prob"):
        EstimatorConfig(eq1_ignore_bg_prob=1.0)


@pytest.mark.parametrize(
    "level,loss,eta_q,eta_t",
    [(0, 0.5, 0.01, 1e-4), (1, 0.1, 0.01, 1e-4), (2, 0.5, 0.03, 5e-4), (2, 0.1, 0.005, 1e-4), (4, 0.2, 0.03, 5e-4), (4, 0.19, 0.005, 1e-4)],
)
def test_paper_rates_by_level_and_loss(level, loss, eta_q, eta_t):
    q = np.array([[0.0, 0.0, 0.0, 1.0]])
    t = np.array([[0.0, 0.0, 0.5]])
    gq = np.array([[1.0, 0.0, 0.0, 0.0]])
    gt = np.array([[1.0, 1.0, 1.0]])
    none = np.zeros((1, 4), bool), np.zeros((1, 3), bool)
    q2, t2, fq, ft = paper_update(q, t, gq, gt, level, loss, *none)
    expected_q = np.array([-eta_q, 0, 0, 1.0]) / np.hypot(eta_q, 1.0)
    np.testing.assert_allclose(q2[0], expected_q)
    np.testing.assert_allclose(t2[0], t[0] - eta_t)
    # gq's zero components are below every threshold, so they freeze; the others do not.
    np.testing.assert_array_equal(fq[0], [False, True, True, True])
    assert not ft.any()


def test_paper_freezing_is_per_parameter_and_sticky():
    q = np.array([[0.1, 0.2, 0.3, 0.9]])
    t = np.array([[0.01, 0.02, 0.5]])
    thr = PAPER_THRESH[2]
    gq = np.array([[thr / 2, 1.0, thr * 2, 1.0]])
    gt = np.array([[thr / 10, 1.0, 1.0]])
    q2, t2, fq, ft = paper_update(q, t, gq, gt, 2, 0.5, np.zeros((1, 4), bool), np.zeros((1, 3), bool))
    np.testing.assert_array_equal(fq[0], [True, False, False, False])
    np.testing.assert_array_equal(ft[0], [True, False, False])
    assert t2[0, 0] == t[0, 0]  # the frozen translation did not move
    # Once frozen, a parameter stays frozen even when its gradient grows again.
    _, t3, fq3, ft3 = paper_update(q2, t2, np.ones((1, 4)), np.ones((1, 3)), 2, 0.5, fq, ft)
    assert fq3[0, 0] and ft3[0, 0] and t3[0, 0] == t2[0, 0]
    # The same rule on torch tensors gives the same numbers.
    qt, tt, _, _ = paper_update(torch.tensor(q), torch.tensor(t), torch.tensor(gq), torch.tensor(gt), 2, 0.5, torch.zeros(1, 4, dtype=torch.bool), torch.zeros(1, 3, dtype=torch.bool))
    np.testing.assert_allclose(qt.numpy(), q2)
    np.testing.assert_allclose(tt.numpy(), t2)


def test_config_validation_and_paper_preset():
    assert EstimatorConfig.paper().preset == "paper"
    with pytest.raises(ValueError, match="preset"):
        EstimatorConfig(preset="magic")
    with pytest.raises(ValueError, match="num_starts"):
        EstimatorConfig(num_starts=0)
