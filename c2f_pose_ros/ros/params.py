"""Declare ROS parameters from a component's frozen config dataclass (the one source of defaults).

A :class:`ParamSpec` table gives each exposed field its description, range and whether it is
read-only (it shapes a model); the default value always comes from the dataclass.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor


@dataclass(frozen=True)
class ParamSpec:
    """How one config field appears as a ROS parameter."""

    description: str
    range: tuple[float, float] | None = None
    read_only: bool = False
    choices: tuple[str, ...] = ()


def descriptor(name: str, spec: ParamSpec, value) -> ParameterDescriptor:
    """The ParameterDescriptor of a field (ranges for ints and floats, choices in the text)."""
    text = spec.description + (f" One of: {', '.join(spec.choices)}." if spec.choices else "")
    d = ParameterDescriptor(name=name, description=text, read_only=spec.read_only)
    if spec.range is not None:
        lo, hi = spec.range
        if isinstance(value, bool):
            pass
        elif isinstance(value, int):
            d.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi), step=1)]
        elif isinstance(value, float):
            d.floating_point_range = [FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)]
    return d


def _ros_value(v):
    if isinstance(v, tuple):
        return list(v)
    if v is None:
        return -1
    return v


def declare_from_config(node, config, specs: dict[str, ParamSpec], prefix: str = ""):
    """Declare ``prefix + field`` for every field in ``specs`` with the config's value as default.

    Returns:
        A new config instance with the values the node was started with (overrides applied).

    Raises:
        ValueError: a choice parameter has a value outside its choices.
    """
    values = {}
    for f in dataclasses.fields(config):
        if f.name not in specs:
            continue
        default = getattr(config, f.name)
        spec = specs[f.name]
        name = prefix + f.name
        p = node.declare_parameter(name, _ros_value(default), descriptor(name, spec, _ros_value(default)))
        v = p.value
        if spec.choices and v not in spec.choices:
            raise ValueError(f"parameter {name}={v!r} must be one of {spec.choices}")
        if isinstance(default, tuple):
            v = tuple(v)
        elif default is None and v == -1:
            v = None
        values[f.name] = v
    return dataclasses.replace(config, **values)
