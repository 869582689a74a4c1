"""Printing rules shared by the NumPy and C printers.

* small integer powers are expanded into products (``x**2 -> x*x``,
  ``x**-2 -> 1/(x*x)``), square roots printed as ``sqrt``;
* floating-point numbers are printed with the shortest representation that
  reads back as the same double (``repr``: at most 17 significant digits, so
  no digit of the double is lost);
* relationals and logical connectives are printed infix, parenthesized.
"""

from __future__ import annotations

import sympy as sp
from sympy import Mul, Pow, S
from sympy.core.mul import _keep_coeff
from sympy.printing.precedence import PRECEDENCE, precedence

#: largest |n| for which x**n is printed as a product
MAX_EXPANDED_POWER = 4


def float_literal(value) -> str:
    """Full double precision: the shortest string reading back as the same double."""
    r = repr(float(value))
    if r in ("inf", "-inf", "nan"):
        raise ValueError(f"non-finite literal {value}")
    return r


def expanded_power(expr):
    """``(base, n)`` when ``expr`` is ``base**n`` with 2 <= |n| <= MAX, else None."""
    if isinstance(expr, sp.Pow) and expr.exp.is_Integer and 2 <= abs(int(expr.exp)) <= MAX_EXPANDED_POWER:
        return expr.base, int(expr.exp)
    return None


class PrinterMixin:
    """Overrides for :class:`sympy.printing.codeprinter.CodePrinter` subclasses."""

    _one = "1"  # the literal one in 1/x
    _sqrt = "sqrt"
    _pow_fallback = None  # callable(base_str, exp_str) -> str

    def _precedence(self, item):
        if isinstance(item, sp.Pow):
            ep = expanded_power(item)
            if ep is not None or item.exp == -1:
                return PRECEDENCE["Mul"]
            if item.exp in (sp.S.Half, -sp.S.Half):
                return PRECEDENCE["Mul"] if item.exp < 0 else PRECEDENCE["Atom"]
        return precedence(item)

    def parenthesize(self, item, level, strict=False):
        prec = self._precedence(item)
        if (prec < level) or ((not strict) and prec <= level):
            return "(%s)" % self._print(item)
        return self._print(item)

    def _mul_operand(self, item):
        # an expanded power needs no parentheses among the factors of a product
        if expanded_power(item) is not None and item.exp > 0:
            return self._print(item)
        return self.parenthesize(item, PRECEDENCE["Mul"], strict=False)

    def _print_Mul(self, expr):
        # as CodePrinter._print_Mul, with the operands' precedence taken at the
        # level of a product (not of the sum a negative product is printed at),
        # which expanded powers ("a*a") need
        c, e = expr.as_coeff_Mul()
        sign = ""
        if c < 0:
            expr = _keep_coeff(-c, e)
            sign = "-"
        args = expr.as_ordered_factors() if self.order not in ("old", "none") else Mul.make_args(expr)
        num, den = [], []
        for item in args:
            if (item.is_commutative and item.is_Pow and item.exp.is_Rational
                    and item.exp.is_negative):
                den.append(Pow(item.base, -item.exp, evaluate=False) if item.exp != -1 else item.base)
            else:
                num.append(item)
        num = num or [S.One]
        if len(num) == 1 and sign == "-":
            nstr = [self.parenthesize(num[0], 0.5 * (PRECEDENCE["Pow"] + PRECEDENCE["Mul"]))]
        else:
            nstr = [self._mul_operand(x) for x in num]
        out = sign + "*".join(nstr)
        if len(den) == 1:
            out += "/" + self.parenthesize(den[0], PRECEDENCE["Mul"], strict=False)
        elif den:
            out += "/(" + "*".join(self._mul_operand(x) for x in den) + ")"
        return out

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.base, expr.exp
        ep = expanded_power(expr)
        if ep is not None:
            b, n = ep
            bs = self.parenthesize(b, PRECEDENCE["Mul"], strict=True)
            prod = "*".join([bs] * abs(n))
            return prod if n > 0 else f"{self._one}/({prod})"
        if exp == -1:
            return f"{self._one}/{self.parenthesize(base, PRECEDENCE['Mul'], strict=False)}"
        if exp == sp.S.Half:
            return f"{self._sqrt}({self._print(base)})"
        if exp == -sp.S.Half:
            return f"{self._one}/{self._sqrt}({self._print(base)})"
        return self._pow_fallback(expr)

    def _print_Float(self, expr):
        return float_literal(expr)

    # infix relationals and connectives, each operand parenthesized
    def _print_Relational(self, expr):
        op = {"==": "==", "!=": "!=", "<": "<", "<=": "<=", ">": ">", ">=": ">="}[expr.rel_op]
        return f"{self._print(expr.lhs)} {op} {self._print(expr.rhs)}"

    def _bool_operand(self, arg):
        s = self._print(arg)
        if isinstance(arg, (sp.core.relational.Relational, sp.And, sp.Or)):
            return f"({s})"
        return s

    _and, _or, _not = "&", "|", "~"

    def _print_And(self, expr):
        return f" {self._and} ".join(self._bool_operand(a) for a in expr.args)

    def _print_Or(self, expr):
        return f" {self._or} ".join(self._bool_operand(a) for a in expr.args)

    def _print_Not(self, expr):
        return f"{self._not}{self._bool_operand(expr.args[0])}"

    def _print_BooleanTrue(self, expr):
        return self._true

    def _print_BooleanFalse(self, expr):
        return self._false

    _true, _false = "True", "False"

    def _print_Piecewise(self, expr):
        raise NotImplementedError("Piecewise must be lowered to branches before printing")
