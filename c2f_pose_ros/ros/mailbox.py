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
