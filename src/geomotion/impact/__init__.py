"""Tethered-projectile bounces (chapter 5): impulse model, energy ellipse, hybrid simulation.

A planar puck flies free until its tether goes taut, bounces off it and flies on. The package
predicts the bounce with the closed-form impulse model (eqs. 5.7–5.8, 5.15–5.26), with the
geometric energy-ellipse construction (eqs. 5.11–5.14, 5.27–5.29), and with the full hybrid
spring-tether dynamics (eqs. 5.1–5.6, 5.30–5.31), and quantifies the gap between them (eq. 5.9,
§5.7). Frame and sign conventions are fixed once in :mod:`geomotion.impact.puck`.

Glossary: ``ψ`` tether angle (velocity direction from the tether direction ``r̂``), ``α`` offset
angle (attachment→centre line from ``r̂``), ``ℓ`` attachment radius, ``κ = I/(mR²)``, ``e``
coefficient of restitution, ``u = v_r + ω ℓ sin α`` attachment velocity along the tether,
``m_eff = (1/m + ℓ² sin²α / I)⁻¹``, ``ρ = √(k/m) L₀ / v_θ``.
"""

from geomotion._deprecation import renamed
from geomotion.impact import commands as _commands
from geomotion.impact import convergence as _convergence
from geomotion.impact import critical as _critical
from geomotion.impact import damping as _damping
from geomotion.impact import ellipse as _ellipse
from geomotion.impact import hybrid as _hybrid
from geomotion.impact import impulse as _impulse
from geomotion.impact import outcomes as _outcomes
from geomotion.impact import puck as _puck
from geomotion.impact import restitution_check as _restitution_check
from geomotion.impact import tether_error as _tether_error
from geomotion.impact import trajectory as _trajectory
from geomotion.impact import worked as _worked
from geomotion.impact.commands import *  # noqa: F403
from geomotion.impact.convergence import *  # noqa: F403
from geomotion.impact.critical import *  # noqa: F403
from geomotion.impact.damping import *  # noqa: F403
from geomotion.impact.ellipse import *  # noqa: F403
from geomotion.impact.hybrid import *  # noqa: F403
from geomotion.impact.impulse import *  # noqa: F403
from geomotion.impact.outcomes import *  # noqa: F403
from geomotion.impact.puck import *  # noqa: F403
from geomotion.impact.restitution_check import *  # noqa: F403
from geomotion.impact.tether_error import *  # noqa: F403
from geomotion.impact.trajectory import *  # noqa: F403
from geomotion.impact.worked import *  # noqa: F403

__all__ = [
    *_commands.__all__,
    *_convergence.__all__,
    *_critical.__all__,
    *_damping.__all__,
    *_ellipse.__all__,
    *_hybrid.__all__,
    *_impulse.__all__,
    *_outcomes.__all__,
    *_puck.__all__,
    *_restitution_check.__all__,
    *_tether_error.__all__,
    *_trajectory.__all__,
    *_worked.__all__,
]

__getattr__ = renamed(
    "geomotion.impact", {"kinetic_energy": ("geomotion.impact", "puck_kinetic_energy")}
)
