"""What every node's ``main`` does, and the QoS profiles the nodes choose from (written once)."""

from __future__ import annotations

import rclpy
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy


def stream_qos(reliability: str, depth: int) -> QoSProfile:
    """KEEP_LAST ``depth``, volatile, ``"best_effort"`` (sensor data) or ``"reliable"``."""
    return QoSProfile(
        depth=depth,
        history=HistoryPolicy.KEEP_LAST,
        reliability=ReliabilityPolicy.BEST_EFFORT if reliability == "best_effort" else ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.VOLATILE,
    )


def run_node(node_factory, args=None, threads: int = 2) -> None:
    """Init rclpy, build the node, spin a multi-threaded executor, and shut down cleanly.

    A bad configuration (missing weights or product, an invalid parameter) is logged as one
    fatal line and exits with status 1, without a traceback.
    """
    rclpy.init(args=args)
    node = None
    try:
        node = node_factory()
        executor = MultiThreadedExecutor(num_threads=threads)
        executor.add_node(node)
        for extra in getattr(node, "extra_nodes", []):  # e.g. the grasp node's in-process frame replay
            executor.add_node(extra)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (FileNotFoundError, KeyError, ValueError) as exc:
        rclpy.logging.get_logger(getattr(node_factory, "__name__", "node")).fatal(str(exc))
        raise SystemExit(1) from None
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
