"""A cohort's spine analysis on the fast path: ``analyse_cohort``'s results in closed form.

``analyse_cohort`` runs RNEA in Pinocchio for every subject and frame. Here the rigid-body
torques, the torques with the springs and the disturbing forces come from the closed form of
``humanbody.spine.fast`` (``FastSpineModel.run``: a few matrix products for the whole cohort),
with each subject's parameters read from its own chain (``PlanarChain.from_spines``: measured
segment lengths and springs included), and the spring torques from ``PlanarChain`` as in
``analyse_cohort``. Pinocchio still defines the numbers, as in a population: every chunk of
``COHORT_CHUNK`` subjects checks a sample of them (``cross_check_sample``: spread over the chunk,
and its shortest, tallest, lightest and heaviest) against ``analyse_cohort`` on their chains
and against their frame Jacobians (``fast.cross_check_chains``), every frame, and raises
``FastPathMismatch`` above ``CROSS_CHECK_RTOL``.

The closed form holds for the spine chains ``build_spine`` writes: three revolute joints about
y in series, no rotated joint frame, the masses on the links' axes. A cohort with any other
chain runs through ``analyse_cohort`` instead (which refuses what it cannot batch).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from humanbody.constants import POPULATION_CHUNK
from humanbody.model.chain import Chain
from humanbody.motion.motion import Motion
from humanbody.spine.analysis import SPINE_JOINTS, SpineResult, analyse_cohort
from humanbody.spine.fast import (
    CROSS_CHECK_RTOL,
    FastSpine,
    FastSpineModel,
    _rows,
    cross_check_chains,
    cross_check_sample,
)
from humanbody.spine.planar import PlanarChain

Array = npt.NDArray[np.float64]
#: Subjects per cross-checked chunk (``constants.POPULATION_CHUNK``).
COHORT_CHUNK = POPULATION_CHUNK
#: ``engine="auto"`` takes the fast path from this many subjects: below, the cross-check of a
#: chunk's sample (a Pinocchio model loaded per sampled subject) costs more than RNEA for all.
FAST_COHORT_MIN = 64
ENGINES = ("auto", "fast", "pinocchio")
_LINKS = ("trunk", "neck", "head")
_ZERO = (0.0, 0.0, 0.0)
_AXES = ((0.0, 1.0, 0.0),) * 3
_REVOLUTE = ("revolute",) * 3
_SERIES = ("trunk", "trunk", "neck", "neck", "head")


def closed_form_fields(chain: Chain) -> list[list[float]] | None:
    """The six ``PlanarChain`` rows of ``chain`` (as ``PlanarChain.from_spine`` reads them), or
    None if the closed form does not describe it: it needs every joint frame unrotated, the
    joints ``SPINE_JOINTS`` revolute about y in series, each placed on its parent link's axis at
    that link's length, all other joints fixed, and mass only on the trunk, neck and head, with
    the centres of mass on the links' axes. One pass over the chain (it runs for every subject).
    """
    spine = []
    for joint in chain.joints:
        if joint.rpy != _ZERO:
            return None
        if joint.type != "fixed":
            spine.append(joint)
    if len(spine) != 3:
        return None
    trunk, neck, head = spine
    lengths = dict(chain.lengths)
    if (
        (trunk.name, neck.name, head.name) != SPINE_JOINTS
        or (trunk.type, neck.type, head.type) != _REVOLUTE
        or (trunk.axis, neck.axis, head.axis) != _AXES
        or (trunk.child, neck.parent, neck.child, head.parent, head.child) != _SERIES
        or neck.xyz != (0.0, 0.0, lengths.get("trunk"))
        or head.xyz != (0.0, 0.0, lengths.get("neck"))
    ):
        return None
    inertials = {link.name: link.inertial for link in chain.links if link.inertial is not None}
    springs = {s.link: s for s in chain.springs}
    if len(inertials) != 3 or any(n not in inertials or n not in springs for n in _LINKS):
        return None
    ine = [inertials[n] for n in _LINKS]
    if any(i.com[0] != 0.0 or i.com[1] != 0.0 for i in ine):
        return None
    spring = [springs[n] for n in _LINKS]
    return [
        [i.mass for i in ine],
        [i.com[2] for i in ine],
        [lengths["trunk"], lengths["neck"], lengths.get("head", 0.0)],
        [i.inertia[3] for i in ine],  # iyy: the sagittal rotation axis y
        [s.stiffness * s.count for s in spring],
        [s.height for s in spring],
    ]


def analyse_cohort_fast(
    chains: list[Chain],
    motion: Motion,
    *,
    ids: Sequence[str] | None = None,
    chunk: int = COHORT_CHUNK,
    rtol: float = CROSS_CHECK_RTOL,
    progress: bool = False,
    desc: str = "analysis",
) -> list[SpineResult]:
    """``analyse_cohort(chains, motion)`` in closed form, cross-checked against Pinocchio.

    The results equal ``analyse_cohort``'s to rounding (``tests/spine/test_spine_fast_cohort.py``:
    1e-12 of each quantity's largest magnitude); their arrays are read-only views of arrays
    allocated once for the cohort, and without springs ``tau`` is ``tau_rnea`` itself, as
    there. ``ids`` name the subjects in a ``FastPathMismatch`` (default: the chains' names).
    A cohort with a chain the closed form does not describe (``closed_form_fields``)
    runs through ``analyse_cohort``.

    Raises:
        FastPathMismatch: A sampled subject differs from Pinocchio by more than ``rtol``.
    """
    fields = [closed_form_fields(c) for c in chains]
    if any(f is None for f in fields):
        return analyse_cohort(chains, motion, progress=progress, desc=desc)
    from concurrent.futures import ThreadPoolExecutor

    from tqdm import tqdm

    from humanbody.spine.fast import _one_blas_thread

    p = PlanarChain(*np.array(fields).transpose(1, 0, 2))  # (S, 3) each
    model = FastSpineModel(motion, g=p.g)
    count, n = len(chains), model.frames
    springs = bool(np.any(p.stiffness))
    # F1..F3, tau1..tau3 and, with springs, tau_rnea1..3 per subject
    buf = np.empty((count, 9 if springs else 6, n))
    ids = np.array([c.name for c in chains] if ids is None else list(ids))
    height, mass = p.lengths.sum(axis=1), p.masses.sum(axis=1)  # proportional to the subjects'
    bar = tqdm(total=count, desc=desc, unit="subject", disable=not progress, leave=False)
    # Pinocchio checks each chunk's sample in a second thread (its Python and Pinocchio's calls
    # hold the GIL) while this one computes the chunk (in BLAS, one thread, without the GIL).
    with ThreadPoolExecutor(1) as pool, _one_blas_thread():
        for start in range(0, count, chunk):
            stop = min(start + chunk, count)
            pick = cross_check_sample(height[start:stop], mass[start:stop])
            sample = model.run(_rows(p, start + pick))
            check = pool.submit(
                cross_check_chains,
                ids[start + pick],
                [chains[start + i] for i in pick],
                sample,
                motion,
                rtol=rtol,
            )
            fast = model.run(_rows(p, slice(start, stop)), out=buf[start:stop])
            check.result()  # raises FastPathMismatch
            _same_as_checked(fast, pick, sample, ids[start + pick])
            bar.update(stop - start)
    bar.close()
    forces, tau = buf[:, 0:3].transpose(0, 2, 1), buf[:, 3:6].transpose(0, 2, 1)
    if springs:
        tau_rnea = buf[:, 6:9].transpose(0, 2, 1)
        tau_spring = model.spring_torques(p).transpose(0, 2, 1)
    else:
        tau_rnea, tau_spring = tau, np.zeros((count, n, 3))
    for array in (forces, tau, tau_rnea, tau_spring):
        array.flags.writeable = False
    return [
        SpineResult(motion, tau_rnea[s], tau_spring[s], tau[s], forces[s]) for s in range(count)
    ]


#: The sample is computed on its own before its chunk (so that Pinocchio can check it while the
#: chunk runs); the chunk's rows of those subjects must equal it to this (BLAS may sum in
#: another order for another number of rows), which carries the check over to them.
SAME_RTOL = 1e-12


def _same_as_checked(fast: FastSpine, pick: npt.NDArray[np.int64], sample: FastSpine, ids) -> None:
    """Raise ``FastPathMismatch`` unless the chunk's rows ``pick`` equal the checked sample."""
    from humanbody.exceptions import FastPathMismatch
    from humanbody.spine.fast import relative_difference

    for name in ("tau_rnea", "tau", "forces"):
        for k, row in enumerate(pick):
            rel = relative_difference(getattr(fast, name)[row], getattr(sample, name)[k])
            if not np.all(rel <= SAME_RTOL):
                i = int(np.argmax(~(rel <= SAME_RTOL)))
                label = f"{'F' if name == 'forces' else name}{i + 1} (chunk against its sample)"
                raise FastPathMismatch(ids[k].item(), label, float(rel[i]), SAME_RTOL)


__all__ = [
    "COHORT_CHUNK",
    "ENGINES",
    "FAST_COHORT_MIN",
    "analyse_cohort_fast",
    "closed_form_fields",
]
