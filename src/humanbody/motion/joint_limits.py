"""Angles a motion file gives against the model's joint limits (``motion.trajectory``)."""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from humanbody.exceptions import TrajectoryError
from humanbody.model.pinocchio import RobotModel
from humanbody.warnings import InputColumnsWarning

#: Angles up to this far beyond a joint's limits are read as given, said in one line [rad]:
#: another model's IK clamps at its own limits (OpenSim's IK of Hamner's run in opensim-models
#: reaches 30.17 deg of hip extension against our 30); further beyond is refused (a unit
#: mistake, a wrong map) unless ``allow_out_of_range``.
LIMIT_TOLERANCE_RAD = math.radians(1.0)


def check_limits(
    src: str,
    robot: RobotModel,
    angles: npt.NDArray[np.float64],
    angle_cols: list,
    line: Callable[[int], int],
    in_degrees: bool,
    assumed: str,
) -> None:
    """Refuse an angle more than ``LIMIT_TOLERANCE_RAD`` beyond its joint's limits, naming
    the joint, the file's row and the limits; say the angles within it in one line."""
    unit, f = ("deg", math.degrees) if in_degrees else ("rad", float)
    near: list[str] = []
    for c, (_, name, _, _, _, column) in enumerate(angle_cols):
        lo, hi = robot.limits(name)
        beyond = np.maximum(lo - angles[:, c], angles[:, c] - hi)
        bad = beyond > LIMIT_TOLERANCE_RAD + 1e-12
        if bad.any():
            k = int(np.argmax(bad))
            via = "" if column == name else f"column {column}, "
            raise TrajectoryError(
                src,
                f"{name} ({via}row {line(k)})",
                f"{f(angles[k, c]):.6g} {unit} outside the joint limits "
                f"[{f(lo):.6g}, {f(hi):.6g}] {unit}{assumed} by more than "
                f"{f(LIMIT_TOLERANCE_RAD):.3g} {unit}; use --allow-out-of-range to accept",
            )
        over = beyond > 1e-12
        if over.any():
            near.append(
                f"{name} in {int(over.sum())} rows, up to {f(float(beyond.max())):.3g} {unit} "
                f"beyond [{f(lo):.6g}, {f(hi):.6g}] {unit}"
            )
    if near:
        warnings.warn(
            f"{src}: angles just outside the joint limits, read as given (within "
            f"{f(LIMIT_TOLERANCE_RAD):.3g} {unit} of them): {'; '.join(near)}",
            InputColumnsWarning,
            stacklevel=3,
        )
