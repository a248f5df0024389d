"""Lab data through a model: fk (frame positions), id (joint torques, external loads), ik
(joint angles from measured markers), scale (a model calibrated on a static trial). Each
command parses and checks its arguments, makes one call to ``workflows.lab``, writes the result
through ``reports`` and prints its line."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from humanbody import constants as defaults
from humanbody.cli import _args, _output
from humanbody.cli._command import Command
from humanbody.cli._errors import UsageError

# -- fk: frame positions along a joint-angle trajectory, on stdout or -o OUT.csv -------------


def _fk_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("urdf", type=Path, metavar="FILE.urdf")
    _args.add_angles_args(p, required=True, motion=False)
    p.add_argument(
        "--frame",
        action="extend",
        nargs="+",
        metavar="NAME",
        help="frames to report (default: the effector)",
    )
    p.add_argument(
        "--relative-to",
        metavar="FRAME",
        help="express every position in this frame, e.g. thesis_0 (default: the world)",
    )
    _args.add_file_output(p, "OUT.(csv|parquet)", "default: CSV on stdout; .parquet: needs pyarrow")


def cmd_fk(args: argparse.Namespace) -> int:
    from humanbody.reports.lab import fk_csv, write_fk
    from humanbody.workflows.lab import forward_kinematics

    _output.parquet_needs_pyarrow(args.output)
    stage = _output.Stages("fk", 3)
    run = forward_kinematics(
        args.urdf,
        _args.angle_file(args),  # type: ignore[arg-type]
        frames=args.frame,
        relative_to=args.relative_to,
        stage=stage,
    )
    stage("writing")
    if args.output is None:
        sys.stdout.write(fk_csv(run))
    else:
        _output.write_file(args.output, write_fk, run)
    stage.done()
    return 0


FK = Command(
    name="fk",
    help="frame positions along a joint-angle trajectory",
    arguments=_fk_arguments,
    run=cmd_fk,
    file_outputs=(("output", "-o"),),
)

# -- id: RNEA joint torques along a trajectory, with external loads, on stdout or -o ---------


def _platform_arg(text: str) -> tuple[int, str]:
    number, sep, body = text.partition("=")
    try:
        n = int(number)
    except ValueError:
        n = 0
    if not sep or n < 1 or not body.strip():
        raise argparse.ArgumentTypeError(
            f"expected N=BODY with N a platform number >= 1, got {text!r}"
        )
    return n, body.strip()


def _id_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("urdf", type=Path, metavar="FILE.urdf")
    _args.add_angles_args(p, required=True)
    p.add_argument(
        "--gravity",
        type=_args.gravity_arg,
        default=defaults.DEFAULT_GRAVITY,
        metavar="GX,GY,GZ",
        help="gravity in the model's base frame [m/s^2] (default "
        + ",".join(f"{g:g}" for g in defaults.DEFAULT_GRAVITY)
        + ")",
    )
    p.add_argument(
        "--loads",
        type=Path,
        metavar="FILE.(toml|xml|c3d)",
        help="external forces and moments on named bodies (docs/loads.md): a TOML "
        "description, an OpenSim ExternalLoads .xml (its bodies through --coordinate-map) "
        "or a C3D file with force platforms",
    )
    _args.add_lab_axes_arg(p, "the loads' forces, points and moments given in ground")
    p.add_argument(
        "--platform-body",
        type=_platform_arg,
        action="append",
        metavar="N=BODY",
        help="with --loads FILE.c3d: force platform N (from 1) acts on BODY (repeatable)",
    )
    p.add_argument(
        "--per-kg",
        action="store_true",
        help="mass-normalised torques [N m/kg]: divided by --mass, else the subject's mass "
        "written in the model, else the model's total mass",
    )
    _args.add_mass_arg(p, "body mass of --per-kg [kg]")
    _args.add_file_output(
        p,
        "OUT.(csv|sto|parquet)",
        "default: CSV on stdout; .sto: OpenSim's inverse-dynamics format; .parquet: needs pyarrow",
    )
    _add_no_figures(p, "OUT.png (the moments over time) and OUT_gait_cycle.png")


def _add_no_figures(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument(
        "--no-figures",
        action="store_true",
        help=f"write the data only, not the figures beside -o ({what})",
    )


def cmd_id(args: argparse.Namespace) -> int:
    from humanbody.model.pinocchio import load_model
    from humanbody.reports.lab import id_csv, write_id, write_id_sto
    from humanbody.workflows.lab import inverse_dynamics

    robot = load_model(args.urdf)
    sto = args.output is not None and args.output.suffix.lower() == ".sto"
    if args.output is not None and args.output.suffix.lower() not in (".sto", ".csv", ".parquet"):
        raise UsageError(f"-o {args.output}: expected OUT.csv, OUT.sto or OUT.parquet")
    _output.parquet_needs_pyarrow(args.output)
    if args.output is not None and not args.no_figures:
        from humanbody.files import check_output_file
        from humanbody.reports.lab_figures import id_figure_paths

        for path in id_figure_paths(args.output.with_suffix("")):
            check_output_file(path, flag="-o", inputs=_output.inputs(args))
    stage = _output.Stages("id", 4)
    run = inverse_dynamics(
        args.urdf,
        _args.angle_file(args),  # type: ignore[arg-type]
        loads=args.loads,
        platform_bodies=args.platform_body or (),
        lab_axes=args.lab_axes,
        per_kg=args.per_kg,
        mass=args.mass,
        gravity=args.gravity,
        robot=robot,
        stage=stage,
    )
    if run.residuals is not None:
        print(f"humanbody id: {run.residuals}", file=sys.stderr)
    stage("writing")
    if sto:
        try:
            write_id_sto(run, args.output)
        except OSError as e:
            raise UsageError(f"-o {args.output}: cannot write ({e.strerror})") from e
    elif args.output is None:
        sys.stdout.write(id_csv(run))
    else:
        _output.write_file(args.output, write_id, run)
    if args.output is not None and not args.no_figures:
        _id_figures(run, args.output)
    stage.done()
    return 0


def _id_figures(run: object, output: Path) -> list[Path]:
    """The moments over time beside -o (and over the gait cycle when the loads are on one
    body, whose plates' vertical force gives its foot strikes)."""
    from humanbody.reports.lab_figures import id_figures, vertical_force

    loads = run.loads  # type: ignore[attr-defined]
    bodies = sorted(set(loads.bodies)) if loads is not None else []
    stance = None
    if len(bodies) == 1:
        try:
            stance = vertical_force(loads, bodies=bodies)
        except ValueError:  # no load expressed in the lab: no foot strikes to read
            stance = None
    columns = dict(zip(run.names, run.columns, strict=True))  # type: ignore[attr-defined]
    per_kg = run.mass is not None  # type: ignore[attr-defined]
    return id_figures(run.t, columns, output.with_suffix(""), per_kg, stance)  # type: ignore[attr-defined]


ID = Command(
    name="id",
    help="rigid-body RNEA joint torques of any URDF along a trajectory",
    arguments=_id_arguments,
    run=cmd_id,
    file_outputs=(("output", "-o"),),
)

# -- ik: joint angles (and base pose) that fit measured markers, to -o ANGLES ----------------


def _ik_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("urdf", type=Path, metavar="FILE.urdf")
    p.add_argument(
        "--markers",
        type=Path,
        required=True,
        metavar="FILE.trc|FILE.c3d",
        help="measured markers (TRC or C3D; extra markers in the file are ignored; at most "
        f"{defaults.MAX_IK_FRAMES:,} frames, about 4 min of fitting: split longer recordings)",
    )
    p.add_argument(
        "--marker-set",
        type=Path,
        metavar="FILE.toml",
        help="[markers.NAME] tables with frame, offset [m], weight, or a shipped set's name "
        "(default: the set humanbody scale wrote beside the URDF, else the chain's shipped "
        "set, data/marker_sets/CHAIN.toml)",
    )
    p.add_argument(
        "--floating-base",
        action="store_true",
        help="fit the base pose too (markers in a lab frame); otherwise the markers are in "
        "the model's base frame",
    )
    p.add_argument(
        "--max-gap",
        type=float,
        metavar="S",
        help="longest gap of a marker filled by spline [s] (default: the marker reader's)",
    )
    _args.add_lab_axes_arg(p, "the markers")
    _args.add_file_output(
        p,
        "ANGLES.csv|ANGLES.mot",
        "angles CSV [rad] with marker errors, or an OpenSim .mot [deg] (with "
        "NAME_marker_errors.sto beside it)",
        required=True,
    )
    _add_no_figures(p, "NAME.png (the angles over time) and NAME_marker_errors.png")


def cmd_ik(args: argparse.Namespace) -> int:
    import numpy as np

    from humanbody.files import check_output_file
    from humanbody.reports.angles import FORMATS, marker_errors_path, write_angles
    from humanbody.workflows.lab import inverse_kinematics

    suffix = args.output.suffix.lower()
    if suffix not in FORMATS:
        raise UsageError(
            f"-o {args.output}: unknown format {suffix or '(no suffix)'}; accepted: "
            + ", ".join(FORMATS)
        )
    inputs = _output.inputs(args)
    check_output_file(args.output, flag="-o", inputs=inputs)
    if suffix == ".mot":
        check_output_file(marker_errors_path(args.output), flag="-o", inputs=inputs)
    if not args.no_figures:
        from humanbody.reports.lab_figures import ik_figure_paths

        for path in ik_figure_paths(args.output.with_suffix("")):
            check_output_file(path, flag="-o", inputs=inputs)
    run = inverse_kinematics(
        args.urdf,
        args.markers,
        marker_set=args.marker_set,
        floating_base=args.floating_base,
        lab_axes=args.lab_axes,
        max_gap=args.max_gap,
        progress=_output.tty(),
        note=lambda line: print(line, file=sys.stderr),
    )
    result = run.result
    fitted = result.markers_used > 0
    written = write_angles(result, args.output)
    if not args.no_figures:
        from humanbody.reports.lab_figures import ik_figures

        written += ik_figures(result, args.output.with_suffix(""))
    k = int(np.nanargmax(result.max_error))
    print(
        f"ik: {fitted.sum()} of {len(result.t)} frames fitted with "
        f"{len(result.marker_set.markers)} markers"
        f"{' and a floating base' if result.floating_base else ''}; RMS marker error "
        f"median {1e3 * np.nanmedian(result.rms_error):.3g} mm, largest marker error "
        f"{1e3 * result.max_error[k]:.3g} mm ({result.worst_marker[k]} at t = "
        f"{result.t[k]:.6g} s); wrote {', '.join(map(str, written))}"
    )
    return 0


#: -o is checked by cmd_ik, after its format (and the .mot's marker errors file beside it).
IK = Command(
    name="ik",
    help="joint angles (and base pose) that fit measured markers",
    arguments=_ik_arguments,
    run=cmd_ik,
)

# -- scale: a subject's model calibrated on their static trial, to -o SUBJECT.urdf -----------


def _scale_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("chain", choices=["arm", "body", "leg"])
    p.add_argument(
        "--static",
        type=Path,
        required=True,
        metavar="FILE.trc|FILE.c3d",
        help="the subject's static trial (standing still; its frames averaged)",
    )
    p.add_argument(
        "--marker-set",
        type=Path,
        required=True,
        metavar="FILE.toml|NAME",
        help='markers with their landmarks (landmark = "asis_r", ...; docs/markers.md), or a '
        "shipped set's name, e.g. opensim_gait_leg",
    )
    _args.add_subject_args(
        p,
        default=False,
        words=("standing height (default: from the measured lengths)", "body mass (required)"),
        table=False,
    )
    p.add_argument("--side", choices=["right", "left"], help="arm, leg: the side (default right)")
    p.add_argument(
        "--variant", choices=["gait", "thesis"], help="leg, body: as build's (default gait)"
    )
    p.add_argument(
        "--floating-base", action="store_true", help="build the model on a free root joint"
    )
    p.add_argument(
        "--time-range",
        type=_time_range,
        metavar="T0,T1",
        help="the static frames to average [s] (default: every frame)",
    )
    _args.add_lab_axes_arg(p, "the static trial's markers")
    _args.add_file_output(
        p,
        "SUBJECT.urdf",
        "the calibrated model; its marker set is written beside it as SUBJECT.markers.toml, "
        "which ik then uses",
        required=True,
    )


def _time_range(text: str) -> tuple[float, float]:
    import math

    try:
        a, b = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected T0,T1 in seconds") from None
    if not (math.isfinite(a) and math.isfinite(b) and 0 <= a < b):
        raise argparse.ArgumentTypeError(f"{text!r}: expected 0 <= T0 < T1, finite [s]")
    return a, b


def cmd_scale(args: argparse.Namespace) -> int:
    from humanbody.files import check_output_file
    from humanbody.motion.ik import calibrated_marker_set_path
    from humanbody.reports.calibration import write_calibration
    from humanbody.workflows.lab import marker_set_file, scale

    if args.mass is None:
        raise UsageError("--mass: required: the subject's body mass [kg], in [20, 300]")
    if args.chain == "body" and args.side is not None:
        raise UsageError("--side applies to the arm and leg chains (the body has both sides)")
    if args.chain == "arm" and args.variant is not None:
        raise UsageError("--variant applies to the leg and body chains")
    marker_set = marker_set_file(args.marker_set)
    inputs = [*_output.inputs(args), marker_set]
    check_output_file(args.output, flag="-o", inputs=inputs)
    check_output_file(calibrated_marker_set_path(args.output), flag="-o", inputs=inputs)
    result = scale(
        args.chain,
        args.static,
        marker_set,
        mass=args.mass,
        name=args.output.stem,
        height=args.height,
        sex=args.sex,
        side=args.side or "right",
        lab_axes=args.lab_axes,
        time_range=args.time_range,
        variant=args.variant,
        floating_base=args.floating_base,
    )
    written = write_calibration(result, args.output)
    for line in result.report_lines():
        print(line)
    print(f"scale: wrote {', '.join(map(str, written))}")
    return 0


#: -o and the marker set beside it are checked by cmd_scale, the marker set among the inputs.
SCALE = Command(
    name="scale",
    help="a subject's model calibrated on their static trial (joint centres from landmarks)",
    arguments=_scale_arguments,
    run=cmd_scale,
)
