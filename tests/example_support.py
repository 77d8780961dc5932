"""Shared helpers of the worked-example tests: the computed examples and the printed Tables 1-12."""

import csv
from functools import lru_cache
from importlib.resources import files


@lru_cache(maxsize=None)
def examples() -> dict:
    from rocket_sym.report.examples import compute_examples

    return compute_examples()


def printed(K: float, J: float, tau1: float, case: str) -> str:
    """The printed table entry (as text, with its printed precision) for K, J, tau1 and a case column."""
    with (files("rocket_sym.data") / "tables-1-12.csv").open() as handle:
        for row in csv.DictReader(handle):
            if (float(row["K"]), float(row["J"]), float(row["tau1"])) == (K, J, tau1):
                return row[case]
    raise KeyError((K, J, tau1, case))


def digits(text: str) -> int:
    """Decimal places of a printed number ('.1050' -> 4)."""
    return len(text.split(".")[1]) if "." in text else 0
