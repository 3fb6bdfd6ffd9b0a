"""Pinhole camera: CameraInfo, exact crop/resize of the intrinsics, projection."""

from types import SimpleNamespace

import numpy as np
import pytest

from c2f_pose_ros.core.camera import PinholeCamera, square_view_image
from c2f_pose_ros.core.geometry import make_transform, rotation_about
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer


def _pixel_after_crop_resize(uv, x0, y0, side, size):
    s = size / side
    return s * (uv - np.array([x0, y0]) + 0.5) - 0.5


@pytest.mark.parametrize("size", [20, 40, 80, 160, 320, 480])
def test_square_view_maps_projections_exactly(native_camera, rng, size):
    pts = np.column_stack([rng.uniform(-0.2, 0.2, 50), rng.uniform(-0.2, 0.2, 50), rng.uniform(0.3, 1.0, 50)])
    x0, y0, side = native_camera.square_crop_box()
    expected = _pixel_after_crop_resize(native_camera.project(pts), x0, y0, side, size)
    np.testing.assert_allclose(native_camera.square_view(size).project(pts), expected, atol=1e-9)


def test_resize_roundtrip_and_ray_projection(native_camera, rng):
    cam = native_camera.resized(1280, 960).resized(640, 480)
    np.testing.assert_allclose(cam.K, native_camera.K, atol=1e-9)
    uv = rng.uniform(0, 640, (30, 2))
    rays = native_camera.pixel_rays(uv[:, 0], uv[:, 1])
    np.testing.assert_allclose(native_camera.project(rays * 0.7), uv, atol=1e-9)


def test_from_camera_info_duck_typed_and_refuses_bad_input():
    info = SimpleNamespace(width=640, height=480, k=[615.0, 0, 319.5, 0, 615.0, 239.5, 0, 0, 1], d=[0.0] * 5)
    cam = PinholeCamera.from_camera_info(info)
    assert (cam.fx, cam.cy, cam.width) == (615.0, 239.5, 640)
    with pytest.raises(ValueError, match="distortion"):
        PinholeCamera.from_camera_info(SimpleNamespace(**{**info.__dict__, "d": [0.1, 0, 0, 0, 0]}))
    with pytest.raises(ValueError, match="size"):
        PinholeCamera.from_camera_info(SimpleNamespace(**{**info.__dict__, "width": 0}))
    with pytest.raises(ValueError, match="focal"):
        PinholeCamera.from_camera_info(SimpleNamespace(**{**info.__dict__, "k": [0.0] * 9}))


def test_points_behind_camera_project_to_nan(native_camera):
    uv = native_camera.project(np.array([[0.0, 0.0, -1.0], [0.0, 0.0, 1.0]]))
    assert np.isnan(uv[0]).all() and np.isfinite(uv[1]).all()


def test_square_view_image_matches_rendering_in_the_view(native_camera):
    """Cropping + nearest-resizing a native label image equals rendering in the square view."""
    r = LabelRenderer(load_product("lunchbox"))
    T = make_transform(rotation_about([1, 0.3, 0], 0.8), [0.02, -0.01, 0.45])
    native = r.render_labels(T, native_camera)
    for size in (160, 240):
        view = r.render_labels(T, native_camera.square_view(size))
        # 480 / 240 = 2: pixel centres of the view fall between native pixels, so allow the boundary.
        agree = (square_view_image(native, size, "nearest") == view).mean()
        assert agree > 0.995, (size, agree)
