"""A fake UR e-Series controller on 127.0.0.1 for testing the ur_rtde backend (a test tool, not a robot simulator).

It speaks enough of three UR interfaces for the *unmodified* ur_rtde client library to connect,
upload its control script, move, set and read I/O:

* RTDE (port 30004): protocol version 2, controller version, output/input recipe setup by
  variable name, start/pause, data packages both ways (any number of clients);
* the dashboard server (29999): a welcome line and plain answers to its commands;
* the script port (30003): receiving ur_rtde's control script "starts the program".

Instead of running the uploaded URScript it emulates what ur_rtde's control script does with the
RTDE registers: the command id in ``input_int_register_0``, arguments in the double registers, the
"ready"/"done" handshake in ``output_int_register_0`` and the async-operation status in
``output_int_register_2``. Moves are interpolated in joint space (UR5e kinematics) at the commanded
speed. Tests can inject a protective stop, drop every connection, decide when the vacuum
input reports a seal, and put a surface at ``contact_z_m`` that contact detection (commands 62-64)
finds: the arm stops where the TCP reaches it. Every move command received is recorded in ``moves`` (so a test can assert
that nothing unsafe was ever sent).
"""

from __future__ import annotations

import os
import re
import socket
import struct
import sys
import threading
import time

import numpy as np

from c2f_pose_ros.grasping.robot import UR5eKinematics, transform_from_ur_pose, ur_pose_from_transform

RDY, DONE = 1, 2
_DEBUG = bool(os.environ.get("FAKE_UR_DEBUG"))
FMT = {"BOOL": "?", "UINT8": "B", "UINT32": "I", "UINT64": "Q", "INT32": "i", "DOUBLE": "d",
       "VECTOR3D": "3d", "VECTOR6D": "6d", "VECTOR6INT32": "6i", "VECTOR6UINT32": "6I"}
_V6 = "VECTOR6D"
TYPES = {
    "timestamp": "DOUBLE", "actual_q": _V6, "actual_qd": _V6, "target_q": _V6, "target_qd": _V6, "target_qdd": _V6,
    "target_current": _V6, "target_moment": _V6, "actual_current": _V6, "joint_control_output": _V6,
    "actual_TCP_pose": _V6, "actual_TCP_speed": _V6, "actual_TCP_force": _V6, "target_TCP_pose": _V6,
    "target_TCP_speed": _V6, "joint_temperatures": _V6, "actual_execution_time": "DOUBLE", "robot_mode": "INT32",
    "joint_mode": "VECTOR6INT32", "safety_mode": "INT32", "safety_status": "INT32", "actual_tool_accelerometer": "VECTOR3D",
    "speed_scaling": "DOUBLE", "target_speed_fraction": "DOUBLE", "actual_momentum": "DOUBLE", "actual_main_voltage": "DOUBLE",
    "actual_robot_voltage": "DOUBLE", "actual_robot_current": "DOUBLE", "actual_joint_voltage": _V6,
    "actual_digital_input_bits": "UINT64", "actual_digital_output_bits": "UINT64", "runtime_state": "UINT32",
    "robot_status_bits": "UINT32", "safety_status_bits": "UINT32", "standard_analog_input0": "DOUBLE",
    "standard_analog_input1": "DOUBLE", "standard_analog_output0": "DOUBLE", "standard_analog_output1": "DOUBLE",
    "output_bit_registers0_to_31": "UINT32", "output_bit_registers32_to_63": "UINT32", "payload": "DOUBLE",
    "payload_cog": "VECTOR3D", "script_control_line": "UINT32", "ft_raw_wrench": _V6, "tool_analog_input0": "DOUBLE",
    "tool_analog_input1": "DOUBLE", "tool_output_voltage": "INT32", "tool_output_current": "DOUBLE", "tool_temperature": "DOUBLE",
    "tool_mode": "UINT8", "tool_analog_input_types": "UINT8", "analog_io_types": "UINT8", "io_current": "DOUBLE",
    "euromap67_input_bits": "UINT32", "euromap67_output_bits": "UINT32", "elbow_position": "VECTOR3D", "elbow_velocity": "VECTOR3D",
    "standard_digital_output_mask": "UINT8", "standard_digital_output": "UINT8", "configurable_digital_output_mask": "UINT8",
    "configurable_digital_output": "UINT8", "tool_digital_output_mask": "UINT8", "tool_digital_output": "UINT8",
    "standard_analog_output_mask": "UINT8", "standard_analog_output_type": "UINT8", "standard_analog_output_0": "DOUBLE",
    "standard_analog_output_1": "DOUBLE", "speed_slider_mask": "UINT32", "speed_slider_fraction": "DOUBLE",
    "external_force_torque": _V6, "input_bit_registers0_to_31": "UINT32", "input_bit_registers32_to_63": "UINT32",
}


def rtde_type(name: str) -> str:
    if name in TYPES:
        return TYPES[name]
    if re.fullmatch(r"(input|output)_int_register_\d+", name):
        return "INT32"
    if re.fullmatch(r"(input|output)_double_register_\d+", name):
        return "DOUBLE"
    if re.fullmatch(r"(input|output)_bit_register_\d+", name):
        return "BOOL"
    return "NOT_FOUND"


def _packet(ptype: bytes, payload: bytes = b"") -> bytes:
    return struct.pack(">HB", 3 + len(payload), ptype[0]) + payload


def _recv_exact(sock: socket.socket, n: int) -> bytes:
    buf = b""
    while len(buf) < n:
        chunk = sock.recv(n - len(buf))
        if not chunk:
            raise ConnectionError("closed")
        buf += chunk
    return buf


class FakeURController:
    """The fake controller; ``start()`` opens the three ports on 127.0.0.1, ``stop()`` closes them.

    ur_rtde's Python bindings hold the GIL while they wait for the controller, so the fake must
    run in another process: use :class:`FakeURProcess` from tests.

    Args:
        q0: initial joint angles (radians).
        vacuum: what the vacuum sensor (digital input ``vacuum_input``) reads: ``"follow"`` (a seal
            whenever the suction output is on) or ``"never"`` (a failed seal).
        time_scale: simulated seconds per wall second for moves (>1 makes tests faster).
        ports: (rtde, dashboard, script); 0 picks free ports.
    """

    def __init__(self, q0, vacuum: str = "follow", suction_output: int = 0, vacuum_input: int = 0, time_scale: float = 5.0,
                 ports=(30004, 29999, 30003), contact_z_m: float | None = None) -> None:
        self.q = np.asarray(q0, dtype=np.float64)
        self.kin = UR5eKinematics(np.eye(4))
        self.tcp = np.eye(4)
        self.vacuum_mode, self.suction_output = vacuum, suction_output
        self.vacuum_input, self.time_scale, self.ports = vacuum_input, time_scale, ports
        self.lock = threading.RLock()
        self.in_int, self.in_double = {}, {}
        self.out_int = {0: RDY, 1: 0, 2: 0}
        self.out_double = {}
        self.digital_outputs = 0
        self.program_running = False
        self.protective_stop = False
        self.payload = (0.0, (0.0, 0.0, 0.0))
        self.moves: list[tuple] = []  # (kind, target, speed, acc)
        self.commands: list[int] = []
        self.dashboard_log: list[str] = []
        self._motion = None  # (q_from, q_to, t_start, duration)
        self.contact_z_m = contact_z_m  # a surface: contact detection fires when the TCP gets this low
        self.contact_detection = False
        self.contacted = False
        self._op_id = 0
        self._stop = threading.Event()
        self._socks: list[socket.socket] = []
        self._clients: list[socket.socket] = []
        self._threads: list[threading.Thread] = []

    # ------------------------------------------------------------------ test controls
    def digital_out(self, channel: int) -> bool:
        return bool(self.digital_outputs >> channel & 1)

    def inject_protective_stop(self) -> None:
        with self.lock:
            self.protective_stop = True
            self._motion = None

    def drop_connections(self) -> None:
        """Close every client connection (as a cable pull would); the servers keep listening."""
        with self.lock:
            clients, self._clients = self._clients, []
        for c in clients:
            try:
                c.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            c.close()

    @property
    def moving(self) -> bool:
        return self._motion is not None

    # ------------------------------------------------------------------ servers
    def start(self) -> FakeURController:
        handlers = (self._rtde_client, self._dashboard_client, self._script_client)
        for port, handler in zip(self.ports, handlers):
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            s.bind(("127.0.0.1", port))
            s.listen(8)
            s.settimeout(0.2)
            self._socks.append(s)
            self._spawn(self._accept, s, handler)
        self._spawn(self._tick)
        return self

    def stop(self) -> None:
        self._stop.set()
        self.drop_connections()
        for s in self._socks:
            s.close()
        for t in self._threads:
            t.join(timeout=2.0)

    def _spawn(self, fn, *args) -> None:
        t = threading.Thread(target=fn, args=args, daemon=True)
        t.start()
        self._threads.append(t)

    def _accept(self, server: socket.socket, handler) -> None:
        while not self._stop.is_set():
            try:
                conn, _ = server.accept()
            except TimeoutError:
                continue
            except OSError:
                return
            conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            with self.lock:
                self._clients.append(conn)
            self._spawn(self._guard, handler, conn)

    def _guard(self, handler, conn) -> None:
        try:
            handler(conn)
        except (ConnectionError, OSError, struct.error) as exc:
            if _DEBUG:
                print(f"fake_ur {handler.__name__} ended: {exc!r}", file=sys.stderr, flush=True)
        finally:
            conn.close()

    # ------------------------------------------------------------------ dashboard / script
    def _dashboard_client(self, conn: socket.socket) -> None:
        conn.sendall(b"Connected: Universal Robots Dashboard Server\n")
        f = conn.makefile("rb")
        for raw in f:
            cmd = raw.decode(errors="replace").strip()
            self.dashboard_log.append(cmd)
            low = cmd.lower()
            if low == "polyscopeversion":
                reply = "URSoftware 5.15.0.0 (Dec 2023)"
            elif low == "get serial number":
                reply = "20235500001"
            elif low == "get robot model":
                reply = "UR5"
            elif low == "robotmode":
                reply = "Robotmode: RUNNING"
            elif low == "safetystatus" or low == "safetymode":
                reply = "Safetystatus: PROTECTIVE_STOP" if self.protective_stop else "Safetystatus: NORMAL"
            elif low == "is in remote control":
                reply = "true"
            elif low == "unlock protective stop":
                self.protective_stop = False
                reply = "Protective stop releasing"
            elif low == "stop":
                self.program_running = False
                reply = "Stopped"
            elif low == "programstate":
                reply = "PLAYING rtde_control" if self.program_running else "STOPPED <unnamed>"
            else:
                reply = f"{cmd}: ok"
            conn.sendall((reply + "\n").encode())

    def _script_client(self, conn: socket.socket) -> None:
        buf = b""
        while not self._stop.is_set():
            chunk = conn.recv(65536)
            if not chunk:
                return
            buf += chunk
            if b"rtde_control" in buf and (b"\nend" in buf or buf.rstrip().endswith(b"end")):
                with self.lock:
                    self.program_running = True
                    self.out_int[0] = RDY
                buf = b""

    # ------------------------------------------------------------------ RTDE
    def _rtde_client(self, conn: socket.socket) -> None:
        out_recipe: tuple[int, list[str]] | None = None
        in_recipes: dict[int, list[str]] = {}
        period = 1 / 125
        sending = threading.Event()
        send_lock = threading.Lock()

        def sender():
            while not self._stop.is_set():
                if sending.is_set() and out_recipe is not None:
                    payload = struct.pack(">B", out_recipe[0]) + self._pack_outputs(out_recipe[1])
                    try:
                        with send_lock:
                            conn.sendall(_packet(b"U", payload))
                    except OSError:
                        return
                time.sleep(period)

        self._spawn(sender)
        while not self._stop.is_set():
            size, ptype = struct.unpack(">HB", _recv_exact(conn, 3))
            body = _recv_exact(conn, size - 3)
            t = bytes([ptype])
            if _DEBUG:
                print(f"fake_ur rtde <- {t!r} {body[:200]!r}", file=sys.stderr, flush=True)
            reply = None
            if t == b"V":
                reply = _packet(b"V", struct.pack(">B", 1))
            elif t == b"v":
                reply = _packet(b"v", struct.pack(">IIII", 5, 15, 0, 0))
            elif t == b"O":
                freq = struct.unpack(">d", body[:8])[0]
                period = 1.0 / max(1.0, min(freq, 125.0))
                names = [n for n in body[8:].decode().split(",") if n]
                out_recipe = (1, names)
                reply = _packet(b"O", struct.pack(">B", 1) + ",".join(rtde_type(n) for n in names).encode())
            elif t == b"I":
                names = [n for n in body.decode().split(",") if n]
                rid = len(in_recipes) + 1
                in_recipes[rid] = names
                reply = _packet(b"I", struct.pack(">B", rid) + ",".join(rtde_type(n) for n in names).encode())
            elif t == b"S":
                sending.set()
                reply = _packet(b"S", struct.pack(">B", 1))
            elif t == b"P":
                sending.clear()
                reply = _packet(b"P", struct.pack(">B", 1))
            elif t == b"U":
                rid = body[0]
                self._apply_inputs(in_recipes.get(rid, []), body[1:])
            if reply is not None:
                with send_lock:
                    conn.sendall(reply)

    def _pack_outputs(self, names: list[str]) -> bytes:
        with self.lock:
            out = b""
            for n in names:
                typ = rtde_type(n)
                out += struct.pack(">" + FMT.get(typ, "d"), *np.atleast_1d(self._value(n, typ)).tolist())
            return out

    def _value(self, name: str, typ: str):
        T = self.kin.fk(self.q) @ self.tcp
        m = re.fullmatch(r"output_(int|double)_register_(\d+)", name)
        if m:
            reg = self.out_int if m.group(1) == "int" else self.out_double
            return reg.get(int(m.group(2)), 0)
        if name in ("actual_q", "target_q"):
            return self.q
        if name in ("actual_TCP_pose", "target_TCP_pose"):
            return ur_pose_from_transform(T)
        if name == "robot_status_bits":
            return 0b0001 | (0b0010 if self.program_running else 0)
        if name == "safety_status_bits":
            return 0b0100 if self.protective_stop else 0b0001
        if name == "safety_mode":
            return 3 if self.protective_stop else 1
        if name == "robot_mode":
            return 7
        if name == "runtime_state":
            return 2 if self.program_running else 1
        if name == "actual_digital_input_bits":
            sealed = self.vacuum_mode == "follow" and self.digital_out(self.suction_output)
            return (1 << self.vacuum_input) if sealed else 0
        if name == "actual_digital_output_bits":
            return self.digital_outputs
        if name in ("speed_scaling", "target_speed_fraction"):
            return 1.0
        if name == "actual_TCP_speed":
            return [0.0, 0.0, -0.01, 0.0, 0.0, 0.0] if self._motion is not None else [0.0] * 6
        if name == "timestamp":
            return time.monotonic()
        if typ.startswith("VECTOR6"):
            return [0] * 6
        if typ == "VECTOR3D":
            return [0.0] * 3
        return 0

    def _apply_inputs(self, names: list[str], data: bytes) -> None:
        off = 0
        with self.lock:
            values = {}
            for n in names:
                fmt = ">" + FMT.get(rtde_type(n), "d")
                k = struct.calcsize(fmt)
                v = struct.unpack(fmt, data[off:off + k])
                off += k
                values[n] = v[0] if len(v) == 1 else v
            for n, v in values.items():
                m = re.fullmatch(r"input_(int|double)_register_(\d+)", n)
                if m:
                    (self.in_int if m.group(1) == "int" else self.in_double)[int(m.group(2))] = v
            if "standard_digital_output_mask" in values:
                mask, bits = values["standard_digital_output_mask"], values.get("standard_digital_output", 0)
                self.digital_outputs = (self.digital_outputs & ~mask) | (bits & mask)
            if "input_int_register_0" in values:
                self._script_step()

    # ------------------------------------------------------------------ the control script's behaviour
    def _script_step(self) -> None:
        """What ur_rtde's control script does with a new command register value (called under the lock)."""
        if not self.program_running:
            return
        cmd = int(self.in_int.get(0, 0))
        if cmd == 0:
            if self.out_int[0] == DONE:
                self.out_int[0] = RDY
            return
        if self.out_int[0] != RDY:
            return
        self.commands.append(cmd)
        d = [float(self.in_double.get(i, 0.0)) for i in range(8)]
        if cmd in (1, 3) and not self.protective_stop:  # MOVEJ, MOVEL (async flag in int register 1)
            if cmd == 1:
                q_to = np.asarray(d[:6])
            else:
                q_to = self.kin.ik(transform_from_ur_pose(d[:6]) @ np.linalg.inv(self.tcp), self.q)
            self.moves.append(("movej" if cmd == 1 else "movel", d[:6], d[6], d[7]))
            if q_to is not None:
                if cmd == 1:
                    duration = float(np.max(np.abs(q_to - self.q))) / max(d[6], 1e-6)
                else:
                    dist = np.linalg.norm(transform_from_ur_pose(d[:6])[:3, 3] - (self.kin.fk(self.q) @ self.tcp)[:3, 3])
                    duration = float(dist) / max(d[6], 1e-6)
                self._op_id = (self._op_id + 1) % 128
                self._motion = (self.q.copy(), q_to, time.monotonic(), duration / self.time_scale)
                self.out_int[2] = (self._op_id << 24) | (1 << 15)
        elif cmd in (33, 34, 15, 16):  # STOPL, STOPJ, SPEED_STOP, SERVO_STOP
            self._motion = None
            self.out_int[2] = self._op_id << 24
        elif cmd == 62:  # START_CONTACT_DETECTION (direction in the double registers)
            self.contact_detection, self.contacted = True, False
        elif cmd in (63, 64):  # STOP_/READ_CONTACT_DETECTION: the answer in int register 1
            self.out_int[1] = int(self.contacted)
            if cmd == 63:
                self.contact_detection = False
        elif cmd == 17:  # SET_PAYLOAD
            self.payload = (d[0], tuple(d[1:4]))
        elif cmd == 29:  # SET_TCP
            self.tcp = transform_from_ur_pose(d[:6])
        elif cmd == 255:  # STOP_SCRIPT
            self.program_running = False
            self._motion = None
        self.out_int[0] = DONE

    def _tcp_z(self, q) -> float:
        return float((self.kin.fk(q) @ self.tcp)[2, 3])

    def _tick(self) -> None:
        while not self._stop.is_set():
            with self.lock:
                if self._motion is not None:
                    q_from, q_to, t0, dur = self._motion
                    s = 1.0 if dur <= 0 else min(1.0, (time.monotonic() - t0) / dur)
                    self.q = q_from + s * (q_to - q_from)
                    if self.contact_detection and self.contact_z_m is not None and self._tcp_z(self.q) <= self.contact_z_m:
                        # Like UR's contact thread (stopl, then movel back to the contact): the arm ends where
                        # the TCP reached the surface, however late this tick came.
                        lo, hi = 0.0, s
                        for _ in range(30):
                            mid = (lo + hi) / 2
                            lo, hi = (mid, hi) if self._tcp_z(q_from + mid * (q_to - q_from)) > self.contact_z_m else (lo, mid)
                        self.q = q_from + hi * (q_to - q_from)
                        self._motion, self.contacted = None, True
                        self.out_int[2] = self._op_id << 24
                    elif s >= 1.0:
                        self._motion = None
                        self.out_int[2] = self._op_id << 24
                    else:
                        self.out_int[2] = (self._op_id << 24) | (1 << 15) | int(s * 1000)
            time.sleep(0.004)


def _serve(conn, kwargs) -> None:
    fake = FakeURController(**kwargs).start()
    conn.send("ready")
    while True:
        try:
            op, arg = conn.recv()
        except EOFError:
            break
        if op == "stop":
            break
        if op == "protective_stop":
            fake.inject_protective_stop()
        elif op == "drop":
            fake.drop_connections()
        elif op == "vacuum":
            fake.vacuum_mode = arg
        conn.send({"q": fake.q.tolist(), "moves": list(fake.moves), "commands": list(fake.commands),
                   "digital_outputs": fake.digital_outputs, "payload": fake.payload, "tcp": fake.tcp.tolist(),
                   "moving": fake.moving, "program_running": fake.program_running, "protective_stop": fake.protective_stop,
                   "contacted": fake.contacted})
    fake.stop()
    conn.send("stopped")


class FakeURProcess:
    """The fake controller in a child process, with the test controls as calls (each returns its state)."""

    def __init__(self, **kwargs) -> None:
        import multiprocessing as mp

        ctx = mp.get_context("spawn")
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(target=_serve, args=(child, kwargs), daemon=True)
        self._proc.start()
        if not self._conn.poll(20) or self._conn.recv() != "ready":
            raise RuntimeError("the fake UR controller did not start")

    def _call(self, op: str, arg=None) -> dict:
        self._conn.send((op, arg))
        return self._conn.recv()

    def state(self) -> dict:
        return self._call("state")

    def inject_protective_stop(self) -> dict:
        return self._call("protective_stop")

    def drop_connections(self) -> dict:
        return self._call("drop")

    def set_vacuum(self, mode: str) -> dict:
        return self._call("vacuum", mode)

    def stop(self) -> None:
        try:
            self._conn.send(("stop", None))
            self._conn.poll(5)
        finally:
            self._proc.join(timeout=5)
            if self._proc.is_alive():
                self._proc.kill()
