"""The spider jumper (chapter 6): hybrid vaulting/unsupported/flight model and jump regimes.

A point-mass body is pushed off the ground by a rear leg of two massless segments whose knee
holds a pre-loaded torsional spring, while a massless front leg, pinned freely at the body,
stands on the ground in front (§6.3, figs. 6.3–6.4). Released, the jumper either vaults about
the front foot before launching off the rear leg, or lifts off the front foot at once
(unsupported; in the stiff limit, *aiming* along the spring's initial line of action) (§6.4).
:func:`simulate_jump` integrates the phases with event-detected transitions;
:func:`initial_front_reaction` is the initial-reaction test of eq. (6.2) (corrected, see
:mod:`geomotion.jumping.regimes`); ``ρ`` (eq. 6.1) is defined for the torsional spring in
:func:`stiffness_ratio`. Frame and angle conventions are fixed once in
:mod:`geomotion.jumping.model`.

Front doors (each returns a result with ``success``, ``message``, ``to_dict()`` and
``summary()``):

* :class:`Jumper` (``Jumper.from_options`` builds one from ``geomotion jump``'s options);
* :func:`simulate_jump` → :class:`JumpResult` (with :class:`Phase` and :class:`JumpTrajectory`);
  :func:`jump_report` → :class:`JumpReport`, the ``jump --json`` document;
* :func:`start_regime` → :class:`StartRegime`, the initial-reaction test and the vaulting
  boundary; :func:`classify_jump` names the jump type of a simulated jump;
* :func:`run_jump_sweep` → :class:`JumpSweepResult`, an ``α₁ × ρ`` sweep through
  :func:`geomotion.sweeps.run_sweep` (one row per point from :func:`jump_sweep_point`).

Modules: :mod:`~geomotion.jumping.model` (parameters, start), :mod:`~geomotion.jumping.dynamics`
(phase equations J1–J4), :mod:`~geomotion.jumping.regimes` (eq. 6.2, jump types),
:mod:`~geomotion.jumping.simulate` (the hybrid simulation), :mod:`~geomotion.jumping.results`
and :mod:`~geomotion.jumping.sweep`.

Glossary: ``α₁`` front-leg angle (from the spring's line of action to the front leg, at the hip),
``α₂`` knee bend (0 straight; ``α₂₀`` its initial value), ``β`` aim angle (the line of action's
elevation at release), ``ℓ`` rear foot–hip distance, ``L`` foot spacing, ``L₁, L₂`` rear-leg
segments, ``L₃`` front leg, ``φ`` direction of the front foot→body line, ``P`` rear-leg push,
``C`` front-leg compression, ``ρ = k / (m g (L₁ + L₂))``.
"""

from typing import TYPE_CHECKING

from geomotion._lazy import lazy_exports

#: public name → defining module; each loads on first use (geomotion._lazy)
_EXPORTS = {
    "DEFAULT_AIMING_TOLERANCE": "geomotion.jumping.regimes",
    "DEFAULT_ANGLE_RANGE": "geomotion.jumping.sweep",
    "DEFAULT_FRONT_LEG_ANGLE": "geomotion.jumping.model",
    "DEFAULT_GRAVITY": "geomotion.jumping.model",
    "DEFAULT_KNEE_ANGLE": "geomotion.jumping.model",
    "DEFAULT_KNEE_STIFFNESS": "geomotion.jumping.model",
    "DEFAULT_MASS": "geomotion.jumping.model",
    "DEFAULT_SEGMENT_LENGTH": "geomotion.jumping.model",
    "DEFAULT_STIFFNESS_RANGE": "geomotion.jumping.sweep",
    "DEFAULT_STIFFNESS_RATIO": "geomotion.jumping.model",
    "FRONT_LEG_ANGLE_MARGIN": "geomotion.jumping.model",
    "JUMPER_LENGTH_RATIO_RANGE": "geomotion.jumping.model",
    "JUMPER_SCALE_RANGE": "geomotion.jumping.model",
    "JUMP_TYPES": "geomotion.jumping.regimes",
    "JumpReport": "geomotion.jumping.results",
    "JumpResult": "geomotion.jumping.results",
    "JumpSweepResult": "geomotion.jumping.sweep",
    "JumpTrajectory": "geomotion.jumping.results",
    "Jumper": "geomotion.jumping.model",
    "KNEE_ANGLE_MIN": "geomotion.jumping.model",
    "MAX_JUMP_SWEEP_POINTS": "geomotion.jumping.sweep",
    "OPTION_FRONT_LEG_ANGLE_DEG": "geomotion.jumping.model",
    "PHASE_NAMES": "geomotion.jumping.results",
    "Phase": "geomotion.jumping.results",
    "STIFFNESS_RATIO_RANGE": "geomotion.jumping.model",
    "STIFF_LIMIT_BOUNDARY": "geomotion.jumping.regimes",
    "StartRegime": "geomotion.jumping.regimes",
    "check_jump_row": "geomotion.jumping.sweep",
    "classify_jump": "geomotion.jumping.regimes",
    "front_reaction": "geomotion.jumping.dynamics",
    "front_reaction_as_printed": "geomotion.jumping.regimes",
    "front_reaction_eq_6_2": "geomotion.jumping.regimes",
    "initial_front_reaction": "geomotion.jumping.regimes",
    "jump_report": "geomotion.jumping.simulate",
    "jump_sweep_point": "geomotion.jumping.sweep",
    "knee_angle_from_length": "geomotion.jumping.dynamics",
    "knee_position": "geomotion.jumping.model",
    "knee_stiffness_for_ratio": "geomotion.jumping.model",
    "largest_front_leg_angle": "geomotion.jumping.regimes",
    "mechanical_energy": "geomotion.jumping.dynamics",
    "pinned_acceleration": "geomotion.jumping.regimes",
    "pivot_position": "geomotion.jumping.dynamics",
    "pivot_velocity": "geomotion.jumping.dynamics",
    "pivoting_dynamics": "geomotion.jumping.dynamics",
    "rear_leg_force": "geomotion.jumping.dynamics",
    "rear_leg_length": "geomotion.jumping.dynamics",
    "rear_reaction": "geomotion.jumping.dynamics",
    "run_jump_sweep": "geomotion.jumping.sweep",
    "simulate_jump": "geomotion.jumping.simulate",
    "spring_energy": "geomotion.jumping.dynamics",
    "start_regime": "geomotion.jumping.regimes",
    "starts_with_vault": "geomotion.jumping.regimes",
    "stiffness_ratio": "geomotion.jumping.model",
    "unsupported_acceleration": "geomotion.jumping.dynamics",
    "vault_aim_boundary": "geomotion.jumping.regimes",
    "vaulting_boundary": "geomotion.jumping.regimes",
    "vaulting_dynamics": "geomotion.jumping.dynamics",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

if TYPE_CHECKING:  # the static view of the lazy names, for mypy and editors
    from geomotion.jumping.dynamics import (
        front_reaction,
        knee_angle_from_length,
        mechanical_energy,
        pivot_position,
        pivot_velocity,
        pivoting_dynamics,
        rear_leg_force,
        rear_leg_length,
        rear_reaction,
        spring_energy,
        unsupported_acceleration,
        vaulting_dynamics,
    )
    from geomotion.jumping.model import (
        DEFAULT_FRONT_LEG_ANGLE,
        DEFAULT_GRAVITY,
        DEFAULT_KNEE_ANGLE,
        DEFAULT_KNEE_STIFFNESS,
        DEFAULT_MASS,
        DEFAULT_SEGMENT_LENGTH,
        DEFAULT_STIFFNESS_RATIO,
        FRONT_LEG_ANGLE_MARGIN,
        JUMPER_LENGTH_RATIO_RANGE,
        JUMPER_SCALE_RANGE,
        KNEE_ANGLE_MIN,
        OPTION_FRONT_LEG_ANGLE_DEG,
        STIFFNESS_RATIO_RANGE,
        Jumper,
        knee_position,
        knee_stiffness_for_ratio,
        stiffness_ratio,
    )
    from geomotion.jumping.regimes import (
        DEFAULT_AIMING_TOLERANCE,
        JUMP_TYPES,
        STIFF_LIMIT_BOUNDARY,
        StartRegime,
        classify_jump,
        front_reaction_as_printed,
        front_reaction_eq_6_2,
        initial_front_reaction,
        largest_front_leg_angle,
        pinned_acceleration,
        start_regime,
        starts_with_vault,
        vault_aim_boundary,
        vaulting_boundary,
    )
    from geomotion.jumping.results import PHASE_NAMES, JumpReport, JumpResult, JumpTrajectory, Phase
    from geomotion.jumping.simulate import jump_report, simulate_jump
    from geomotion.jumping.sweep import (
        DEFAULT_ANGLE_RANGE,
        DEFAULT_STIFFNESS_RANGE,
        MAX_JUMP_SWEEP_POINTS,
        JumpSweepResult,
        check_jump_row,
        jump_sweep_point,
        run_jump_sweep,
    )

__all__ = [
    "DEFAULT_AIMING_TOLERANCE",
    "DEFAULT_ANGLE_RANGE",
    "DEFAULT_FRONT_LEG_ANGLE",
    "DEFAULT_GRAVITY",
    "DEFAULT_KNEE_ANGLE",
    "DEFAULT_KNEE_STIFFNESS",
    "DEFAULT_MASS",
    "DEFAULT_SEGMENT_LENGTH",
    "DEFAULT_STIFFNESS_RANGE",
    "DEFAULT_STIFFNESS_RATIO",
    "FRONT_LEG_ANGLE_MARGIN",
    "JUMPER_LENGTH_RATIO_RANGE",
    "JUMPER_SCALE_RANGE",
    "JUMP_TYPES",
    "JumpReport",
    "JumpResult",
    "JumpSweepResult",
    "JumpTrajectory",
    "Jumper",
    "KNEE_ANGLE_MIN",
    "MAX_JUMP_SWEEP_POINTS",
    "OPTION_FRONT_LEG_ANGLE_DEG",
    "PHASE_NAMES",
    "Phase",
    "STIFFNESS_RATIO_RANGE",
    "STIFF_LIMIT_BOUNDARY",
    "StartRegime",
    "check_jump_row",
    "classify_jump",
    "front_reaction",
    "front_reaction_as_printed",
    "front_reaction_eq_6_2",
    "initial_front_reaction",
    "jump_report",
    "jump_sweep_point",
    "knee_angle_from_length",
    "knee_position",
    "knee_stiffness_for_ratio",
    "largest_front_leg_angle",
    "mechanical_energy",
    "pinned_acceleration",
    "pivot_position",
    "pivot_velocity",
    "pivoting_dynamics",
    "rear_leg_force",
    "rear_leg_length",
    "rear_reaction",
    "run_jump_sweep",
    "simulate_jump",
    "spring_energy",
    "start_regime",
    "starts_with_vault",
    "stiffness_ratio",
    "unsupported_acceleration",
    "vault_aim_boundary",
    "vaulting_boundary",
    "vaulting_dynamics",
]
