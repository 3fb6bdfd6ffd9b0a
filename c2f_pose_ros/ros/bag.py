"""rosbag2 files (sqlite3 or mcap) read and written with ``rosbags``, messages as rclpy types.

Messages are (de)serialised by rclpy itself (CDR), so what is written is byte-for-byte what
a node would publish; ``rosbags`` writes the rosbag2 container and the type metadata
(definitions and RIHS01 hashes of ROS 2 Jazzy), so ``ros2 bag play`` and Foxglove read the
files too.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator
from pathlib import Path

from rclpy.serialization import deserialize_message, serialize_message
from rosbags.rosbag2 import Reader, StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

_TYPESTORE = get_typestore(Stores.ROS2_JAZZY)


def msg_class(msgtype: str):
    """The rclpy message class of ``"pkg/msg/Name"``."""
    pkg, kind, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


def msgtype_of(msg) -> str:
    """``"pkg/msg/Name"`` of an rclpy message instance."""
    mod = type(msg).__module__.split(".")
    return f"{mod[0]}/{mod[1]}/{type(msg).__name__}"


class BagWriter:
    """Write rclpy messages into a new rosbag2 folder.

    Example:
        >>> with BagWriter("out/bag", storage="mcap") as bag:
        ...     bag.write("/camera/color/image_raw", image_msg, t_ns)
    """

    def __init__(self, path: str | Path, storage: str = "sqlite3") -> None:
        if storage not in ("sqlite3", "mcap"):
            raise ValueError(f"storage must be 'sqlite3' or 'mcap', got {storage!r}")
        self.path = Path(path)
        if self.path.exists():
            raise FileExistsError(f"{self.path} exists; rosbag2 writes a new folder")
        plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
        self._writer = Writer(self.path, version=8, storage_plugin=plugin)
        self._conns: dict[str, object] = {}

    def __enter__(self) -> BagWriter:
        self._writer.open()
        return self

    def __exit__(self, *exc) -> None:
        self._writer.close()

    def write(self, topic: str, msg, t_ns: int) -> None:
        """Append ``msg`` on ``topic`` at bag time ``t_ns`` (nanoseconds)."""
        if topic not in self._conns:
            self._conns[topic] = self._writer.add_connection(topic, msgtype_of(msg), typestore=_TYPESTORE)
        self._writer.write(self._conns[topic], int(t_ns), serialize_message(msg))


def read_bag(path: str | Path, topics: list[str] | None = None) -> Iterator[tuple[str, int, object]]:
    """Yield ``(topic, t_ns, rclpy message)`` in bag time order.

    Raises:
        FileNotFoundError: no bag at ``path``.
    """
    path = Path(path)
    if not (path / "metadata.yaml").is_file():
        raise FileNotFoundError(f"{path} is not a rosbag2 folder (no metadata.yaml)")
    with Reader(path) as reader:
        conns = [c for c in reader.connections if topics is None or c.topic in topics]
        classes = {c.id: msg_class(c.msgtype) for c in conns}
        for conn, t_ns, raw in reader.messages(connections=conns):
            yield conn.topic, t_ns, deserialize_message(bytes(raw), classes[conn.id])


def bag_topics(path: str | Path) -> dict[str, str]:
    """``{topic: msgtype}`` of a bag."""
    with Reader(Path(path)) as reader:
        return {c.topic: c.msgtype for c in reader.connections}
