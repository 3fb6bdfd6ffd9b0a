"""Pure converters between ROS messages and the core's plain data (no rclpy, no node state).

Every converter that reads a message validates it and raises ``ValueError`` with a message
fit for a log line; the nodes turn those into throttled warnings, never crashes.
"""

from __future__ import annotations

import numpy as np
from geometry_msgs.msg import Point, Pose, PoseStamped, Quaternion
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, matrix_to_quat, quat_to_matrix

# Encodings a camera driver publishes that the segmenter accepts: channels and RGB channel order.
COLOR_ENCODINGS = {"rgb8": (3, (0, 1, 2)), "bgr8": (3, (2, 1, 0)), "rgba8": (4, (0, 1, 2)), "bgra8": (4, (2, 1, 0))}
MAX_SIDE_PX = 8192


def _check_image(msg: Image, channels: int) -> None:
    if msg.width == 0 or msg.height == 0:
        raise ValueError(f"empty image ({msg.width}x{msg.height})")
    if msg.width > MAX_SIDE_PX or msg.height > MAX_SIDE_PX:
        raise ValueError(f"image too large ({msg.width}x{msg.height} > {MAX_SIDE_PX})")
    if msg.step < msg.width * channels:
        raise ValueError(f"step {msg.step} < width {msg.width} x {channels} bytes")
    if len(msg.data) < msg.step * msg.height:
        raise ValueError(f"data has {len(msg.data)} bytes, step x height needs {msg.step * msg.height}")


def image_to_rgb(msg: Image) -> np.ndarray:
    """(H, W, 3) uint8 RGB from an rgb8/bgr8/rgba8/bgra8 image (a copy)."""
    if msg.encoding not in COLOR_ENCODINGS:
        raise ValueError(f"unsupported encoding {msg.encoding!r}; expected one of {sorted(COLOR_ENCODINGS)}")
    channels, order = COLOR_ENCODINGS[msg.encoding]
    _check_image(msg, channels)
    buf = np.frombuffer(bytes(msg.data), dtype=np.uint8, count=msg.step * msg.height).reshape(msg.height, msg.step)
    img = buf[:, : msg.width * channels].reshape(msg.height, msg.width, channels)
    return np.ascontiguousarray(img[..., list(order)])


def mask_from_image(msg: Image) -> np.ndarray:
    """(H, W) uint8 class ids from a mono8 (or 8UC1) surface mask."""
    if msg.encoding not in ("mono8", "8UC1"):
        raise ValueError(f"surface_mask must be mono8, got {msg.encoding!r}")
    _check_image(msg, 1)
    buf = np.frombuffer(bytes(msg.data), dtype=np.uint8, count=msg.step * msg.height).reshape(msg.height, msg.step)
    return np.ascontiguousarray(buf[:, : msg.width])


def image_from_array(array: np.ndarray, encoding: str, header: Header) -> Image:
    """An Image message from (H, W) mono8 or (H, W, 3) rgb8 uint8 data."""
    a = np.ascontiguousarray(array, dtype=np.uint8)
    channels = 1 if a.ndim == 2 else a.shape[2]
    msg = Image(header=header, height=a.shape[0], width=a.shape[1], encoding=encoding, is_bigendian=0, step=a.shape[1] * channels)
    msg.data = a.tobytes()
    return msg


def camera_from_info(msg: CameraInfo) -> PinholeCamera:
    """The pinhole camera of a CameraInfo (see :meth:`PinholeCamera.from_camera_info`)."""
    return PinholeCamera.from_camera_info(msg)


def pose_from_transform(T: np.ndarray) -> Pose:
    """A geometry_msgs/Pose from ``T_a_b`` (4, 4), metres; quaternion XYZW."""
    q = matrix_to_quat(np.asarray(T, dtype=np.float64)[:3, :3])
    return Pose(
        position=Point(x=float(T[0, 3]), y=float(T[1, 3]), z=float(T[2, 3])),
        orientation=Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3])),
    )


def transform_from_pose(pose: Pose) -> np.ndarray:
    """``T_a_b`` (4, 4) from a geometry_msgs/Pose (the quaternion is normalised; a zero one is refused)."""
    q = np.array([pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w])
    t = np.array([pose.position.x, pose.position.y, pose.position.z])
    if not (np.all(np.isfinite(q)) and np.all(np.isfinite(t))) or np.linalg.norm(q) < 1e-6:
        raise ValueError(f"invalid pose: q={q.tolist()}, t={t.tolist()}")
    return make_transform(quat_to_matrix(q), t)


def pose_stamped(T: np.ndarray, header: Header) -> PoseStamped:
    """A PoseStamped of ``T`` with ``header`` (stamp and frame_id of the source image)."""
    return PoseStamped(header=header, pose=pose_from_transform(T))


def product_marker(triangles_obj: np.ndarray, face_colors: np.ndarray, T: np.ndarray, header: Header, ns: str, marker_id: int = 0) -> Marker:
    """A TRIANGLE_LIST marker of the product mesh at ``T``, each triangle in its class colour.

    Args:
        triangles_obj: (F, 3, 3) triangles in the object frame, metres.
        face_colors: (F, 3) uint8 RGB per triangle.
    """
    m = Marker(header=header, ns=ns, id=marker_id, type=Marker.TRIANGLE_LIST, action=Marker.ADD)
    m.pose = pose_from_transform(T)
    m.scale.x = m.scale.y = m.scale.z = 1.0
    m.color = ColorRGBA(r=1.0, g=1.0, b=1.0, a=0.8)
    pts = triangles_obj.reshape(-1, 3)
    m.points = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in pts]
    cols = np.repeat(np.asarray(face_colors, dtype=np.float64) / 255.0, 3, axis=0)
    m.colors = [ColorRGBA(r=float(c[0]), g=float(c[1]), b=float(c[2]), a=0.8) for c in cols]
    return m


def stamp_seconds(header: Header) -> float:
    """Header stamp as float seconds."""
    return header.stamp.sec + header.stamp.nanosec * 1e-9
