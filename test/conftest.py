"""Shared fixtures: seeded generators, the shipped products, the default camera views."""

import numpy as np
import pytest

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.products import SHIPPED, load_product


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


@pytest.fixture(params=SHIPPED)
def product(request):
    return load_product(request.param)


@pytest.fixture
def native_camera():
    return PinholeCamera.realsense_d435_color(640, 480)


@pytest.fixture
def view320(native_camera):
    return native_camera.square_view(320)
