"""Real processes over real DDS for the node tests: start a node, talk to it from this process.

Every test module gets its own ROS_DOMAIN_ID so tests cannot hear each other.
"""

from __future__ import annotations

import contextlib
import os

import rclpy
from rclpy.node import Node

from c2f_pose_ros.ros.processes import spin_until, start_node, stop_node  # noqa: F401  (re-exported for the tests)


def free_domain_id(seed: int) -> int:
    """A ROS_DOMAIN_ID for this test process (1..100), distinct per module seed."""
    return 1 + (os.getpid() * 7 + seed) % 100


@contextlib.contextmanager
def ros_test_node(name: str, seed: int):
    """rclpy initialised on this module's own domain, and a node to talk from: ``(node, domain_id)``."""
    domain = free_domain_id(seed)
    rclpy.init(domain_id=domain)
    node = Node(name)
    try:
        yield node, domain
    finally:
        node.destroy_node()
        rclpy.shutdown()
