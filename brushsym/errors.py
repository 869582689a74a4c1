"""Errors raised on bad input.

Every error names the condition that was violated and, where the paper states
it, the equation it comes from, e.g.::

    InputError: condition a > 0 (semilength of the patch) violated, Eq. (55): a = -1.0
    InputError: condition q_z strictly concave on [0, xi_T] violated, Assumption 4.2, Eq. (47): ...
"""


class InputError(ValueError):
    """Raised when an input violates a condition of the model or of the paper.

    Attributes
    ----------
    condition:
        The violated condition, in words and symbols.
    equation:
        The equation number of the paper the condition comes from, or ``None``.
    assumption:
        The numbered assumption of the paper the condition belongs to (e.g.
        ``"4.2"``), or ``None``.
    """

    def __init__(self, condition, equation=None, detail="", assumption=None):
        self.condition = condition
        self.equation = equation
        self.assumption = assumption
        where = f", Assumption {assumption}" if assumption else ""
        where += f", Eq. ({equation})" if equation else ""
        msg = f"condition {condition} violated{where}"
        if detail:
            msg += f": {detail}"
        super().__init__(msg)


def require(ok, condition, equation=None, detail="", assumption=None):
    """Raise :class:`InputError` unless ``ok`` is true."""
    if not ok:
        raise InputError(condition, equation, detail, assumption)
