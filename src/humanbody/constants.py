"""One home for every library default: gravity, the thesis's loads and materials, the limits of
long runs (the default subject lives beside ``Subject``: ``person.subject.DEFAULT_SUBJECT``).
The command line takes its defaults and help texts from here.
"""

from __future__ import annotations

#: Standard gravity as the thesis uses it [m/s^2].
STANDARD_GRAVITY = 9.81
#: Default gravity of ``id``, in the model's base frame [m/s^2].
DEFAULT_GRAVITY = (0.0, 0.0, -STANDARD_GRAVITY)

#: Thesis fig. 4.9: forearm weight and the load held in the hand [N].
FOREARM_WEIGHT_N = 25.0
HAND_LOAD_N = 150.0

#: Thesis chapter 4.3.1: bone (E = 16,700 MPa, nu = 0.3, density 1640 kg/m^3) and muscle
#: (E = 2,000 MPa, nu = 0.43, weight neglected); each biceps head 100 mm^2.
BONE_YOUNGS_MODULUS_PA, BONE_POISSON, BONE_DENSITY_KG_M3 = 16.7e9, 0.3, 1640.0
MUSCLE_YOUNGS_MODULUS_PA, MUSCLE_POISSON = 2.0e9, 0.43
MUSCLE_AREA_M2 = 100e-6

#: Subjects per chunk of the spine cohort's fast path (``spine.fast_cohort``; about 0.3 s of its
#: work a chunk on this machine's cores). ``population`` chooses its own (``default_chunk``).
POPULATION_CHUNK = 10000
#: ``population``'s default chunk: about ``POPULATION_CHUNKS_PER_WORKER`` tasks a worker (so
#: that a slow task leaves the others work to share), within [``POPULATION_CHUNK_MIN``,
#: ``POPULATION_CHUNK_MAX``] subjects: at 1,000,000 subjects on 2 workers 25,000 a task, where
#: the per-task costs (the Pinocchio cross-check, two Parquet parts) are 5-10 % of the task's.
POPULATION_CHUNK_MIN, POPULATION_CHUNK_MAX = 1000, 25000
POPULATION_CHUNKS_PER_WORKER = 4
#: ``population``'s report trains the surrogate at scale on datasets of at least this many
#: subjects: with the default 20 % held out, 100 unseen subjects, enough for a 99th percentile
#: of the error.
POPULATION_SURROGATE_MIN_N = 500

#: Longest marker gap ``ik --max-gap`` / ``read_markers(max_gap_s=)`` may ask to fill [s]: a
#: spline through a marker's samples says nothing of where it was for longer than this.
MAX_GAP_LIMIT_S = 10.0
#: Most frames ``humanbody ik`` fits in one run: about 4 minutes at the ~400 frames/s of its
#: solver on 2 cores (2,000 frames in 5.1 s, issue 26); a longer recording is refused before the
#: work, to be split.
MAX_IK_FRAMES = 100_000
#: Most rows ``fk``, ``id`` and the angle readers take from one angles file: 10^6 rows (about
#: 4.6 h at 60 Hz) run in about 30 s and 0.75 GB on 2 cores (issue 23); a longer file is refused
#: from its line count before it is parsed, to be split.
MAX_ANGLE_ROWS = 2_000_000
#: ``impact``: the integrator's default step [s], justified by
#: ``tests/impact/test_convergence.py`` (``docs/impact.md``, "Numerics"), and the default
#: simulated time [s] (the pulse and the rebound that follows it).
IMPACT_STEP_S = 1.0e-4
IMPACT_DURATION_S = 0.3
#: ``impact --belt``: the belt presets (``impact.belt.BELT_PRESETS``; ``none`` is no belt).
IMPACT_BELTS = ("none", "standard", "pretensioned", "load-limited", "pretensioned-load-limited")
#: ``impact --optimise-belt``'s search bounds [N] (assumptions, not a published characteristic:
#: docs/impact.md): a pretensioner holding up to 1.5 kN, a load limiter between 2 and 8 kN.
IMPACT_PRETENSION_BOUNDS_N = (0.0, 1500.0)
IMPACT_LOAD_LIMIT_BOUNDS_N = (2000.0, 8000.0)
