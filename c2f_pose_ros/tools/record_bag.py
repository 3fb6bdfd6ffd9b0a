"""Record synthetic camera sequences with ground truth into a rosbag2 (``c2f_record_bag``).

Each product gets a short sequence: a start pose in the picking area (resting on a stable
face) and a slow drift (a few degrees and millimetres per frame, like a hand-held or moving
camera), rendered as RGB by the synthesizer. Topics (the camera driver's names):

* ``/camera/color/image_raw`` (sensor_msgs/Image, rgb8) and ``/camera/color/camera_info``;
* ``/ground_truth/pose`` (geometry_msgs/PoseStamped, the product in the camera optical frame);
* ``/ground_truth/surface_mask`` (sensor_msgs/Image, mono8 class ids);
* ``/ground_truth/product`` (std_msgs/String).

With ``--cell`` every frame is instead a product placed on the grasp cell's table (each resting
face in turn, front face down included), seen by the cell's calibrated camera: replayed through
pose_node (``c2f_demo --poses-bag``) it gives ``c2f_bench_grasp --poses-bag`` its input.

``--appearance product`` (the default) prints every surface with the product's own design (as a
real SKU looks) in scenes the segmenter never trained on (held-out backgrounds, lights and
distractor textures); ``random`` gives each surface a random texture of any family (an unknown
product's look: the segmenter's hardest case, see ``c2f_bench_segmenter``'s unseen textures).

Example:
    c2f_record_bag --products sandwich riceball --frames 3 --camera 320x240 --out test/data/ci_bag
    c2f_record_bag --cell --frames 12 --out runs/cell_bag
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from sensor_msgs.msg import CameraInfo
from std_msgs.msg import Header, String

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import invert_transform, make_transform, rotation_about
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.rendering.rgb import RGBConfig, RGBSynthesizer
from c2f_pose_ros.ros.bag import BagWriter
from c2f_pose_ros.ros.conversions import image_from_array, pose_stamped

IMAGE_TOPIC = "/camera/color/image_raw"
INFO_TOPIC = "/camera/color/camera_info"
GT_POSE_TOPIC = "/ground_truth/pose"
GT_MASK_TOPIC = "/ground_truth/surface_mask"
GT_PRODUCT_TOPIC = "/ground_truth/product"
FRAME_ID = "camera_color_optical_frame"

# What the recorded products and scenes look like (``--appearance``).
APPEARANCES = {
    "product": RGBConfig.heldout(look_prob=1.0, max_distractors=1),
    "random": RGBConfig(max_distractors=1),
}


def d435_mode(text: str) -> PinholeCamera:
    """The RealSense D435 colour camera of a ``"WxH"`` mode (e.g. ``"640x480"``; ValueError otherwise)."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise ValueError(f"camera {text!r}: expected WxH, e.g. 640x480") from None
    return PinholeCamera.realsense_d435_color(w, h)


def camera_info_msg(camera: PinholeCamera, header: Header) -> CameraInfo:
    """A rectified CameraInfo (zero distortion) of ``camera``."""
    m = CameraInfo(header=header, width=camera.width, height=camera.height, distortion_model="plumb_bob")
    m.k = [camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0]
    m.p = [camera.fx, 0.0, camera.cx, 0.0, 0.0, camera.fy, camera.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    m.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    m.d = [0.0] * 5
    return m


def sequence_poses(product, n: int, rng: np.random.Generator, area: PickingArea) -> np.ndarray:
    """(n, 4, 4) ``T_cam_obj``: a resting start pose and a slow drift (<= 3 deg, 4 mm per frame)."""
    T = area.sample_resting(1, rng, product.resting_normals)[0]
    out = []
    for _ in range(n):
        out.append(T.copy())
        dR = rotation_about(rng.normal(size=3), np.radians(rng.uniform(0.5, 3.0)))
        dt = rng.normal(size=3)
        dt *= rng.uniform(0.001, 0.004) / np.linalg.norm(dt)
        T = make_transform(dR @ T[:3, :3], T[:3, 3] + dt)
    return np.stack(out)


def record(out: Path, products: list[str], frames: int, camera: PinholeCamera, rate_hz: float = 5.0, seed: int = 0, storage: str = "sqlite3",
           cell=None, appearance: str = "product") -> int:
    """Write the bag; returns the number of frames.

    Args:
        appearance: a key of :data:`APPEARANCES`.
        cell: a :class:`~c2f_pose_ros.grasping.cell.CellConfig`: instead of drifting sequences,
            each frame is a product placed on the cell's table (``cell_placements``) seen by the
            cell's calibrated camera, so the grasp benchmark can replay the estimates in the cell.
    """
    if appearance not in APPEARANCES:
        raise ValueError(f"appearance {appearance!r}: choose one of {sorted(APPEARANCES)}")
    rng = np.random.default_rng(seed)
    area = PickingArea()
    t_ns = 1_000_000_000
    step_ns = int(1e9 / rate_hz)
    count = 0
    # Products are seen from the native camera; the synthesizer renders in that camera directly.
    with BagWriter(out, storage=storage) as bag:
        for name in products:
            product = load_product(name)
            others = tuple(load_product(n) for n in SHIPPED if n != product.name)
            synth = RGBSynthesizer(product, APPEARANCES[appearance], distractors=others)
            if cell is None:
                poses = sequence_poses(product, frames, rng, area)
            else:
                from c2f_pose_ros.grasping.sim import cell_placements

                poses = [invert_transform(cell.T_base_cam) @ T for _, T in cell_placements(product, cell, frames, rng)]
            for T in poses:
                frame = synth.render(T, camera, rng)
                header = Header(frame_id=FRAME_ID)
                header.stamp.sec, header.stamp.nanosec = divmod(t_ns, 1_000_000_000)
                bag.write(INFO_TOPIC, camera_info_msg(camera, header), t_ns)
                bag.write(IMAGE_TOPIC, image_from_array(frame.rgb, "rgb8", header), t_ns)
                bag.write(GT_POSE_TOPIC, pose_stamped(T, header), t_ns)
                bag.write(GT_MASK_TOPIC, image_from_array(frame.labels, "mono8", header), t_ns)
                bag.write(GT_PRODUCT_TOPIC, String(data=product.name), t_ns)
                t_ns += step_ns
                count += 1
    return count


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, required=True, help="new rosbag2 folder")
    ap.add_argument("--products", nargs="*", default=list(SHIPPED))
    ap.add_argument("--frames", type=int, default=5, help="frames per product")
    ap.add_argument("--camera", default="640x480", help="WxH of a RealSense D435 colour mode (4:3 or 16:9)")
    ap.add_argument("--rate-hz", type=float, default=5.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--storage", choices=("sqlite3", "mcap"), default="sqlite3")
    ap.add_argument("--cell", action="store_true",
                    help="placements on the grasp cell's table seen by its camera (CellConfig defaults, as c2f_bench_grasp) instead of drifting sequences")
    ap.add_argument("--appearance", choices=sorted(APPEARANCES), default="product",
                    help="product: its own design in held-out scenes (as deployed); random: random surface textures")
    args = ap.parse_args(argv)
    try:
        camera = d435_mode(args.camera)
        cell = None
        if args.cell:
            from c2f_pose_ros.grasping.cell import CellConfig

            cell = CellConfig()
        n = record(args.out, args.products, args.frames, camera, args.rate_hz, args.seed, args.storage, cell, args.appearance)
    except (ValueError, KeyError, FileExistsError) as exc:
        ap.exit(2, f"c2f_record_bag: error: {exc}\n")
    print(f"wrote {n} frames to {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
