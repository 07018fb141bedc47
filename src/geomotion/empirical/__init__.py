"""Empirical local connection and power metric from test motions (dissertation ch. 7).

The pipeline of §7.1: sample shapes ``α``, command small shape velocities ``α̇``, measure the
body velocity ``ξ`` and the power ``P`` over ``dt``, then fit

* the local connection ``A(α)`` (``ξ = −A α̇``) by kernel-weighted local-linear regression on a
  shape grid (:func:`fit_connection`), and
* the dissipative power metric ``M_p(α)`` (``P² = α̇ᵀ M_p α̇``, eqs. 7.1–7.2) from
  ``P² dt² = dαᵀ M_p dα`` (eqs. 7.4–7.6, :func:`fit_power_metric`),

bundled as an :class:`EmpiricalFit` that becomes a
:class:`~geomotion.locomotion.TabulatedConnection` (:meth:`EmpiricalFit.connection_field`) and
saves to / loads from JSON or NPZ; a saved fit loads back as a connection
(:func:`fitted_connection`) and :func:`fit_dataset` is the ``geomotion fit`` front door.
:func:`cartographic_map` finds coordinates in which the metric is as Euclidean as possible
(fig. 7.2B). CSV formats are in :mod:`geomotion.empirical.synthetic`,
which also synthesises samples from a known model; the shipped datasets
(:func:`shipped_dataset`) are SYNTHETIC, generated from ``serpenoid-low-re``.

Errata (eqs. 7.3–7.6 as printed)
--------------------------------
* Eq. 7.4 writes the cross term as ``c (dα1²)(dα2²)``. With ``M_p = [[a, c/2], [c/2, b]]``
  (eq. 7.2), ``dαᵀ M_p dα = a dα1² + c dα1 dα2 + b dα2²``: the term is ``c dα1 dα2``, as the
  middle column of eq. 7.5's matrix has it (a quartic term would not be a metric).
* Eqs. 7.5–7.6 multiply the columns ``[dα1², dα1 dα2, dα2²]`` by the unknowns ``[a, b, c]``;
  matching the columns they are ``[a, c, b]``. The fit solves for ``(a, c, b)`` in column order.
* Eq. 7.3, ``E_cost² = ∫ dαᵀ M_p dα``, is not the "pathlength weighted by M_p" the text
  describes; that (and ``∫ P dt`` by eq. 7.1) is ``E_cost = ∫ √(dαᵀ M_p dα)``.
"""

from typing import TYPE_CHECKING

from geomotion._lazy import lazy_exports

#: public name → defining module; each loads on first use (geomotion._lazy)
_EXPORTS = {
    "CONNECTION_COLUMNS": "geomotion.empirical.synthetic",
    "FIT_FORMAT": "geomotion.empirical.model",
    "FIT_FRAME": "geomotion.empirical.fitted",
    "FIT_GRID": "geomotion.empirical.fitted",
    "FitRun": "geomotion.empirical.fitted",
    "FittedBody": "geomotion.empirical.fitted",
    "POWER_COLUMNS": "geomotion.empirical.synthetic",
    "CartographicMap": "geomotion.empirical.cartographic",
    "ConnectionSamples": "geomotion.empirical.synthetic",
    "EmpiricalFit": "geomotion.empirical.model",
    "PowerSamples": "geomotion.empirical.synthetic",
    "cartographic_map": "geomotion.empirical.cartographic",
    "fit_connection": "geomotion.empirical.fit",
    "fit_dataset": "geomotion.empirical.fitted",
    "fitted_connection": "geomotion.empirical.fitted",
    "fit_from_csv": "geomotion.empirical.fit",
    "fit_power_metric": "geomotion.empirical.fit",
    "fit_samples": "geomotion.empirical.fit",
    "make_shipped_datasets": "geomotion.empirical.synthetic",
    "read_connection_csv": "geomotion.empirical.synthetic",
    "read_power_csv": "geomotion.empirical.synthetic",
    "shipped_dataset": "geomotion.empirical.synthetic",
    "spring_network": "geomotion.empirical.cartographic",
    "synthetic_samples": "geomotion.empirical.synthetic",
    "write_connection_csv": "geomotion.empirical.synthetic",
    "write_power_csv": "geomotion.empirical.synthetic",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

if TYPE_CHECKING:  # the static view of the lazy names, for mypy and editors
    from geomotion.empirical.cartographic import CartographicMap, cartographic_map, spring_network
    from geomotion.empirical.fit import (
        fit_connection,
        fit_from_csv,
        fit_power_metric,
        fit_samples,
    )
    from geomotion.empirical.fitted import (
        FIT_FRAME,
        FIT_GRID,
        FitRun,
        FittedBody,
        fit_dataset,
        fitted_connection,
    )
    from geomotion.empirical.model import FIT_FORMAT, EmpiricalFit
    from geomotion.empirical.synthetic import (
        CONNECTION_COLUMNS,
        POWER_COLUMNS,
        ConnectionSamples,
        PowerSamples,
        make_shipped_datasets,
        read_connection_csv,
        read_power_csv,
        shipped_dataset,
        synthetic_samples,
        write_connection_csv,
        write_power_csv,
    )

__all__ = [
    "CONNECTION_COLUMNS",
    "FIT_FORMAT",
    "FIT_FRAME",
    "FIT_GRID",
    "FitRun",
    "FittedBody",
    "POWER_COLUMNS",
    "CartographicMap",
    "ConnectionSamples",
    "EmpiricalFit",
    "PowerSamples",
    "cartographic_map",
    "fit_connection",
    "fit_dataset",
    "fitted_connection",
    "fit_from_csv",
    "fit_power_metric",
    "fit_samples",
    "make_shipped_datasets",
    "read_connection_csv",
    "read_power_csv",
    "shipped_dataset",
    "spring_network",
    "synthetic_samples",
    "write_connection_csv",
    "write_power_csv",
]
