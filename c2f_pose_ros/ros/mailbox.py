"""A one-item mailbox between a subscription callback and a worker thread."""

from __future__ import annotations

import threading


class LatestSlot:
    """A one-item mailbox: a new item replaces an unread one (the backlog is dropped)."""

    def __init__(self) -> None:
        self._cv = threading.Condition()
        self._item = None
        self.dropped = 0

    def put(self, item) -> None:
        with self._cv:
            if self._item is not None:
                self.dropped += 1
            self._item = item
            self._cv.notify()

    def take(self, timeout: float):
        with self._cv:
            if self._item is None:
                self._cv.wait(timeout)
            item, self._item = self._item, None
            return item


class FrameWorker:
    """A thread that hands the latest item of a :class:`LatestSlot` to ``handle``, off the executor.

    An exception from ``handle`` is logged and the worker goes on with the next item (a bad frame
    never stops a node), except once the node's context has shut down (Ctrl-C while a frame is in
    flight: the publishers are gone), when the worker ends quietly.
    """

    def __init__(self, node, handle, name: str) -> None:
        self.slot = LatestSlot()
        self._node, self._handle, self._running = node, handle, True
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()

    def put(self, item) -> None:
        self.slot.put(item)

    def _run(self) -> None:
        while self._running:
            item = self.slot.take(timeout=0.2)
            if item is None:
                continue
            try:
                self._handle(item)
            except Exception as exc:
                if not self._running or not self._node.context.ok():
                    return
                self._node.get_logger().error(f"{self._thread.name}: {type(exc).__name__}: {exc}", throttle_duration_sec=2.0)

    def stop(self, timeout_s: float = 5.0) -> None:
        self._running = False
        self._thread.join(timeout=timeout_s)
