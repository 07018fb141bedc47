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

from geomotion.jumping import dynamics, model, regimes, results, simulate, sweep
from geomotion.jumping.dynamics import *  # noqa: F403
from geomotion.jumping.model import *  # noqa: F403
from geomotion.jumping.regimes import *  # noqa: F403
from geomotion.jumping.results import *  # noqa: F403
from geomotion.jumping.simulate import *  # noqa: F403
from geomotion.jumping.sweep import *  # noqa: F403

__all__ = sorted(
    {
        *dynamics.__all__,
        *model.__all__,
        *regimes.__all__,
        *results.__all__,
        *simulate.__all__,
        *sweep.__all__,
    }
)
