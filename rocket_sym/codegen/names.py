"""Names of generated functions, shared by every backend (NumPy, C).

Examples
--------
>>> function_name("43"), function_name("roll_reduction")
('eq43', 'roll_reduction')
"""

__all__ = ["function_name"]


def function_name(eq_id: str) -> str:
    """Name of the generated function of a derived formula: ``"31"`` -> ``"eq31"``, other ids unchanged.

    Parameters
    ----------
    eq_id : str
        The report's equation number or a descriptive id.

    Returns
    -------
    str
        A valid identifier in Python and C.
    """
    return f"eq{eq_id}" if eq_id[0].isdigit() else eq_id
