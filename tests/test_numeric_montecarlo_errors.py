"""The Sobol standard errors of ``montecarlo`` against the spread over seeds, on the real rocket.

Found by review: with the output's variance taken as known, the stated ``total_error`` was too small on
``generic.toml`` (over 80 seeds of 1000 base samples the spread of ``direction.thrust_offset``'s total index
was 0.0066 against a stated 0.0040, 1.63 times): the variance's own sampling error is as large as the
numerator's where the Jansen terms are tight.  The delta method for the ratio counts it; the toy of
``test_numeric_montecarlo.py`` (tolerance 0.6-1.6) could not see the difference.
"""

from importlib.resources import files

import numpy as np
import pytest

from rocket_sym.numeric import montecarlo as mc
from rocket_sym.numeric.linear_budget import linear_budget
from rocket_sym.numeric.rocket import load_rocket
from rocket_sym.numeric.sampling import build_model


def test_stated_total_index_error_matches_the_spread_over_seeds_on_the_generic_rocket():
    model = build_model(load_rocket(files("rocket_sym.data") / "generic.toml"))
    budget = linear_budget(model)
    runs = [mc.run(mc.make_plan(model, 1000, seed=seed, sobol_samples=1000, budget=budget), budget=budget,
                   progress=False).sobol for seed in range(60)]
    # 60 runs: the spread is known to about 9 %; 0.7 and 1.3 are over three of those from 1.
    for name in runs[0]:
        for key in ("first_order", "total"):
            spread = np.std([r[name][key] for r in runs], ddof=1)
            stated = np.mean([r[name][key + "_error"] for r in runs])
            assert 0.7 < spread / stated < 1.3, (name, key, spread, stated)


def test_one_sobol_base_sample_is_refused_up_front_or_gives_valid_json(capsys):
    # One base sample has no standard error: found by review, the markdown printed "± inf" and the JSON died
    # after the run with "the output's shares.rocket.mass.first_order_error is inf".
    from rocket_sym.cli import main

    status = main(["montecarlo", str(files("rocket_sym.data") / "generic.toml"), "--samples", "50",
                   "--sobol-samples", "1", "--format", "json", "--quiet"])
    captured = capsys.readouterr()
    if status == 0:
        import json

        json.loads(captured.out, parse_constant=lambda c: pytest.fail(f"non-JSON constant {c}"))
    else:
        assert status == 2 and "--sobol-samples" in captured.err, captured.err
