"""Label preview sheets: a product's surface classes seen from several sides, with a legend."""

from __future__ import annotations

import cv2
import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import look_at_rotation, make_transform
from c2f_pose_ros.products.model import Product
from c2f_pose_ros.rendering.raycast import LabelRenderer, colorize

# Viewing directions (object frame, from the object towards the camera) of the sheet.
VIEW_DIRS = np.array([[0.5, 0.6, 1.0], [-0.6, 0.5, -1.0], [1.0, -0.6, 0.3], [-0.8, -0.7, 0.5], [0.0, 1.0, 0.15], [0.2, -1.0, -0.3]])


def view_pose(product: Product, direction_obj, camera: PinholeCamera, fill: float = 0.7) -> np.ndarray:
    """``T_cam_obj`` that looks at the product from ``direction_obj`` so it fills ``fill`` of the view."""
    d = np.asarray(direction_obj, float)
    d /= np.linalg.norm(d)
    R_obj_cam = look_at_rotation(-d, up_hint=(0.0, 1.0, 0.0))
    dist = product.diameter_m / 2 / np.tan(np.arctan(camera.width / 2 / camera.fx) * fill)
    T_obj_cam = make_transform(R_obj_cam, d * dist)
    return np.linalg.inv(T_obj_cam)


def label_sheet(product: Product, size: int = 240, views=VIEW_DIRS) -> np.ndarray:
    """(H, W, 3) uint8 RGB sheet: one coloured label rendering per view, then a legend row."""
    cam = PinholeCamera(size, size, size * 1.2, size * 1.2, size / 2 - 0.5, size / 2 - 0.5)
    r = LabelRenderer(product)
    tiles = []
    for d in views:
        img = colorize(r.render_labels(view_pose(product, d, cam), cam), product.palette).copy()
        img[img.sum(axis=2) == 0] = 255
        tiles.append(img)
    row = np.concatenate(tiles, axis=1)
    legend = np.full((28 * ((len(product.classes) + 2) // 3) + 8, row.shape[1], 3), 255, np.uint8)
    cv2.putText(legend, product.name, (8, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (0, 0, 0), 2, cv2.LINE_AA)
    for i, c in enumerate(product.classes):
        x = 180 + (i % 3) * 260
        y = 8 + 28 * (i // 3)
        cv2.rectangle(legend, (x, y), (x + 20, y + 18), tuple(int(v) for v in c.color), -1)
        label = f"{c.id} {c.name}" + (" (front)" if c.id == product.front_class else "")
        cv2.putText(legend, label, (x + 28, y + 15), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (0, 0, 0), 1, cv2.LINE_AA)
    return np.concatenate([row, legend], axis=0)


def save_rgb(path, rgb: np.ndarray) -> None:
    """Write an RGB uint8 image to ``path`` (PNG/JPEG by extension)."""
    if not cv2.imwrite(str(path), np.ascontiguousarray(rgb[..., ::-1])):
        raise OSError(f"cannot write image {path}")
