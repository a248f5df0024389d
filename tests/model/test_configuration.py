"""Per-joint angles and velocities into the model's configurations and velocities
(``RobotModel.configuration`` and ``tangent``), copied or, with ``copy=False``, taken as they
are when they are the model's layout already (what ``id`` does with its 10^6-row records)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from humanbody import BUILDERS, load_model
from humanbody.dynamics.inverse import with_free_root
from tests.subjects import ALL

RNG = np.random.default_rng(7)


def _joints_in_order(model: pin.Model) -> list[str]:
    """The model's joints in its own order (the universe left out)."""
    return [str(n) for n in list(model.names)[1:]]


def _by_hand(model: pin.Model, angles: np.ndarray, joints: list[str]) -> np.ndarray:
    """Configurations written element by element from Pinocchio's own joint indices."""
    q = np.tile(pin.neutral(model), (len(angles), 1))
    for col, name in enumerate(joints):
        j = model.joints[model.getJointId(name)]
        for row in range(len(angles)):
            if j.nq == 1:
                q[row, j.idx_q] = angles[row, col]
            else:  # an unbounded joint: (cos, sin)
                q[row, j.idx_q : j.idx_q + 2] = np.cos(angles[row, col]), np.sin(angles[row, col])
    return q


@pytest.mark.parametrize("kind", sorted(BUILDERS))
def test_configurations_and_velocities_are_the_models_whether_copied_or_not(kind):
    robot = load_model(BUILDERS[kind](ALL[0]()))
    model = robot.model
    joints = tuple(_joints_in_order(model))
    angles = RNG.uniform(-1.0, 1.0, (5, len(joints)))
    in_order = all(
        (model.joints[model.getJointId(n)].nq, model.joints[model.getJointId(n)].nv) == (1, 1)
        for n in joints
    ) and len(joints) == model.nq
    expected = _by_hand(model, angles, list(joints))
    copied = robot.configuration(angles, joints)
    taken = robot.configuration(angles, joints, copy=False)
    np.testing.assert_array_equal(copied, expected)
    np.testing.assert_array_equal(taken, expected)
    assert copied is not angles
    assert (taken is angles) == in_order
    velocities = RNG.normal(size=(5, len(joints)))
    v_copied = robot.tangent(velocities, joints)
    v_taken = robot.tangent(velocities, joints, copy=False)
    by_hand = np.zeros((5, model.nv))
    for col, name in enumerate(joints):
        by_hand[:, model.joints[model.getJointId(name)].idx_v] = velocities[:, col]
    np.testing.assert_array_equal(v_copied, by_hand)
    np.testing.assert_array_equal(v_taken, by_hand)
    assert v_copied is not velocities
    assert (v_taken is velocities) == in_order


def test_a_layout_that_is_not_the_models_is_always_copied():
    """Joints out of order, some joints missing, or a free root: a new array every time, so
    that the caller's array is never written through the result."""
    robot = load_model(BUILDERS["arm"](ALL[0]()))
    joints = tuple(_joints_in_order(robot.model))
    angles = RNG.uniform(-1.0, 1.0, (4, len(joints)))
    for names, values in (
        (joints[::-1], angles[:, ::-1]),
        (joints[1:], angles[:, 1:]),
    ):
        q = robot.configuration(values, names, copy=False)
        v = robot.tangent(values, names, copy=False)
        assert q is not values and v is not values
        np.testing.assert_array_equal(q, robot.configuration(values, names))
        np.testing.assert_array_equal(v, robot.tangent(values, names))
    free = with_free_root(robot)
    q = free.configuration(angles, joints, copy=False)
    v = free.tangent(angles, joints, copy=False)
    assert q.shape == (4, free.model.nq) and v.shape == (4, free.model.nv)
    np.testing.assert_array_equal(v[:, :6], 0.0)  # the root's velocity: not the angles'
    np.testing.assert_array_equal(q[:, 3:7], [[0.0, 0.0, 0.0, 1.0]] * 4)  # identity
