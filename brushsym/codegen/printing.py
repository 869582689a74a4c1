"""Printing rules shared by the NumPy and C printers.

* small integer powers are expanded into products (``x**2 -> x*x``,
  ``x**-2 -> 1/(x*x)``), square roots printed as ``sqrt``;
* the square root of a sum of squares, ``sqrt(A**2 + B**2)``, is rewritten
  (:func:`rewrite_hypot`, applied by :func:`brushsym.codegen.ir.lower` before
  the common subexpressions are extracted) as :class:`Hypot` and printed as
  ``hypot(A, B)`` (C99 ``hypot``, ``numpy.hypot``), which neither overflows
  nor underflows when ``A**2`` does;
* ``Sinc(z)`` is rewritten (:func:`rewrite_sinc`, by :func:`brushsym.codegen.ir.lower`)
  as :class:`SinOver` ``(z, sin(z))``, printed as the call of a helper dividing the
  sine by ``z`` (1 at ``z = 0``), so that the sine is computed once where the
  expressions also use ``sin(z)``;
* floating-point numbers are printed with the shortest representation that
  reads back as the same double (``repr``: at most 17 significant digits, so
  no digit of the double is lost);
* relationals and logical connectives are printed infix, parenthesized;
* the special functions of :mod:`brushsym.symbolic.special` are printed as calls of
  the helpers of :mod:`brushsym.codegen.helpers`; their values are real,
  except those of :class:`~brushsym.symbolic.special.Ediv`, which are complex
  (:func:`is_complex`): complex values may only be added, multiplied, raised
  to integer powers and taken ``re``, ``im``, ``Abs`` or ``conjugate`` of
  (:func:`complex_misuse`), and outputs and conditions must be real.

:func:`wrap` is the text wrapper of both printers' comments and docstrings.
"""

from __future__ import annotations

import textwrap

import sympy as sp
from sympy import Mul, Pow, S
from sympy.core.mul import _keep_coeff
from sympy.printing.precedence import PRECEDENCE, precedence

from brushsym.symbolic import special

from . import dag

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


def wrap(text, first="", rest=None, width=92) -> list:
    """``text`` filled to ``width`` columns, as a list of lines: the first line
    starts with ``first``, the others with ``rest`` (default: ``first``); words
    (and hyphenated words) are never broken."""
    return textwrap.fill(text, width=width, initial_indent=first,
                         subsequent_indent=first if rest is None else rest,
                         break_long_words=False, break_on_hyphens=False).split("\n")


# ---------------------------------------------------------------------------
# sqrt(A**2 + B**2) -> hypot(A, B)
# ---------------------------------------------------------------------------
class Hypot(sp.Function):
    """``Hypot(a, b) = sqrt(a**2 + b**2)`` for real ``a``, ``b``, computed without
    overflow or underflow of the squares (C99 ``hypot``, ``numpy.hypot``)."""

    nargs = 2

    def as_sqrt(self):
        a, b = self.args
        return sp.sqrt(a ** 2 + b ** 2)

    def _eval_evalf(self, prec):
        return self.as_sqrt()._eval_evalf(prec)

    def _eval_rewrite_as_sqrt(self, a, b, **kwargs):
        return sp.sqrt(a ** 2 + b ** 2)

    def _sympystr(self, printer):
        # texts of conditions and callback applications read as the spec writes them
        return printer._print(self.as_sqrt())


class SinOver(sp.Function):
    """``SinOver(z, s) = s/z``, 1 at ``z = 0``, where ``s = sin(z)``: ``Sinc(z)`` as
    lowered (:func:`rewrite_sinc`), so that :func:`sympy.cse` shares the sine with the
    ``sin(z)`` the expressions often use as well (one ``sin``/``cos`` pair per angle)."""

    nargs = 2
    is_real = True

    def as_sinc(self):
        return special.Sinc(self.args[0])

    def _eval_evalf(self, prec):
        return self.as_sinc()._eval_evalf(prec)

    def _sympystr(self, printer):
        return printer._print(self.as_sinc())


def rewrite_sinc(expr):
    """``expr`` with every ``Sinc(z)`` replaced by ``SinOver(z, sin(z))``."""
    if not isinstance(expr, sp.Basic) or not dag.has(expr, special.Sinc):
        return expr
    return dag.transform(expr, lambda e: SinOver(e.args[0], sp.sin(e.args[0]))
                         if isinstance(e, special.Sinc) else e)


def square_root(term):
    """An expression ``r`` with ``r**2 == term`` for real values of the symbols,
    when ``term`` is visibly a square (a nonnegative number times even powers),
    else None.  The sign of ``r`` is arbitrary (``hypot`` ignores it)."""
    if term.is_Number:
        return sp.sqrt(term) if term.is_nonnegative else None
    if isinstance(term, sp.Pow) and term.exp.is_Integer and int(term.exp) % 2 == 0:
        return term.base ** (int(term.exp) // 2)
    if isinstance(term, sp.Mul):
        roots = [square_root(f) for f in term.args]
        return None if any(r is None for r in roots) else sp.Mul(*roots)
    return None


def rewrite_hypot(expr):
    """``expr`` with every ``(A1**2 + ... + Am**2)**(n/2)`` (m >= 2, n odd; each
    term a square as seen by :func:`square_root`, e.g. ``k**2*ux**2``) replaced
    by ``Hypot(...Hypot(A1, A2)..., Am)**n``.  Valid for real values (the
    generated code only sees doubles); the printers print ``Hypot`` as ``hypot``.
    Each distinct subexpression is rewritten once (:func:`brushsym.codegen.dag.transform`).
    """
    if not isinstance(expr, sp.Basic) or not expr.args:
        return expr
    return dag.transform(expr, _hypot_rule)


def _hypot_rule(expr):
    if (isinstance(expr, sp.Pow) and isinstance(expr.base, sp.Add) and expr.exp.is_Rational
            and expr.exp.q == 2):
        roots = [square_root(t) for t in expr.base.args]
        if all(r is not None for r in roots):
            h = roots[0]
            for r in roots[1:]:
                h = Hypot(h, r)
            return h ** (2 * expr.exp)
    return expr


# ---------------------------------------------------------------------------
# complex values
# ---------------------------------------------------------------------------
#: expression types whose value is complex in the generated code
COMPLEX_VALUED = (special.Ediv,)
#: the operations the generated code applies to complex operands (and Pow with an
#: integer exponent)
COMPLEX_OPERATIONS = (sp.Add, sp.Mul, sp.re, sp.im, sp.Abs, sp.conjugate)


def is_complex(expr, complex_symbols=frozenset(), _memo=None) -> bool:
    """Whether ``expr`` has a complex value in the generated code: it applies
    :data:`COMPLEX_VALUED` functions or ``I`` outside ``re``, ``im``, ``Abs``,
    or uses one of ``complex_symbols`` (complex temporaries).  The symbols of the
    kernel (its arguments, callback results) are real.  ``_memo`` (a dict) shares the
    answers for subexpressions between calls on the same ``complex_symbols``."""
    memo = {} if _memo is None else _memo

    def go(node):
        try:
            return memo[node]
        except KeyError:
            pass
        if isinstance(node, sp.Symbol):
            out = node in complex_symbols
        elif node is sp.I or isinstance(node, COMPLEX_VALUED):
            out = True
        elif isinstance(node, (sp.re, sp.im, sp.Abs, sp.logic.boolalg.Boolean)) or not node.args:
            out = False
        else:
            out = any(go(a) for a in node.args)
        memo[node] = out
        return out

    return go(expr)


def complex_misuse(expr):
    """A subexpression of ``expr`` (the first found, parents before their arguments) that applies to a complex value an
    operation the generated code does not support (see :data:`COMPLEX_OPERATIONS`;
    the special functions take real arguments), or None."""
    if not dag.has(expr, sp.I, *COMPLEX_VALUED):
        return None
    memo = {}
    for node in dag.nodes(expr):
        if not node.args or not any(is_complex(a, _memo=memo) for a in node.args):
            continue
        if isinstance(node, COMPLEX_OPERATIONS):
            continue
        if isinstance(node, sp.Pow) and node.exp.is_Integer:
            continue
        return node
    return None


class PrinterMixin:
    """Overrides for :class:`sympy.printing.codeprinter.CodePrinter` subclasses."""

    _one = "1"  # the literal one in 1/x
    _sqrt = "sqrt"
    _hypot = "hypot"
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

    def _print_Hypot(self, expr):
        a, b = expr.args
        return f"{self._hypot}({self._print(a)}, {self._print(b)})"

    #: special function class -> name of its helper in the generated code
    _helper_names = {}

    def _print_helper_call(self, expr):
        args = ", ".join(self._print(a) for a in expr.args)
        return f"{self._helper_names[type(expr)]}({args})"

    _print_Sinc = _print_Atan2c = _print_Ediv = _print_EllipseDepth = _print_helper_call
    _print_SinOver = _print_helper_call

    def _nested(self, name, args):
        """``name(a0, name(a1, ...))``: a binary function applied to several arguments."""
        text = self._print(args[-1])
        for a in reversed(args[:-1]):
            text = f"{name}({self._print(a)}, {text})"
        return text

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
