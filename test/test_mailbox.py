"""The mailbox and worker that sit between a node's subscriptions and its slow work."""

import threading
import time

from c2f_pose_ros.ros.mailbox import FrameWorker, LatestSlot


def test_slot_keeps_the_latest_item_and_counts_the_dropped_ones():
    slot = LatestSlot()
    for i in range(3):
        slot.put(i)
    assert slot.take(timeout=0.0) == 2
    assert slot.dropped == 2
    assert slot.take(timeout=0.01) is None


class _FakeContext:
    def __init__(self):
        self.alive = True

    def ok(self):
        return self.alive


class _FakeLogger:
    def __init__(self):
        self.errors = []

    def error(self, text, **_):
        self.errors.append(text)


class _FakeNode:
    def __init__(self):
        self.context, self.logger = _FakeContext(), _FakeLogger()

    def get_logger(self):
        return self.logger


def _wait(pred, timeout_s=2.0):
    end = time.monotonic() + timeout_s
    while not pred() and time.monotonic() < end:
        time.sleep(0.01)
    return pred()


def test_worker_logs_a_failing_item_and_goes_on():
    node, seen = _FakeNode(), []

    def handle(item):
        if item == "bad":
            raise ValueError("broken frame")
        seen.append(item)

    w = FrameWorker(node, handle, "test_worker")
    w.put("bad")
    assert _wait(lambda: node.logger.errors)
    w.put("good")
    assert _wait(lambda: seen == ["good"])
    w.stop()
    assert "ValueError: broken frame" in node.logger.errors[0]


def test_worker_ends_quietly_when_the_context_shuts_down_mid_item():
    node, started = _FakeNode(), threading.Event()

    def handle(item):
        started.set()
        node.context.alive = False  # Ctrl-C arrives while the frame is in flight
        raise RuntimeError("publisher's context is invalid")

    w = FrameWorker(node, handle, "test_worker")
    w.put(1)
    assert started.wait(2.0)
    assert _wait(lambda: not w._thread.is_alive())
    assert node.logger.errors == []
    w.stop()
