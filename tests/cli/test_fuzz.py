"""The command line under property-based fuzzing: every case is a success or one clean refusal.

Bounded for CI (a fixed number of examples, a deterministic seed); set GEOMOTION_FUZZ_EXAMPLES
for a larger budget, and run ``python tests/cli/fuzzing.py --examples N`` for the inventory.
"""

import os

from hypothesis import HealthCheck, Phase, given, settings
from tests.cli.fuzzing import GOOD, argv, cases, run_case

EXAMPLES = int(os.environ.get("GEOMOTION_FUZZ_EXAMPLES", "60"))


@settings(
    max_examples=EXAMPLES,
    derandomize=True,
    database=None,
    deadline=None,
    phases=[Phase.explicit, Phase.generate],
    suppress_health_check=list(HealthCheck),
)
@given(cases())
def test_no_command_gives_a_traceback_a_hang_or_a_non_finite_success(case):
    outcome = run_case(argv(*case))
    assert outcome.kind in GOOD, (
        f"{outcome.kind}: geomotion {' '.join(outcome.args)}\n{outcome.detail}"
    )


def test_the_classifier_can_fail():
    assert run_case(["plan", "minitaur", "--knots", "abc"]).kind == "refused"
    assert run_case(["systems"]).kind == "ok"
    assert run_case(["bounce", "--tether-angle", "0", "--offset", "-90"]).kind == "ok"
