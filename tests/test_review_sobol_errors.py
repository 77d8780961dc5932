"""Review (rev): the Sobol standard errors of ``montecarlo`` against the spread over seeds, on the real rocket.

``numeric.montecarlo`` states each index's error as the standard error of the estimator's mean divided by
the output's variance "taken as known".  On ``generic.toml`` the variance's own sampling error is of the
same size as the numerator's for the total indices (their Jansen terms are tight), so the stated
``total_error`` is too small: over 80 seeds of 1000 base samples the spread of ``direction.thrust_offset``'s
total index was 0.0066 against a stated 0.0040 (1.63 times; the spread's own scatter is 8 %).  The toy of
``test_numeric_montecarlo.py`` (tolerance 0.6-1.6) does not see it.  A delta-method error of the ratio
(the covariance of each estimator's terms with the variance's) would.
"""

from importlib.resources import files

import numpy as np
import pytest

from rocket_sym.numeric import montecarlo as mc
from rocket_sym.numeric.linear_budget import linear_budget
from rocket_sym.numeric.rocket import load_rocket
from rocket_sym.numeric.sampling import build_model


@pytest.mark.xfail(strict=True, reason="review: total_error leaves out the variance's sampling error")
def test_stated_total_index_error_matches_the_spread_over_seeds_on_the_generic_rocket():
    model = build_model(load_rocket(files("rocket_sym.data") / "generic.toml"))
    budget = linear_budget(model)
    runs = [mc.run(mc.make_plan(model, 1000, seed=seed, sobol_samples=1000, budget=budget), budget=budget,
                   progress=False).sobol for seed in range(60)]
    values = [r["direction.thrust_offset"]["total"] for r in runs]
    stated = np.mean([r["direction.thrust_offset"]["total_error"] for r in runs])
    # 60 runs: the spread is known to about 9 %; 1.3 is over three of those from 1.
    assert 0.7 < np.std(values, ddof=1) / stated < 1.3


@pytest.mark.xfail(strict=True, reason="review: --sobol-samples 1 gives an infinite standard error the JSON refuses")
def test_one_sobol_base_sample_is_refused_up_front_or_gives_valid_json(capsys):
    # One base sample has no standard error (_standard_error returns inf): the markdown prints "± inf" and
    # the JSON dies after the run with "the output's shares.rocket.mass.first_order_error is inf".
    from rocket_sym.cli import main

    status = main(["montecarlo", str(files("rocket_sym.data") / "generic.toml"), "--samples", "50",
                   "--sobol-samples", "1", "--format", "json", "--quiet"])
    captured = capsys.readouterr()
    if status == 0:
        import json

        json.loads(captured.out, parse_constant=lambda c: pytest.fail(f"non-JSON constant {c}"))
    else:
        assert status == 2 and "--sobol-samples" in captured.err, captured.err
