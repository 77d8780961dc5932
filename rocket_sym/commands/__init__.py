"""The command line's commands, one module each: arguments, the call into the library, the rendering.

:data:`rocket_sym.cli.COMMANDS` maps each sub-command to its module here (``derive`` to
``derivation.command``); a module is imported only when its command runs.  The report's cases themselves
(tables, figures, examples, fits) are in :mod:`rocket_sym.report`.
"""
