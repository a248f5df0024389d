"""Loading any URDF into Pinocchio, with its joint limits and humanbody metadata.

Before Pinocchio sees a URDF, ``load_model`` checks what its parser (urdfdom) lets through:

* **Inertials**, as MuJoCo's compiler does (``mjCBody::Compile`` and ``mjuu_fullInertia`` in
  ``src/user/user_objects.cc``): every number finite and written as a decimal number (urdfdom
  drops an ``<inertial>`` whose mass is ``nan`` or ``abc`` and loads the link as massless);
  mass >= 0; the inertia tensor either all zero or positive definite (eigenvalues > 0) with
  principal moments satisfying the triangle inequality A + B >= C, within ``TRIANGLE_RTOL``
  of C. Mass 0 with a non-zero inertia, and a negative mass, are refused. An all-zero tensor
  is accepted, as MuJoCo accepts it on each ``<inertial>``: with mass 0 it is an explicitly
  massless link, the same as a link without ``<inertial>`` (the URDF idiom for the
  intermediate links of multi-axis joints, e.g. example-robot-data's ``human``); with a mass
  it is a point mass (sensor frames of many robots). One difference from MuJoCo, on purpose:
  MuJoCo also refuses a *moving* body (after merging fixed children) whose mass or inertia
  is below 1e-15, with or without ``<inertial>``, because its forward simulation needs an
  invertible mass matrix; it refuses example-robot-data's ``human`` for its massless
  ``*_virtual`` links. Inverse dynamics and kinematics (``id``, ``fk``) need no such
  inverse, so ``load_model`` keeps those models.
* **Joints**: one ``floating`` joint is accepted when its parent is the tree's root link (a
  floating base: Pinocchio's ``JointModelFreeFlyer``, nq = 7 with a unit quaternion, nv = 6);
  a floating joint anywhere else and every ``planar`` joint are refused (``id`` reports the
  root's six residuals but no other multi-DoF joint).
* **urdfdom's messages**: its parser prints ``Error:`` lines on the C-level stderr (file
  descriptor 2) before Pinocchio raises; they are captured around the parse and become the
  reason of the one-line ``InputFileError``.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from humanbody.exceptions import InputFileError, InvalidInertial, UnknownFrame, UnsupportedJoint
from humanbody.model.chain import Chain
from humanbody.model.urdf import (
    INERTIA_KEYS,
    Metadata,
    Urdf,
    UrdfLink,
    decimal_numbers,
    parse,
    to_string,
)

#: Relative tolerance of the triangle inequality on principal moments: C <= (A + B) + rtol * C.
#: MuJoCo applies it exactly, but thin plates (C = A + B) and thin rods (A = 0, B = C) sit on
#: the boundary, and a tensor printed with 7 significant digits moves by up to 5e-7 relative.
TRIANGLE_RTOL = 1e-6

#: Joint types ``load_model`` accepts (the URDF specification's, less planar; floating only on
#: the root link).
SUPPORTED_JOINTS = ("revolute", "continuous", "prismatic", "fixed", "floating (root only)")


@dataclass(frozen=True)
class RobotModel:
    """A Pinocchio model of a URDF, with the names a user refers to.

    Attributes:
        model: The Pinocchio model (fixed base, or a free-flyer root: see ``floating_base``).
        metadata: The ``<humanbody>`` element's content (empty for other URDFs).
        source: Where the URDF came from.
        text: The URDF document.
    """

    model: pin.Model
    metadata: Metadata
    source: str
    text: str = ""

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Names of the one-angle joints, in configuration order."""
        return tuple(
            self.model.names[i]
            for i in range(1, self.model.njoints)
            if self.model.joints[i].nv == 1
        )

    @property
    def floating_base(self) -> bool:
        """True when the first joint is a free flyer (nq = nv + 1)."""
        return self.model.njoints > 1 and self.model.joints[1].shortname() == "JointModelFreeFlyer"

    @property
    def frame_names(self) -> tuple[str, ...]:
        """All frame names."""
        return tuple(f.name for f in self.model.frames)

    def limits(self, joint: str) -> tuple[float, float]:
        """(lower, upper) position limits of a one-angle joint [rad]."""
        j = self.model.joints[self.model.getJointId(joint)]
        if j.nq != 1:
            return (-np.inf, np.inf)
        return (
            float(self.model.lowerPositionLimit[j.idx_q]),
            float(self.model.upperPositionLimit[j.idx_q]),
        )

    def frame_id(self, name: str) -> int:
        """Pinocchio frame index of ``name``.

        Raises:
            UnknownFrame: No frame has that name.
        """
        if not self.model.existFrame(name):
            raise UnknownFrame(name, self.frame_names)
        return int(self.model.getFrameId(name))

    @property
    def default_frame(self) -> str:
        """The effector named by the metadata, else the frame of the last leaf link."""
        if self.metadata.effector:
            return self.metadata.effector
        bodies = [f for f in self.model.frames if f.type == pin.FrameType.BODY]
        return bodies[-1].name

    def configuration(
        self,
        angles: npt.NDArray[np.float64],
        joints: tuple[str, ...],
        base: npt.NDArray[np.float64] | None = None,
        *,
        copy: bool = True,
    ) -> npt.NDArray[np.float64]:
        """Configurations (N, nq) from joint angles (N, len(joints)) [rad]; other joints at 0.

        Continuous joints (cos, sin parametrised in Pinocchio) are handled. A floating base
        stays at the identity unless ``base`` gives its poses: (N, 7) rows x, y, z [m] and the
        unit quaternion qx, qy, qz, qw of the root in the world (Pinocchio's order).
        ``copy=False`` gives ``angles`` itself when it is the configurations already (every
        coordinate an angle, in order, no base): no second array of the record's size.
        """
        angles = np.atleast_2d(np.asarray(angles, dtype=float))
        if not copy and base is None and _in_order(self, joints):
            return angles
        q = np.tile(pin.neutral(self.model), (angles.shape[0], 1))
        if base is not None:
            if not self.floating_base:
                raise ValueError("base poses given for a model without a floating base")
            q[:, :7] = np.atleast_2d(np.asarray(base, dtype=float))
        for col, name in enumerate(joints):
            j = self.model.joints[self.model.getJointId(name)]
            if j.nq == 1:
                q[:, j.idx_q] = angles[:, col]
            else:
                q[:, j.idx_q] = np.cos(angles[:, col])
                q[:, j.idx_q + 1] = np.sin(angles[:, col])
        return q

    def tangent(
        self, values: npt.NDArray[np.float64], joints: tuple[str, ...], *, copy: bool = True
    ) -> npt.NDArray[np.float64]:
        """Velocities or accelerations (N, nv) from per-joint values (N, len(joints)); others 0.
        ``copy=False`` gives ``values`` itself when it is that array already (every velocity
        given, in order)."""
        values = np.atleast_2d(np.asarray(values, dtype=float))
        if not copy and _in_order(self, joints):
            return values
        out = np.zeros((values.shape[0], self.model.nv))
        for col, name in enumerate(joints):
            out[:, self.model.joints[self.model.getJointId(name)].idx_v] = values[:, col]
        return out


def _in_order(robot: RobotModel, joints: tuple[str, ...]) -> bool:
    """Whether ``joints`` are the model's coordinates and velocities, one each, in order: then
    per-joint columns are the model's own configurations and velocities."""
    return len(joints) == robot.model.nq == robot.model.nv and tuple(joints) == robot.joint_names


def check_inertial(link: UrdfLink, label: str) -> None:
    """Refuse a ``<link>``'s ``<inertial>`` that cannot be a rigid body's (see module doc).

    Raises:
        InvalidInertial: A missing, unparsable or non-finite number, a negative mass, mass 0
            with a non-zero inertia, or a non-zero inertia tensor that is not positive
            definite or violates the triangle inequality.
    """
    inertial, name = link.inertial, link.name
    if inertial is None:
        return

    def number(text: str | None, field: str, count: int = 1) -> tuple:
        values = decimal_numbers(text, count)
        if values is None:
            what = "a finite decimal number" if count == 1 else f"{count} finite decimal numbers"
            raise InvalidInertial(label, name, field, text, what)
        return values

    origin = inertial.origin
    if origin is not None:
        for attr, text in (("xyz", origin.xyz), ("rpy", origin.rpy)):
            if text is not None:
                number(text, f"origin {attr}", 3)
    (mass,) = number(inertial.mass, "mass")
    ixx, ixy, ixz, iyy, iyz, izz = (
        number(text, k)[0] for k, text in zip(INERTIA_KEYS, inertial.inertia, strict=True)
    )
    tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    if mass < 0 or (mass == 0 and np.any(tensor != 0)):
        raise InvalidInertial(
            label, name, "mass", mass, "> 0 kg (or 0 with an all-zero inertia: a massless link)"
        )
    if not np.any(tensor):
        return  # a point mass, or a massless link (mass 0)
    moments = np.linalg.eigvalsh(tensor)
    if not moments[0] > 0:
        raise InvalidInertial(
            label,
            name,
            "inertia",
            f"eigenvalues {', '.join(f'{m:.6g}' for m in moments)} kg m^2",
            "a positive definite tensor (every eigenvalue > 0)",
        )
    a, b, c = moments
    if c - (a + b) > TRIANGLE_RTOL * c:
        raise InvalidInertial(
            label,
            name,
            "inertia",
            f"principal moments {a:.6g}, {b:.6g}, {c:.6g} kg m^2",
            f"each principal moment <= the sum of the other two (relative tolerance "
            f"{TRIANGLE_RTOL:g})",
        )


def check_urdf(urdf: Urdf | str, label: str = "<string>") -> None:
    """Refuse what urdfdom and Pinocchio would load wrongly: bad inertials, planar joints and
    floating joints below the root.

    Args:
        urdf: The document, parsed (``model.urdf.parse``) or as text.
        label: Where it came from, for the messages.

    Raises:
        InvalidInertial: See ``check_inertial``.
        UnsupportedJoint: A ``planar`` joint, or a ``floating`` one whose parent is not the root
            link.
        InputFileError: The text is not well-formed XML.
    """
    if isinstance(urdf, str):
        urdf = parse(urdf, label, any_root=True)
    children = {j.child or None for j in urdf.joints}
    for joint in urdf.joints:
        on_root = joint.parent is not None and (joint.parent or None) not in children
        if joint.type == "planar" or (joint.type == "floating" and not on_root):
            raise UnsupportedJoint(label, joint.name, joint.type, SUPPORTED_JOINTS)
    for link in urdf.links:
        check_inertial(link, label)


@contextlib.contextmanager
def _c_stderr() -> Iterator[list[str]]:
    """Capture what C and C++ code writes on file descriptor 2 (a list filled on exit).

    The redirection is process-wide while it lasts: the URDF parse is short and holds the GIL.
    Where fd 2 cannot be duplicated (closed), nothing is captured.
    """
    captured: list[str] = []
    try:
        saved = os.dup(2)
    except OSError:
        yield captured
        return
    sys.stderr.flush()
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield captured
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            captured.append(tmp.read().decode("utf-8", errors="replace"))


def _urdfdom_errors(output: str) -> list[str]:
    """urdfdom's ``Error:`` messages, without their ``at line N in FILE.cpp`` lines."""
    return [
        line.split(":", 1)[1].strip()
        for line in output.splitlines()
        if line.strip().startswith("Error:") and line.split(":", 1)[1].strip()
    ]


def _parse(text: str, label: str) -> pin.Model:
    with _c_stderr() as said:
        try:
            model, error = pin.buildModelFromXML(text), None
        except (RuntimeError, ValueError) as e:
            model, error = None, e
    errors = _urdfdom_errors("".join(said))
    if error is not None or errors:
        said_by_pinocchio = str(error).strip().splitlines()[:1] if error is not None else []
        reason = "; ".join(errors[:2] or said_by_pinocchio) or type(error).__name__
        raise InputFileError(label, f"malformed URDF ({reason})") from error
    return model


def load_model(source: str | Path | Chain) -> RobotModel:
    """Load a URDF file, a URDF string or a built chain into Pinocchio.

    Raises:
        InputFileError: The file is missing or the URDF is malformed.
        InvalidInertial: A link's inertial cannot be a rigid body's (``check_inertial``).
        UnsupportedJoint: A planar joint, or a floating joint below the root link.
    """
    if isinstance(source, Chain):
        text, label = to_string(source), source.name
    elif isinstance(source, Path) or not str(source).lstrip().startswith("<"):
        path = Path(source)
        label = str(path)
        if not path.is_file():
            raise InputFileError(label, "no such file")
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as e:
            raise InputFileError(label, f"cannot read ({e})") from e
    else:
        text, label = str(source), "<string>"
    urdf = parse(text, label)
    check_urdf(urdf, label)
    model = _parse(text, label)
    if model.njoints <= 1:
        raise InputFileError(label, "malformed URDF (no moving joint)")
    return RobotModel(model, urdf.metadata, label, text)
