"""Where bfloat16 autocast pays off: the one rule every model and the estimator use.

bf16 autocast on a CPU is only fast where the CPU computes bf16 natively (AVX512-BF16 or AMX).
Measured on two machines of this workplace: on an AMD EPYC with AVX512-BF16 it made decoder
training steps 3.2x faster; on an Intel Xeon with AVX-512 but no bf16 instructions it made the
estimator 2.2x *slower* (sandwich, 12 frames, median 34.7 vs 15.6 s at one thread) and SegNet
training steps 2.4x slower (621 vs 256 ms), because oneDNN emulates it there. So a ``bf16``
setting means "use bf16 where it is native"; on CUDA it always is.
"""

from __future__ import annotations

import functools
from pathlib import Path

NATIVE_BF16_FLAGS = ("avx512_bf16", "amx_bf16")


@functools.cache
def native_bf16_cpu() -> bool:
    """True when this CPU has bf16 instructions (Linux ``/proc/cpuinfo`` flags; False where unreadable)."""
    try:
        return cpuinfo_has_bf16(Path("/proc/cpuinfo").read_text(encoding="utf-8", errors="replace"))
    except OSError:
        return False


def cpuinfo_has_bf16(cpuinfo: str) -> bool:
    """Whether the first ``flags`` line of a ``/proc/cpuinfo`` text names a bf16 instruction set."""
    for line in cpuinfo.splitlines():
        if line.startswith("flags"):
            return any(f in line.split(":", 1)[1].split() for f in NATIVE_BF16_FLAGS)
    return False


def use_bf16(requested: bool, device: str = "cpu") -> bool:
    """Whether to run bf16 autocast when a config asks for ``requested`` on ``device`` ("cpu" or "cuda")."""
    return bool(requested) and (device != "cpu" or native_bf16_cpu())
