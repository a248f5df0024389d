"""Inverse and forward dynamics with Pinocchio: RNEA over trajectories, springs, forces, energy."""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from humanbody.constants import DEFAULT_GRAVITY
from humanbody.exceptions import LoadError, NonFiniteResult
from humanbody.model.pinocchio import RobotModel
from humanbody.motion.loads import GROUND, ExternalLoads

Array = npt.NDArray[np.float64]
#: Frames given to Pinocchio's ``rneaInParallel`` at a time (its inputs are copied transposed).
RNEA_BLOCK = 1 << 16


def _with_gravity(robot: RobotModel, gravity: Sequence[float]) -> pin.Model:
    model = pin.Model(robot.model)
    model.gravity.linear = np.asarray(gravity, dtype=float)
    return model


def rnea(
    robot: RobotModel,
    q: Array,
    v: Array,
    a: Array,
    *,
    gravity: Sequence[float] = DEFAULT_GRAVITY,
    threads: int | None = None,
    fext: Array | None = None,
) -> Array:
    """Rigid-body joint torques tau = M(q) a + C(q, v) v + g(q) - J^T f_ext along a trajectory.

    Without external forces, runs Pinocchio's ``rneaInParallel`` over all frames at once (no
    Python loop per frame); with them, ``pin.rnea(model, data, q, v, a, fext)`` frame by frame.

    Args:
        robot: The model.
        q: (N, nq) configurations.
        v: (N, nv) velocities [rad/s].
        a: (N, nv) accelerations [rad/s^2].
        gravity: Gravity in the base frame [m/s^2].
        threads: Worker threads (default: all cores).
        fext: Optional (N, njoints, 6) spatial forces acting on the body of each joint,
            (force, moment about the joint origin) in the joint's LOCAL frame [N, N m], as
            ``external_forces`` gives them; entry 0 (the universe) is ignored.

    Returns:
        (N, nv) joint torques [N m].

    Raises:
        NonFiniteResult: A torque is NaN or infinite (nothing downstream may write it).
    """
    model = _with_gravity(robot, gravity)
    if fext is not None:
        tau = _rnea_with_forces(model, q, v, a, fext)
    else:
        threads = threads or os.cpu_count() or 1
        pool = pin.ModelPool(model, threads)
        q, v, a = (np.atleast_2d(x) for x in (q, v, a))
        tau = np.empty((len(q), model.nv))
        for k in range(0, len(q), RNEA_BLOCK):  # a block's transposed copies at a time
            block = [np.ascontiguousarray(x[k : k + RNEA_BLOCK].T) for x in (q, v, a)]
            # A batch of one comes back as a vector: reshape to (nv, n) first.
            out = np.asarray(pin.rneaInParallel(threads, pool, *block))
            tau[k : k + RNEA_BLOCK] = out.reshape(model.nv, -1).T
    if not np.all(np.isfinite(tau)):
        k = int(np.argmax(~np.all(np.isfinite(tau), axis=1)))
        raise NonFiniteResult("joint torques", f"not finite at sample {k}")
    return tau


def _rnea_with_forces(model: pin.Model, q: Array, v: Array, a: Array, fext: Array) -> Array:
    q, v, a = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (q, v, a))
    fext = np.asarray(fext, dtype=float).reshape(len(q), model.njoints, 6)
    data = model.createData()
    out = np.empty((len(q), model.nv))
    for k in range(len(q)):
        forces = pin.StdVec_Force()
        for j in range(model.njoints):
            forces.append(pin.Force(fext[k, j, :3], fext[k, j, 3:]))
        out[k] = pin.rnea(model, data, q[k], v[k], a[k], forces)
    return out


def body_names(robot: RobotModel) -> tuple[str, ...]:
    """The bodies (URDF links) loads may act on: Pinocchio's BODY frames."""
    return tuple(f.name for f in robot.model.frames if f.type == pin.FrameType.BODY)


#: A load's point may lie at most this far from the nearest link origin of the subtree of the
#: body it acts on [m], in every frame where its force is at least ``FAR_POINT_MIN_FORCE_N``.
FAR_POINT_M = 0.5
#: Frames where a load's force is smaller than this [N], or than ``FAR_POINT_PEAK_FRACTION`` of
#: its peak, are not judged: a force plate's centre of pressure is undefined without load
#: (swing), and moves anywhere there; an unloaded plate reads its offset (OpenSim's
#: test_walking.c3d: 14 and 18 N, against peaks of 747 and 928 N).
FAR_POINT_MIN_FORCE_N = 10.0
FAR_POINT_PEAK_FRACTION = 0.05


def with_free_root(robot: RobotModel) -> RobotModel:
    """``robot`` on a free flyer (Pinocchio's ``root_joint``, as ``ik --floating-base`` adds
    it), or ``robot`` itself when its root is already free."""
    if robot.floating_base:
        return robot
    model = pin.buildModelFromXML(robot.text, pin.JointModelFreeFlyer())
    return RobotModel(model, robot.metadata, robot.source, robot.text)


def external_forces(
    robot: RobotModel,
    q: Array,
    loads: ExternalLoads,
    t: Array,
    *,
    far_point_m: float | None = FAR_POINT_M,
) -> Array:
    """Spatial forces of ``loads`` at times ``t`` per joint, in each joint's LOCAL frame.

    A load on body B is a force f and a torque tau (in its force frame) acting at a point p
    (in its point frame). In the world: f_w = R_F f, tau_w = R_F tau, p_w = oMf(P) p; about the
    world origin its moment is tau_w + p_w x f_w; ``oMi[j].actInv`` expresses that spatial
    force in the frame of B's parent joint j, about j's origin (what ``pin.rnea`` takes).

    Args:
        robot: The model.
        q: (N, nq) configurations.
        loads: The loads (their bodies checked against the model here).
        t: (N,) times [s] of the configurations.
        far_point_m: The largest distance of a load's point from its body's subtree
            (``FAR_POINT_M``); None judges no distance (synthetic loads of the cross-checks).

    Returns:
        (N, njoints, 6) [N, N m]: linear then angular part, joint 0 (the universe) included.

    Raises:
        LoadError: A load on a body the model lacks, or not covering the times ``t``, or a
            load whose point lies more than ``FAR_POINT_M`` from every link origin of the
            subtree of its body (in a frame where its force is at least
            ``FAR_POINT_MIN_FORCE_N``): lab-frame loads on a model whose base does not move
            with the subject.
    """
    model = robot.model
    loads.check_bodies(body_names(robot))
    q = np.atleast_2d(np.asarray(q, dtype=float))
    t = np.asarray(t, dtype=float)
    sampled = [load.at(t, loads.source) for load in loads.loads]
    frames = {f.name: i for i, f in enumerate(model.frames) if f.type == pin.FrameType.BODY}
    data = model.createData()
    out = np.zeros((len(q), model.njoints, 6))
    subtree = {
        load.body: [
            i
            for i, f in enumerate(model.frames)
            if f.type == pin.FrameType.BODY
            and f.parentJoint in model.subtrees[model.frames[frames[load.body]].parentJoint]
        ]
        for load in loads.loads
    }
    judged = [  # the smallest force whose point is judged, per load [N]
        max(FAR_POINT_MIN_FORCE_N, FAR_POINT_PEAK_FRACTION * float(np.linalg.norm(f, axis=1).max()))
        for f, _, _ in sampled
    ]
    # A free root that the motion moves (a base pose given), not one left at the origin.
    free = model.njoints > 1 and model.joints[1].shortname() == "JointModelFreeFlyer"
    posed = free and not np.allclose(np.asarray(q)[:, :7], [0, 0, 0, 0, 0, 0, 1])
    for k in range(len(q)):
        pin.framesForwardKinematics(model, data, q[k])
        for load, (force, point, torque), least in zip(loads.loads, sampled, judged, strict=True):
            rot = (
                np.eye(3)
                if load.force_frame == GROUND
                else (data.oMf[frames[load.force_frame]].rotation)
            )
            p = (
                point[k]
                if load.point_frame == GROUND
                else (data.oMf[frames[load.point_frame]].act(point[k]))
            )
            f_w, tau_w = rot @ force[k], rot @ torque[k]
            if far_point_m is not None and np.linalg.norm(f_w) >= least:
                links = subtree[load.body]
                _check_near(loads, load.name, load.body, p, data, links, k, t, far_point_m, posed)
            fid = frames[load.body]
            j = model.frames[fid].parentJoint
            local = data.oMi[j].actInv(pin.Force(f_w, tau_w + np.cross(p, f_w)))
            out[k, j] += local.vector
    return out


def _check_near(
    loads: ExternalLoads,
    name: str,
    body: str,
    point: Array,
    data: pin.Data,
    links: list[int],
    k: int,
    t: Array,
    limit: float,
    posed: bool,
) -> None:
    distance = min(float(np.linalg.norm(point - data.oMf[i].translation)) for i in links)
    if distance > limit:
        why = (
            "a plate under another foot or body (--platform-body, applied_to_body), or the "
            "lab's axes not given (--lab-axes)"
            if posed
            else "lab-frame loads need the base pose: `ik --floating-base`, whose base_* "
            "columns `id` reads"
        )
        raise LoadError(
            loads.source,
            f"loads.{name}",
            f"its point is {distance:.3g} m from every link of body {body!r} and the links "
            f"below it at frame {k + 1} (t = {float(t[k]):.6g} s), more than {limit:g} m: "
            f"the load is not on that body ({why})",
        )


def rnea_reference(
    robot: RobotModel, q: Array, v: Array, a: Array, *, gravity: Sequence[float] = DEFAULT_GRAVITY
) -> Array:
    """Serial ``pin.rnea``, frame by frame, with a fresh ``Data``: the reference for ``rnea``."""
    model = _with_gravity(robot, gravity)
    data = model.createData()
    return np.array(
        [pin.rnea(model, data, qk, vk, ak).copy() for qk, vk, ak in zip(q, v, a, strict=True)]
    )


def spring_attachments(robot: RobotModel) -> list[tuple[int, Array, float]]:
    """(joint index, point in the joint frame [m], total stiffness [N/m]) per spring.

    Springs sit on the link's long axis z at their height (the spine model's convention).
    """
    out = []
    for s in robot.metadata.springs:
        frame = robot.model.frames[robot.frame_id(s.link)]
        point = frame.placement.act(np.array([0.0, 0.0, s.height]))
        out.append((frame.parentJoint, point, s.stiffness * s.count))
    return out


def spring_torques(robot: RobotModel, q: Array) -> Array:
    """Torques of the limiting springs on the joints [N m], from Pinocchio point Jacobians.

    Each spring pulls its attachment point horizontally (base x) back to its rest position:
    tau = -sum_i K_i x_i J_x,i^T.
    """
    springs = spring_attachments(robot)
    data = robot.model.createData()
    rest = {}
    pin.forwardKinematics(robot.model, data, pin.neutral(robot.model))
    for j, point, _ in springs:
        rest[j] = data.oMi[j].act(point)[0]
    out = np.zeros((len(q), robot.model.nv))
    for k, qk in enumerate(np.atleast_2d(q)):
        pin.computeJointJacobians(robot.model, data, qk)
        for j, point, stiffness in springs:
            placement = data.oMi[j]
            world = placement.act(point)
            jac = pin.getJointJacobian(robot.model, data, j, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            # Velocity of a point offset r from the joint origin: v + w x r.
            r = world - placement.translation
            jx = jac[0] + np.cross(jac[3:].T, r)[:, 0]
            out[k] -= stiffness * (world[0] - rest[j]) * jx
    return out


def disturbing_forces_jacobian(
    robot: RobotModel, q: Array, tau: Array, frames: Sequence[str]
) -> Array:
    """Forces at ``frames`` (centres of mass), perpendicular to their links, with J^T F = tau.

    Uses Pinocchio's frame Jacobians frame by frame; the direction of force i is frame i's x axis
    (perpendicular to the link in the sagittal plane). The reference for the vectorised
    ``PlanarChain.disturbing_forces``.

    Returns:
        (N, len(frames)) forces [N].
    """
    ids = [robot.frame_id(f) for f in frames]
    data = robot.model.createData()
    q = np.atleast_2d(q)
    maps = np.empty((len(q), robot.model.nv, len(frames)))  # tau = maps[k] @ F at frame k
    for k, qk in enumerate(q):
        pin.computeJointJacobians(robot.model, data, qk)
        pin.updateFramePlacements(robot.model, data)
        for i, fid in enumerate(ids):
            jac = pin.getFrameJacobian(
                robot.model, data, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
            )
            maps[k, :, i] = jac[:3].T @ data.oMf[fid].rotation[:, 0]
    return np.linalg.solve(maps, np.atleast_2d(np.asarray(tau, dtype=float))[..., None])[..., 0]


def mechanical_energy(robot: RobotModel, q: Array, v: Array, spring_energy: float = 0.0) -> float:
    """Kinetic + gravitational potential energy [J] (+ a given spring energy)."""
    data = robot.model.createData()
    kinetic = pin.computeKineticEnergy(robot.model, data, q, v)
    potential = pin.computePotentialEnergy(robot.model, data, q)
    return float(kinetic + potential + spring_energy)


def simulate(
    robot: RobotModel,
    q0: Array,
    v0: Array,
    *,
    dt: float,
    steps: int,
    joint_torque: object = None,
) -> tuple[Array, Array]:
    """Unforced forward dynamics with ``pin.aba`` and classical Runge-Kutta 4.

    Args:
        robot: The model.
        q0: Initial configuration.
        v0: Initial velocity.
        dt: Time step [s].
        steps: Number of steps.
        joint_torque: Optional callable q -> tau (N m), e.g. the spring torques.

    Returns:
        ((steps + 1, nq) positions, (steps + 1, nv) velocities).
    """
    model, data = robot.model, robot.model.createData()

    def f(q: Array, v: Array) -> tuple[Array, Array]:
        tau = np.zeros(model.nv) if joint_torque is None else joint_torque(q)  # type: ignore[operator]
        return v, pin.aba(model, data, q, v, tau).copy()

    qs, vs = [np.array(q0, dtype=float)], [np.array(v0, dtype=float)]
    for _ in range(steps):
        q, v = qs[-1], vs[-1]
        k1 = f(q, v)
        k2 = f(q + dt / 2 * k1[0], v + dt / 2 * k1[1])
        k3 = f(q + dt / 2 * k2[0], v + dt / 2 * k2[1])
        k4 = f(q + dt * k3[0], v + dt * k3[1])
        qs.append(q + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]))
        vs.append(v + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]))
    return np.array(qs), np.array(vs)


#: Columns of a floating base's residuals: force [N] along and moment [N m] about the world's
#: x, y, z axes, at the root link's origin (see ``root_residuals``).
ROOT_RESIDUALS = (
    "root_tx_force",
    "root_ty_force",
    "root_tz_force",
    "root_rx_moment",
    "root_ry_moment",
    "root_rz_moment",
)


def root_residuals(robot: RobotModel, q: Array, tau: Array) -> Array:
    """(N, 6) residual force and moment of a floating base, in world axes at the root's origin.

    Pinocchio's free flyer returns the six generalised forces of the root as a spatial force in
    the root's own frame (linear part first); rotating both parts by the root's orientation
    gives the force [N] and the moment about the root origin [N m] in the world's axes: what
    the world would have to apply to the root to produce the motion (zero for a consistent
    motion with all external loads given).
    """
    q, tau = np.atleast_2d(q), np.atleast_2d(tau)
    out = np.empty((len(q), 6))
    for k, (qk, tk) in enumerate(zip(q, tau, strict=True)):
        rot = pin.Quaternion(qk[6], qk[3], qk[4], qk[5]).normalized().matrix()
        out[k, :3], out[k, 3:] = rot @ tk[:3], rot @ tk[3:6]
    return out


#: A model lighter than this share of the subject's mass is part of the body (a leg): its
#: root residuals carry the rest, and ``residual_summary`` says so.
PART_OF_BODY = 0.8


def residual_summary(
    robot: RobotModel,
    q: Array,
    tau: Array,
    gravity: Sequence[float],
    mass: float | None = None,
) -> str:
    """One line: the peak root residual force and moment, relative to body weight (force) and
    body weight x mean height of the model's centre of mass above the world's origin (moment),
    as Hicks et al. (2015, J Biomech Eng 137(2): 020905) judge OpenSim's residuals. The body
    mass is ``mass`` (the subject's, e.g. of a one-leg model), else the model's."""
    res = root_residuals(robot, q, tau)
    force = np.linalg.norm(res[:, :3], axis=1)
    moment = np.linalg.norm(res[:, 3:], axis=1)
    model_mass = float(pin.computeTotalMass(robot.model))
    if mass is None:
        mass = model_mass
    weight = mass * float(np.linalg.norm(gravity))
    data = robot.model.createData()
    up = -np.asarray(gravity, dtype=float) / max(float(np.linalg.norm(gravity)), 1e-300)
    height = float(np.mean([up @ pin.centerOfMass(robot.model, data, qk) for qk in q]))
    kf, km = int(np.argmax(force)), int(np.argmax(moment))
    line = f"root residuals: peak force {force[kf]:.4g} N"
    if weight > 0:
        share = 100 * force[kf] / weight
        line += f" = {share:.3g} % of body weight ({mass:.4g} kg: {weight:.4g} N)"
    line += f" (frame {kf + 1}); peak moment {moment[km]:.4g} N m"
    if weight > 0 and height > 0:
        line += (
            f" = {100 * moment[km] / (weight * height):.3g} % of body weight x centre-of-mass "
            f"height ({height:.3g} m)"
        )
    line += f" (frame {km + 1})"
    if model_mass < PART_OF_BODY * mass:  # a leg: the rest of the body is the root's to carry
        line += (
            f"; the model is {model_mass:.3g} kg of the subject's {mass:.4g} kg, so these carry "
            "the weight and motion of the body it leaves out"
        )
    return line


def generalized_force_columns(
    robot: RobotModel, q: Array, tau: Array
) -> tuple[list[str], list[Array]]:
    """Column names and (N,) columns of ``id``: the root's residuals (floating base), then the
    torque [N m] of each one-angle joint in configuration order."""
    names, cols = [], []
    if robot.floating_base:
        res = root_residuals(robot, q, tau)
        names += list(ROOT_RESIDUALS)
        cols += [res[:, i] for i in range(6)]
    for n in robot.joint_names:
        names.append(n)
        cols.append(np.atleast_2d(tau)[:, robot.model.joints[robot.model.getJointId(n)].idx_v])
    return names, cols
