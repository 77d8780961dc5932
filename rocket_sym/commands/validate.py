"""``rocket-sym validate ROCKET.toml``: where the linear theory holds for this rocket, source by source.

JSON keys (stable): ``rocket``, ``assumptions`` ({key: the report's assumption it restores}), ``sources``
({source id of ``assess``: {"title", "linear_mils", "fuller_mils", "restored_mils",
"restored_minus_linear", "fuller_minus_linear_percent", "effects": {assumption: {"mils", "percent",
"modelled"[, "reason"]}}, "largest_angle_of_attack_rad", "modelled_assumptions"}}), ``verdict`` (str),
``largest_angle_of_attack_rad``, ``angle_of_attack_basis`` (what that angle is), ``not_modelled``
({assumption: why the file gives no data to question it}; its effects are ``null``, never 0), ``notes``
(what the rocket file does not give and what stands in for it).  The computation is
:func:`rocket_sym.numeric.validation.validate`.
"""

from __future__ import annotations

from rocket_sym.commands.document import cell, rocket_command
from rocket_sym.numeric.full_rocket import ASSUMPTIONS
from rocket_sym.numeric.validation import validate

__all__ = ["validate_document", "render_markdown", "run"]


def validate_document(rocket) -> dict:
    """The ``validate --format json`` document of a loaded rocket.

    Parameters
    ----------
    rocket : Rocket
        From :func:`~rocket_sym.numeric.rocket.load_rocket`; flown as ``assess`` and in the fuller model.

    Returns
    -------
    dict
        The linear and fuller value of each error source and each assumption's effect.
    """
    return validate(rocket).to_dict()


def render_markdown(doc: dict) -> str:
    """A person's view of :func:`validate_document`.

    What ``validate`` prints by default; ``reproduce`` writes one such page per example rocket to
    ``validation.md``.

    Parameters
    ----------
    doc : dict
        The document of :func:`validate_document`.

    Returns
    -------
    str
        Markdown: a table of the sources (linear, fuller, restored, each assumption's effect in mils and
        %), the verdict, the largest angle of attack and the notes on the rocket file.
    """
    keys = list(ASSUMPTIONS)
    lines = [f"# {doc['rocket']}: the linear theory against the fuller model", "",
             "Each error source of `assess`, in mils: the linear theory (the report's equations), the fuller "
             "model (exact angles, drag, damping, gravity, burnout, variable mass), the fuller model with all "
             "the report's assumptions restored, and the effect of restoring each one alone "
             "(fuller − restored, mils and % of the fuller value).", "",
             "| source | linear | fuller | Δ % | restored | " + " | ".join(keys) + " |",
             "|---|---|---|---|---|" + "---|" * len(keys)]
    for sid, s in doc["sources"].items():
        cells = []
        for k in keys:
            e = s["effects"].get(k)
            if e is None:
                cells.append("—")
            elif e["mils"] is None:
                cells.append("not modelled (no data)" if e.get("reason", "").startswith("no data") else "not modelled")
            else:
                cells.append(f"{e['mils']:+.3g} ({cell(e['percent'], '+.1f')} %)")
        lines.append(f"| `{sid}` | {cell(s['linear_mils'])} | {cell(s['fuller_mils'])} | "
                     f"{cell(s['fuller_minus_linear_percent'], '+.1f')} | {cell(s['restored_mils'])} | "
                     + " | ".join(cells) + " |")
    lines += ["", "Assumptions: " + "; ".join(f"`{k}` {v}" for k, v in doc["assumptions"].items()), ""]
    if doc.get("not_modelled"):
        lines += ["Not modelled for this rocket (restoring them would change nothing, so their effect is not "
                  "known, not zero): " + "; ".join(f"`{k}`: not modelled ({v})"
                                                   for k, v in doc["not_modelled"].items()) + ".", ""]
    lines += [
              f"**Verdict:** {doc['verdict']}.", "",
              f"Largest angle of attack reached (fuller model, any source): "
              f"{doc['largest_angle_of_attack_rad']:.3g} rad: {doc['angle_of_attack_basis']}."]
    skipped = {k: s["note"] for k, s in doc["sources"].items() if s.get("note")}
    if skipped:
        lines += ["", "Not flown: " + "; ".join(f"`{k}`: {v}" for k, v in skipped.items()) + "."]
    if doc["notes"]:
        lines += ["", "## Notes on the rocket file", ""] + [f"- {n}" for n in doc["notes"]]
    return "\n".join(lines) + "\n"


run = rocket_command(validate_document, render_markdown)
"""``rocket-sym validate ROCKET.toml [--format markdown|json]``: ``run(args)`` prints and returns 0."""
