"""The claims table of the report's conclusions 1-2, for ``rocket-sym reproduce`` (markdown and JSON).

The numbers and the verdicts are :func:`rocket_sym.numeric.conclusions.conclusions_table`'s; this module
only lays them out: one row per claim (its sweep, how much the error moved over it, the steps for the
claim, the verdict), then each claim's errors in mils, rocket by rocket and source by source.

Examples
--------
>>> doc = {"claims": {}, "factors": {}, "rockets": [], "skipped": [], "rule": "r"}
>>> print(render_markdown(doc).splitlines()[0])
# The report's conclusions 1-2 tested with the fuller model
"""

from __future__ import annotations

from rocket_sym.markdown import table

__all__ = ["render_markdown", "summary_line", "CAPTION"]

CAPTION = ("The report's conclusions 1-2 tested with the fuller model: each claim swept one factor at a time "
           "over the example rockets, with a verdict derived from the numbers by a stated rule")
"""The part's title in ``reproduce``'s contents."""


def _moved(series) -> str:
    changes = [100 * (s["mils"][-1] / s["mils"][0] - 1) for s in series if s["mils"][0]]
    if not changes:
        return "—"
    lo, hi = min(changes), max(changes)
    return f"{lo:+.0f} %" if abs(hi - lo) < 0.5 else f"{lo:+.0f} % to {hi:+.0f} %"


def render_markdown(doc: dict) -> str:
    """The claims table and each claim's numbers.

    Parameters
    ----------
    doc : dict
        :func:`rocket_sym.numeric.conclusions.conclusions_table`'s document.

    Returns
    -------
    str
        Markdown.
    """
    lines = ["# The report's conclusions 1-2 tested with the fuller model", "",
             "Each claim of the report's CONCLUSIONS 1-2, flown in the fuller planar model (the example rockets' own "
             "drag, damping, burnout and mass variation where their files give them; `docs/full_model.md`), one "
             "factor swept at a time around each rocket, the errors measured at the unswept rocket's "
             "x − x₁ = 36 λ/2π. *Moved* is how much the error changed from the first to the last value of the "
             "sweep (the range over the rockets and sources). Rule: " + doc["rule"] + ".", ""]
    if doc.get("assumptions"):
        lines += ["Rests on " + doc["assumptions"] + "; the other assumptions are dropped where the rocket's file "
                  "gives the data (`validate` says which for each rocket).", ""]
    rows = []
    for key, c in doc["claims"].items():
        f = doc["factors"][c["factor"]]
        sweep = f"{f['label']}, s = {', '.join(f'{v:g}' for v in f['values'])}"
        rows.append([str(c["conclusion"]), c["claim"], sweep, _moved(c["series"]), f"{c['steps_for']}/{c['steps']}",
                     f"**{c['verdict']}**"])
    lines.append(table(["conclusion", "claim", "sweep", "moved", "steps for", "verdict"], rows))
    lines += ["", f"Rockets: {', '.join(f'`{r}`' for r in doc['rockets'])}."]
    if doc["skipped"]:
        lines += ["", "Not swept: " + "; ".join(doc["skipped"]) + "."]
    for key, c in doc["claims"].items():
        f = doc["factors"][c["factor"]]
        lines += ["", f"## {c['claim']} (conclusion {c['conclusion']})", "", c["text"] + ".", ""]
        header = ["rocket", "source"] + [f"s = {v:g}" for v in f["values"]]
        lines.append(table(header, [[f"`{s['rocket']}`", s["source"]] + [f"{m:.4g}" for m in s["mils"]]
                                    for s in c["series"]]))
    return "\n".join(lines) + "\n"


def summary_line(doc: dict) -> str:
    """The contents line: how many claims hold, hold only where, fail, counted from the verdicts.

    Parameters
    ----------
    doc : dict
        The claims table; only each claim's ``"verdict"`` is read.

    Returns
    -------
    str
        For example ``"9 claims: 5 hold, 4 hold only where the numbers say, 0 fail"``.
    """
    words = [c["verdict"] for c in doc["claims"].values()]
    return (f"{len(words)} claims: {words.count('holds')} hold, {words.count('holds only where')} hold only "
            f"where the numbers say, {words.count('fails')} fail")
