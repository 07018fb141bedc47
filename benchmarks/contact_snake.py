"""Contact-weighted snake (app. A.4–A.5): time and result of each optimal gait of the study.

Run with ``python benchmarks/contact_snake.py`` (about 1–2 minutes on 2 cores, one case at a
time, its two optimisations side by side). For contact = normal, elbow-up and elbow-down and
n = 1…4 wavelengths it prints the maximum-displacement and the maximum-efficiency gait's net
translation per cycle (body lengths), efficiency (translation / power-metric path length), SLSQP
iterations, wall time and whether a shape bound is active — the cases of the report's
contact-snake section (:func:`geomotion.studies.contact_snake.optimise_contact_case`), timed one
by one. The section
itself, as the report runs it: ``python benchmarks/report_sections.py
contact_snake:contact_snake_study``.
"""

from __future__ import annotations

from geomotion.studies.contact_snake import BOUND, DEFAULT_SHARPNESS, optimise_contact_case


def main() -> None:
    print(f"{'contact':<11}{'n':>2}  {'objective':<13}{'|g_xy|':>8}{'η':>9}   it     s  bound")
    for contact in ("normal", "elbow-up", "elbow-down"):
        for waves in (1.0, 2.0, 3.0, 4.0):
            case = optimise_contact_case(contact, waves, DEFAULT_SHARPNESS, BOUND)
            for objective in ("efficiency", "displacement"):
                res = case[objective]
                flag = "yes" if res["bounds"] else "no"
                state = "" if res["success"] else "  (not converged)"
                print(
                    f"{contact:<11}{waves:>2.0f}  {objective:<13}{res['moved']:8.4f}"
                    f"{res['efficiency']:9.4f}  {res['iterations']:3d} {res['wall_s']:5.1f}"
                    f"  {flag}{state}",
                    flush=True,
                )


if __name__ == "__main__":
    main()
