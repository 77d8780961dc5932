"""Tables 1-24: every printed value of Tables 1-12 reproduced at its printed precision.

Three printed values of the transcription differ from the computed ones by just over half a unit of
their last place (the computed value lies within 0.05 units of the rounding boundary, on the other
side): they are listed in NEAR_BOUNDARY_DISAGREEMENTS, checked to be exactly that, and reported by
``rocket-sym tables``.  The computed values are converged to ~1e-10 (tests/test_numeric_accuracy.py),
so these are the 1965 computation's own last-digit errors (or transcription slips), not ours.
"""

import csv
import io
import json
import math

import pytest

from rocket_sym.report import tables as T
from rocket_sym.report.grid import CASES, table_parameters

NEAR_BOUNDARY_DISAGREEMENTS = {
    (5, 3.0, "yaw_rate"): ".0318",          # computed 0.031852
    (7, 3.0, "yaw_angle"): ".0471",         # computed 0.047047
    (10, 1.0, "off_axis_thrust"): ".293",   # computed 0.293546
}


@pytest.fixture(scope="module")
def cells():
    return T.compute_tables()


@pytest.mark.parametrize("table", range(1, 13), ids=[f"table_{n:02d}" for n in range(1, 13)])
def test_table_printed_values_reproduced(cells, table):
    compared = [c for c in cells if c.table == table and c.printed]
    assert compared, "every one of Tables 1-12 has printed values"
    for c in compared:
        key = (c.table, c.tau1, c.case)
        a = c.agreement
        if key in NEAR_BOUNDARY_DISAGREEMENTS:
            assert c.printed == NEAR_BOUNDARY_DISAGREEMENTS[key]
            assert a.status == "mismatch" and 0.5 < a.units_off < 0.6, (key, c.y_over_x, a)
            scaled = c.y_over_x * 10**a.decimals
            assert abs(scaled - (math.floor(scaled) + 0.5)) < 0.05, (key, c.y_over_x)
            continue
        assert a.status in ("match", "tie"), (
            f"Table {table}, tau1 = {c.tau1}, {c.case}: printed {c.printed}, computed {c.y_over_x!r} "
            f"rounds to {a.rounded}")


def test_count_of_printed_values_and_lost_cells(cells):
    printed = T.printed_values()
    assert len(printed) == 136  # 12 tables x 12 cells, less the lost B = 1 column of Tables 5 and 6
    for table in (5, 6):
        assert not any(c.printed for c in cells if c.table == table and c.case == "off_axis_thrust")
    assert all(c.printed for c in cells if c.table == 9)  # Table 9's B = 1 column survived in the CSV


@pytest.mark.parametrize("table", range(13, 25), ids=[f"table_{n:02d}" for n in range(13, 25)])
def test_table_computed_without_printed_values(cells, table):
    K, J = table_parameters(table)
    rows = [c for c in cells if c.table == table]
    assert len(rows) == 12 and all(c.printed is None for c in rows)
    assert all(c.K == K and c.J == J and math.isfinite(c.y_over_x) and c.y_over_x > 0 for c in rows)
    # Same trend as every printed table: y/x falls as tau1 grows, for each disturbance.
    for case in CASES:
        values = [c.y_over_x for c in rows if c.case == case]
        assert values == sorted(values, reverse=True)


def test_csv_has_288_rows_with_contract_columns(cells):
    rows = list(csv.DictReader(io.StringIO(T.render(cells, "csv"))))
    assert len(rows) == 288
    assert list(rows[0])[:6] == ["table", "K", "J", "tau1", "case", "y_over_x"]
    assert {r["case"] for r in rows} == {"yaw_angle", "yaw_rate", "off_axis_thrust"}
    assert [int(r["table"]) for r in rows[::12]] == list(range(1, 25))
    assert float(rows[0]["y_over_x"]) == cells[0].y_over_x


def test_json_and_latex_and_markdown(cells):
    data = json.loads(T.render(cells, "json"))
    assert len(data["tables"]) == 24 and data["summary"]["mismatch"] == len(NEAR_BOUNDARY_DISAGREEMENTS)
    assert data["tables"][6]["K"] == 0.10 and data["tables"][6]["J"] == 0.10
    latex = T.render(cells, "latex")
    assert latex.count("\\begin{tabular}") == 24
    markdown = T.render(cells, "markdown")
    assert markdown.count("## Table ") == 24 and "Table 10, τ1 = 1.0, off_axis_thrust" in markdown


@pytest.mark.parametrize("value, printed, status", [
    (0.0935, ".0935", "match"),
    (0.09354, ".0935", "match"),
    (0.09356, ".0935", "mismatch"),
    (0.12345, ".1234", "tie"),
    (0.12345, ".1235", "tie"),
    (0.1234500002, ".1234", "mismatch"),
])
def test_compare_printed(value, printed, status):
    assert T.compare_printed(value, printed).status == status


def test_other_length_has_no_printed_comparison():
    cells = T.compute_tables(2 * math.pi)
    assert all(c.printed is None for c in cells)


def test_bad_length_is_refused():
    import argparse

    from rocket_sym.commands import tables as command

    with pytest.raises(ValueError, match="--length"):
        command.run(argparse.Namespace(length=-1.0, format="csv"))
