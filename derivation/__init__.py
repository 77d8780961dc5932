"""The report as printed, and the check of each printed form against what rocket_sym derives.

``derivation`` holds the equations of NOL BRR 103 exactly as the transcription prints them (misprints
and OCR slips included), one module per section of the report, and compares each with the equation
:mod:`rocket_sym.symbolic` derives.  ``rocket-sym derive`` shows the result (:mod:`derivation.command`).

Modules
-------
printed          :class:`~derivation.printed.PrintedEquation`, the record of one printed equation, and
                 :class:`~derivation.printed.Section`, the record of one section.
printed_symbols  symbols that only the printed text uses (C_N, C_M, the OCR's T_e and e), with the
                 dimension they would need, and the printed functions τ(t), x′(t).
empirical        (28)-(30) as printed, checked numerically by :mod:`rocket_sym.report.fits`.
sections         the registry :data:`~derivation.sections.SECTIONS` of section modules, in order.
check            the comparison; disagreements become :class:`~derivation.check.Erratum` records.
report, render   the report as data (the JSON contract) and as Markdown / LaTeX.
command          ``run(args)`` of ``rocket-sym derive`` and ``render(fmt)`` for ``reproduce``.

The section module interface
----------------------------
A section module (``derivation/forces.py``, ``derivation/transformations.py``, ...) provides ``SECTION``, a
:class:`~derivation.printed.Section` record holding:

1. ``title: str`` -- the report's section heading, used as the heading of the derivation report.
2. ``printed() -> tuple[PrintedEquation, ...]`` -- the section's equations in the report's order.  Each
   has the report's number as ``id`` ("7") or a descriptive id for an unnumbered result, the printed
   LaTeX copied verbatim from the transcription, and ``members``: the SymPy transcription of the printed
   form as a chain ``m0 = m1 = ...`` built from the declared symbols of
   :mod:`rocket_sym.symbolic.quantities` (and :mod:`derivation.printed_symbols` for printed-only ones).
   Never correct a misprint here: the check must find it.
3. optionally ``derived() -> dict[str, Derived]`` -- the derived counterparts, when they are not in
   :func:`rocket_sym.symbolic.model.derive_all` (the default, ``None``).  Each printed equation is
   compared with the derived one of the same id (or ``PrintedEquation.derived_id``), solved for its
   ``solve_for``; a printed equation without a derived counterpart is an error, not a silent pass.
4. optionally ``numerical_check(printed) -> (tuple[Discrepancy, ...], str)`` -- for equations that are
   fitted to computed values, not derived (the empirical formulas (28)-(30), ``derivation/empirical.py``):
   the symbolic comparison is replaced by this check, which returns the discrepancies it found (kinds
   ``label``, ``accuracy``) and a remark for the note; ``derived()`` then gives the computed counterpart
   shown beside the printed form (the refit), and the dimension check still applies
   (:func:`derivation.check.check_numerical`).

To add a section, write the module and append its ``SECTION`` to :data:`derivation.sections.SECTIONS`; the check, the
three output formats and ``reproduce`` pick it up with no other change.  A symbol the printed text uses
that is not declared in :mod:`rocket_sym.symbolic.quantities` goes into
:mod:`derivation.printed_symbols` with its dimension and its kind (``notation`` or ``transcription``).

Examples
--------
>>> from derivation.sections import SECTIONS
>>> [s.name for s in SECTIONS][:2]
['derivation.forces', 'derivation.equations_of_motion']
"""
