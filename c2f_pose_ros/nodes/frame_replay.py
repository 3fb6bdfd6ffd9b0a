"""frame_replay: publish recorded frames from a rosbag2 on the topics a camera driver uses (the sim flag).

Reads a rosbag2 (sqlite3 or mcap) and publishes every message on its recorded topic name made
relative (``/camera/color/image_raw`` -> ``camera/color/image_raw``), so namespaces and
``--ros-args -r`` remap it. Header stamps are kept as recorded. Timing is the recorded one
(scaled by ``speed``) or a fixed ``rate_hz`` per frame; ``loop`` starts over at the end;
``~/start`` and ``~/stop`` (std_srvs/Trigger) resume and pause.
"""

from __future__ import annotations

import dataclasses
import threading
import time
from dataclasses import dataclass

from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from std_srvs.srv import Trigger

from c2f_pose_ros.ros.bag import bag_topics, msg_class, read_bag
from c2f_pose_ros.ros.params import ParamSpec, declare_from_config
from c2f_pose_ros.ros.runtime import run_node, stream_qos


@dataclass(frozen=True)
class ReplayConfig:
    """frame_replay's settings."""

    bag_path: str = ""
    rate_hz: float = 0.0
    speed: float = 1.0
    loop: bool = False
    autostart: bool = True
    reliability: str = "reliable"
    start_delay_s: float = 0.5


SPECS = {
    "bag_path": ParamSpec("rosbag2 folder to replay (sqlite3 or mcap).", read_only=True),
    "rate_hz": ParamSpec("Frames per second; 0: the recorded timing.", (0.0, 1000.0)),
    "speed": ParamSpec("Factor on the recorded timing (rate_hz = 0).", (0.01, 100.0)),
    "loop": ParamSpec("Start over at the end of the bag."),
    "autostart": ParamSpec("Start publishing at once (else wait for ~/start).", read_only=True),
    "reliability": ParamSpec("QoS reliability of the published topics (reliable also reaches best-effort subscribers).", read_only=True, choices=("reliable", "best_effort")),
    "start_delay_s": ParamSpec("Wait before the first frame, so subscribers can connect.", (0.0, 60.0), read_only=True),
}


def _frames(messages):
    """Group ``(topic, t_ns, msg)`` by bag time: one frame = everything recorded at one instant."""
    t_cur, batch = None, []
    for topic, t_ns, msg in messages:
        if batch and t_ns != t_cur:
            yield t_cur, batch
            batch = []
        t_cur = t_ns
        batch.append((topic, msg))
    if batch:
        yield t_cur, batch


class FrameReplay(Node):
    """Publishes a bag's messages with their recorded or a fixed timing."""

    def __init__(self, **kwargs) -> None:
        super().__init__("frame_replay", **kwargs)
        self.cfg = declare_from_config(self, ReplayConfig(), SPECS)
        if not self.cfg.bag_path:
            raise ValueError("parameter bag_path is required")
        qos = stream_qos(self.cfg.reliability, 10)
        self._pubs = {topic: self.create_publisher(msg_class(t), topic.lstrip("/"), qos) for topic, t in bag_topics(self.cfg.bag_path).items()}
        self._running = threading.Event()
        if self.cfg.autostart:
            self._running.set()
        self._alive = True
        self.frames = 0
        self.create_service(Trigger, "~/start", self._on_start)
        self.create_service(Trigger, "~/stop", self._on_stop)
        self.add_on_set_parameters_callback(self._on_params)
        self._thread = threading.Thread(target=self._play, name="replay", daemon=True)
        self._thread.start()
        self.get_logger().info(f"replaying {self.cfg.bag_path}: {sorted(self._pubs)}")

    def _on_params(self, params):
        self.cfg = dataclasses.replace(self.cfg, **{p.name: p.value for p in params if p.name in ("rate_hz", "speed", "loop")})
        return SetParametersResult(successful=True)

    def _on_start(self, request, response):
        self._running.set()
        response.success, response.message = True, "replaying"
        return response

    def _on_stop(self, request, response):
        self._running.clear()
        response.success, response.message = True, f"paused after {self.frames} frames"
        return response

    def _play(self) -> None:
        time.sleep(self.cfg.start_delay_s)
        while self._alive:
            prev_t, prev_wall = None, None
            for t_ns, msgs in _frames(read_bag(self.cfg.bag_path)):
                while self._alive and not self._running.wait(0.1):
                    prev_wall = None  # after a pause, do not try to catch up
                if not self._alive:
                    return
                if prev_wall is not None:
                    gap = 1.0 / self.cfg.rate_hz if self.cfg.rate_hz > 0 else (t_ns - prev_t) * 1e-9 / self.cfg.speed
                    time.sleep(max(0.0, gap - (time.monotonic() - prev_wall)))
                prev_t, prev_wall = t_ns, time.monotonic()
                try:
                    for topic, msg in msgs:
                        self._pubs[topic].publish(msg)
                except Exception:
                    if not self.context.ok():
                        return  # shutting down (Ctrl-C): the publishers are gone
                    raise
                self.frames += 1
            if not self.cfg.loop:
                self.get_logger().info(f"end of bag after {self.frames} frames")
                return

    def destroy_node(self):
        self._alive = False
        self._running.set()
        self._thread.join(timeout=2.0)
        return super().destroy_node()


def main(args=None) -> None:
    run_node(FrameReplay, args, threads=1)


if __name__ == "__main__":
    main()
