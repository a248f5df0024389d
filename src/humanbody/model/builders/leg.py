"""The lower limb: the gait lab's 7-DoF leg (default) and the thesis's 6-DoF chain of chapter 3.6
(eqs 3.45-3.66, corrected; ``variant="thesis"``)."""

from __future__ import annotations

import dataclasses
import math

from humanbody.exceptions import InvalidMeasurement
from humanbody.model.builders._common import (
    HALF_PI,
    THESIS_FRAME,
    THESIS_RPY,
    DHStep,
    add_frames,
    bone_visuals,
    dh_chain,
    finish_chain,
    limb_segment,
    place_in_world,
    plate_visuals,
    provenance,
    resolve_table,
    side_suffix,
)
from humanbody.model.chain import Chain, Inertial, Joint, Link
from humanbody.person.anthropometry import (
    DEFAULT_TABLE,
    AnthropometricTable,
    segment_length,
    warn_unusual_lengths,
)
from humanbody.person.subject import LENGTH_NAMES, Subject

AAOS = "AAOS1965"
#: The thesis's ankle angle minus ours [rad]: its zero has the foot in line with the shank,
#: ours the standing foot at 90 degrees to it.
ANKLE_OFFSET = HALF_PI
#: The thesis's knee angle is minus ours: its theta_3 is negative in flexion, our
#: ``knee_flexion`` positive (flexion positive on both sides, as Rajagopal 2016's knee_angle).
KNEE_SIGN = -1.0
#: The variants of the leg (and of the whole body, whose legs they are): ``gait``, the joints a
#: gait lab measures (a 3-DoF hip, a knee that hyperextends; the default), and ``thesis``, the
#: thesis's chain as printed (corrected), which its matrices check.
VARIANTS = ("gait", "thesis")
DEFAULT_VARIANT = "gait"
#: Knee limits of the gait variant [deg]: hyperextension 10 deg as gait2392's knee_angle_r
#: (range -120 .. 10 deg, negative in flexion [Delp1990]_; OpenSim's IK of its subject01 walk
#: reaches 1.06 deg of hyperextension, standing knees 5.6 deg), flexion 135 [AAOS1965]_.
GAIT_KNEE_LIMITS = (-10.0, 135.0)
GAIT_KNEE_SOURCE = "gait2392 knee_angle_r (hyperextension 10) [Delp1990]; AAOS1965 (flexion 135)"
#: Ankle limits of the gait leg [deg]: the ankle_angle_r range of RajagopalLaiUhlrich2023
#: (opensim-models: Rajagopal et al. 2016 with Lai et al. 2017 and Uhlrich et al. 2022), -50 ..
#: 50 deg; plantarflexion 50 is AAOS1965's too. AAOS1965's dorsiflexion of 20 deg is the
#: passive range with the knee extended: Hamner's subject02 run in opensim-models reaches
#: 26 deg in OpenSim's own IK and 33 deg in ours (our zero is the standing foot, 7 deg from
#: OpenSim's there), which a 20 deg stop (and Rajagopal 2016's 30) clamped. The thesis variant
#: keeps AAOS1965's -50 .. 20.
GAIT_ANKLE_LIMITS = (-50.0, 50.0)
GAIT_ANKLE_SOURCE = "RajagopalLaiUhlrich2023 ankle_angle_r; AAOS1965 (plantarflexion 50)"
#: Hip rotation limits [deg]: Rajagopal 2016's hip_rotation_r range (-40 .. 40 deg).
HIP_ROTATION_LIMITS = (-40.0, 40.0)
HIP_ROTATION_SOURCE = "Rajagopal2016 hip_rotation_r"


def check_variant(variant: str) -> str:
    """``variant`` if it is one of ``VARIANTS``.

    Raises:
        InvalidMeasurement: It is not.
    """
    if variant not in VARIANTS:
        raise InvalidMeasurement("variant", variant, accepted=" or ".join(VARIANTS))
    return variant


def build_leg(
    subject: Subject,
    *,
    table: str | AnthropometricTable = DEFAULT_TABLE,
    side: str = "right",
    floating_base: bool = False,
    variant: str = DEFAULT_VARIANT,
) -> Chain:
    """Build the leg: hip 3 (``thesis``: 2), knee 1, ankle 2, toe 1.

    ``variant="thesis"``: the thesis's 6-DoF chain; the effector frame's pose is its H_6^0
    (eqs 3.45-3.66) with eqs 3.61 and 3.65 corrected (see ``docs/thesis-deviations.md``).

    ``variant="gait"`` (the default): the joints a gait lab measures, as OpenSim's gait2392 and
    Rajagopal 2016: the hip a ball of three hinges in series, ``hip_flexion``, then
    ``hip_adduction`` about the flexed thigh's antero-posterior axis, then ``hip_rotation``
    (internal positive) about its long axis (OpenSim's ``hip_r`` CustomJoint: rotations about
    the pelvis's z, x, y, body-fixed, in its y-up frame; in our z-up world at zero, about -y,
    +x and +z for the right leg); the knee hyperextends to 10 deg (``GAIT_KNEE_LIMITS``).
    Below the hip every frame is the thesis variant's, and at zero the two are the same pose.

    Args:
        subject: The subject; lengths ``femur``, ``tibia`` and ``foot`` (ankle to toe tip)
            override the estimates.
        table: Anthropometric table key or table.
        side: ``"right"`` or ``"left"`` (the mirror image); joint names end in ``_r``/``_l``.
        floating_base: Hang the model on a free joint (``root_joint``) instead of the world.
        variant: ``"gait"`` or ``"thesis"`` (``VARIANTS``).

    Returns:
        The chain: a ``root`` link at the hip, fixed to the world, carrying ``thesis_0`` (the
        thesis's O_0) so that the leg is vertical at zero in a z-up world with the foot at 90
        degrees to the shank: the thesis's theta_5 is our ``ankle_dorsiflexion`` + pi/2
        (``<thesis_offset>``); its theta_3 is minus our ``knee_flexion`` (the knee turns about
        -z so that flexion is positive). The thesis's theta_1 turns the leg medially for a
        right leg: we call it ``hip_adduction`` (as OpenSim's ``hip_adduction_r``).
    """
    sfx = side_suffix(side)
    check_variant(variant)
    tab = resolve_table(table)
    tab.check_population(subject)
    warn_unusual_lengths(subject, LENGTH_NAMES["leg"], tab)
    l_f = segment_length(subject, "femur", tab)
    l_t = segment_length(subject, "tibia", tab)
    l_foot = segment_length(subject, "foot", tab)
    thigh = limb_segment(subject, tab, "thigh", "femur")
    shank = limb_segment(subject, tab, "shank", "tibia")
    foot = limb_segment(subject, tab, "foot", "foot")
    steps = _leg_steps(sfx, variant, (l_f, l_t, l_foot), (thigh, shank, foot))
    links, joints = dh_chain(THESIS_FRAME, steps, "effector")
    if variant == "gait":
        links, joints = _ball_hip(links, joints, sfx)
    add_frames(
        links,
        joints,
        (
            ("hip", "thigh", (0.0, 0.0, 0.0)),
            ("knee", "shank", (0.0, 0.0, 0.0)),
            ("ankle", "foot", (0.0, 0.0, 0.0)),
            ("toe", "toes", (0.0, 0.0, 0.0)),
            ("thigh_com", "thigh", (thigh.com, 0.0, 0.0)),
            ("shank_com", "shank", (shank.com, 0.0, 0.0)),
            ("foot_com", "foot", (foot.com, 0.0, 0.0)),
        ),
    )
    links, joints = place_in_world(links, joints, (0.0, 0.0, 0.0), THESIS_RPY["leg"])
    chain = Chain(
        name=f"leg_{subject.name}",
        kind="leg",
        links=tuple(links),
        joints=tuple(joints),
        effector="effector",
        lengths=(("femur", l_f), ("tibia", l_t), ("foot", l_foot)),
        provenance=(*provenance(subject, tab, "leg"), ("variant", variant)),
        side=side,
        thesis_offsets=(
            (f"knee_flexion{sfx}", 0.0, KNEE_SIGN),
            (f"ankle_dorsiflexion{sfx}", ANKLE_OFFSET, 1.0),
        ),
    )
    return finish_chain(chain, floating_base=floating_base)


def _leg_steps(sfx: str, variant: str, lengths: tuple[float, float, float], segments) -> tuple:
    """The leg's six DH steps (hip 2, knee, ankle 2, toe), the thesis's chain."""
    l_f, l_t, l_foot = lengths
    thigh, shank, foot = segments
    foot_width = 2 * foot.radius
    return (
        DHStep(f"hip_adduction{sfx}", "hip_link", 0.0, HALF_PI, (-45, 30), AAOS),
        DHStep(
            f"hip_flexion{sfx}",
            "thigh",
            l_f,
            0.0,
            (-30, 120),
            AAOS,
            thigh.inertial("z"),
            bone_visuals(l_f, thigh.radius),
        ),
        DHStep(
            f"knee_flexion{sfx}",
            "shank",
            l_t,
            -HALF_PI,
            (0, 135) if variant == "thesis" else GAIT_KNEE_LIMITS,
            AAOS if variant == "thesis" else GAIT_KNEE_SOURCE,
            shank.inertial("z"),
            bone_visuals(l_t, shank.radius),
            sign=KNEE_SIGN,
        ),
        DHStep(f"ankle_inversion{sfx}", "ankle_link", 0.0, HALF_PI, (-15, 35), AAOS),
        DHStep(
            f"ankle_dorsiflexion{sfx}",
            "foot",
            l_foot / 2,
            0.0,
            (-50, 20) if variant == "thesis" else GAIT_ANKLE_LIMITS,
            AAOS if variant == "thesis" else GAIT_ANKLE_SOURCE,
            foot.inertial("z"),
            plate_visuals(l_foot / 2, foot.radius, foot_width),
            offset=ANKLE_OFFSET,
        ),
        DHStep(
            f"toe_extension{sfx}",
            "toes",
            l_foot / 2,
            0.0,
            (-40, 70),
            AAOS,
            None,
            plate_visuals(l_foot / 2, foot.radius / 2, foot_width),
        ),
    )


#: The gait hip's hinges in the thigh's frame at zero (x down the femur, y anterior, z lateral
#: for the right leg), parent first: flexion about the lateral axis, adduction about the
#: anterior axis (the knee towards the midline), internal rotation about the femur's long axis
#: upwards (the knee's front towards the midline). Limits [deg] and their sources.
GAIT_HIP = (
    ("hip_flexion", "hip_flexion_link", (0.0, 0.0, 1.0), (-30.0, 120.0), AAOS),
    ("hip_adduction", "hip_adduction_link", (0.0, 1.0, 0.0), (-45.0, 30.0), AAOS),
    ("hip_rotation", "thigh", (-1.0, 0.0, 0.0), HIP_ROTATION_LIMITS, HIP_ROTATION_SOURCE),
)


def _ball_hip(links: list[Link], joints: list[Joint], sfx: str) -> tuple[list[Link], list[Joint]]:
    """The thesis's two hip hinges (adduction, then flexion into the thigh) replaced by
    ``GAIT_HIP``'s three, the thigh's frame at zero unchanged: the first hinge's frame is the
    thesis's flexion frame (Rx(pi/2) from ``thesis_0``), the others coincide with it at zero."""
    old_add, old_flex = joints[0], joints[1]
    assert old_add.name == f"hip_adduction{sfx}" and old_flex.name == f"hip_flexion{sfx}"
    new_links = [links[0]] + [Link(link, Inertial.virtual()) for _, link, *_ in GAIT_HIP[:2]]
    new_links += [link for link in links[1:] if link.name != old_add.child]
    new_joints = []
    parent = old_add.parent
    for k, (name, child, axis, (lo, hi), source) in enumerate(GAIT_HIP):
        new_joints.append(
            dataclasses.replace(
                old_flex,
                name=f"{name}{sfx}",
                parent=parent,
                child=child,
                rpy=old_flex.rpy if k == 0 else (0.0, 0.0, 0.0),
                axis=axis,
                lower=math.radians(lo),
                upper=math.radians(hi),
                limit_source=source,
            )
        )
        parent = child
    return new_links, [*new_joints, *joints[2:]]
