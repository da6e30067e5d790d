#!/usr/bin/python3
"""Verdict fuzzer for `hamilton compare` (issue 22, item 2).

Generates (exercise, answer) pairs for every family and judges each answer with a second
route that shares no code with the grader: the key's component texts are parsed and
evaluated here with mpmath at 90 digits, every answer is built here as a small syntax tree
that is both rendered (in one of many notations) and evaluated (with forward-mode
derivatives with respect to each decimal literal), and the decimal rule of the third edition
is re-derived from the literal texts:

  a decimal literal is a number token with a point or an exponent of ten; its half unit is
  h = 1/2 * 10^-(digits after the point) * 10^exponent; literals with identical text are one
  group; for component k the slope s_Gk is d c_k / d G; groups of slope exactly 0 are
  ignored; with no group left the component is judged exactly, else it is right iff
  |c_k - e_k| <= min_G |s_Gk| h_G (a polar argument modulo 2 pi).

Only mpmath and the Python standard library are used; `hamilton` is called for keys
(`generate`) and verdicts (`compare`, and `check` for a sample), never for judging.

  bench/verdict_fuzz.py --pairs N --seed S [--out DIR] [--jobs J] [--check K]
  bench/verdict_fuzz.py --regressions tests/verdict/regressions.jsonl
  bench/verdict_fuzz.py --aggregate CAMPAIGN_DIR

Exit status: 0 when no failure (false accept, or false reject of an exactly equal answer
without decimals) was found, 1 when one was, 2 for a usage or environment error.
Deterministic per seed (and per binary: the keys come from `hamilton generate --seed`).
See docs/VERDICT-FUZZ.md.
"""

import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

try:
    import mpmath
    from mpmath import mp, mpf
except ImportError:  # the suite must fail, never skip
    sys.stderr.write("verdict_fuzz: python3-mpmath is not installed (scripts/setup.sh installs it)\n")
    sys.exit(2)

mp.dps = 90
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BLOCK = 2000          # pairs per compare batch; block b of seed S is drawn from Random("S:b")
EXACT_EPS = mpf(10) ** -50
TIE_EPS = mpf(10) ** -75
NONLINEAR_BAND = mpf("1e-3")
NUMERIC_BAND = mpf("1e-12")

# ----------------------------------------------------------------------------------------
# Syntax trees (tuples): ('n', Fraction) exact rational; ('d', text) decimal literal;
# ('pi',); ('+', a, b); ('-', a, b); ('*', a, b); ('/', a, b); ('neg', a);
# ('^', a, Fraction) rational exponent; ('f', name, a) with name in sqrt cos sin atan acos
# asin; ('deg', Fraction) an angle in degrees.
# ----------------------------------------------------------------------------------------


def N(x):
    return ('n', Fraction(x))


def add(a, b):
    return ('+', a, b)


def sub(a, b):
    return ('-', a, b)


def mul(a, b):
    return ('*', a, b)


def div(a, b):
    return ('/', a, b)


def neg(a):
    return ('neg', a)


# ---------------------------------------------------------------- the key's text grammar

class KeyParseError(Exception):
    pass


def tokenize(s):
    out, i = [], 0
    while i < len(s):
        c = s[i]
        if c.isspace():
            i += 1
        elif c.isdigit():
            j = i
            while j < len(s) and s[j].isdigit():
                j += 1
            out.append(('num', s[i:j]))
            i = j
        elif c.isalpha():
            j = i
            while j < len(s) and s[j].isalpha():
                j += 1
            out.append(('name', s[i:j]))
            i = j
        elif c in '+-*/^()':
            out.append((c, c))
            i += 1
        else:
            raise KeyParseError("unexpected %r in %r" % (c, s))
    return out


class KeyParser:
    FUNCS = ('sqrt', 'cos', 'sin', 'atan', 'acos', 'asin', 'tan')

    def __init__(self, s):
        self.t = tokenize(s)
        self.i = 0
        self.s = s

    def peek(self):
        return self.t[self.i][0] if self.i < len(self.t) else None

    def take(self, k=None):
        if self.i >= len(self.t) or (k and self.t[self.i][0] != k):
            raise KeyParseError("expected %s in %r" % (k, self.s))
        self.i += 1
        return self.t[self.i - 1]

    def parse(self):
        e = self.expr()
        if self.i != len(self.t):
            raise KeyParseError("trailing input in %r" % self.s)
        return e

    def expr(self):
        a = self.term()
        while self.peek() in ('+', '-'):
            op = self.take()[0]
            a = (op, a, self.term())
        return a

    def term(self):
        a = self.unary()
        while self.peek() in ('*', '/'):
            op = self.take()[0]
            a = (op, a, self.unary())
        return a

    def unary(self):
        if self.peek() == '-':
            self.take()
            return neg(self.unary())
        return self.power()

    def power(self):
        a = self.atom()
        if self.peek() == '^':
            self.take()
            ex = self.unary()
            q = rational_of(ex)
            if q is None:
                raise KeyParseError("non-rational exponent in %r" % self.s)
            return ('^', a, q)
        return a

    def atom(self):
        k = self.peek()
        if k == 'num':
            return N(int(self.take()[1]))
        if k == '(':
            self.take()
            e = self.expr()
            self.take(')')
            return e
        if k == 'name':
            nm = self.take()[1]
            if nm == 'pi':
                return ('pi',)
            if nm in self.FUNCS:
                self.take('(')
                e = self.expr()
                self.take(')')
                return ('f', nm, e)
            raise KeyParseError("unknown name %r in %r" % (nm, self.s))
        raise KeyParseError("unexpected token in %r" % self.s)


def rational_of(node):
    """The exact rational a tree of numbers stands for, or None."""
    t = node[0]
    if t == 'n':
        return node[1]
    if t == 'neg':
        r = rational_of(node[1])
        return None if r is None else -r
    if t in '+-*/':
        a, b = rational_of(node[1]), rational_of(node[2])
        if a is None or b is None:
            return None
        if t == '+':
            return a + b
        if t == '-':
            return a - b
        if t == '*':
            return a * b
        return None if b == 0 else a / b
    return None


def pi_multiple(node):
    """q if the tree is q*pi written with numbers and one pi, else None."""
    t = node[0]
    if t == 'pi':
        return Fraction(1)
    if t == 'deg':
        return node[1] / 180
    if t == 'neg':
        r = pi_multiple(node[1])
        return None if r is None else -r
    if t == '*':
        a, b = rational_of(node[1]), pi_multiple(node[2])
        if a is not None and b is not None:
            return a * b
        a, b = pi_multiple(node[1]), rational_of(node[2])
        if a is not None and b is not None:
            return a * b
    if t == '/':
        a, b = pi_multiple(node[1]), rational_of(node[2])
        if a is not None and b:
            return a / b
    return None


def pi_tree(q):
    """q*pi as the key would write it."""
    q = Fraction(q)
    if q == 0:
        return N(0)
    s = -1 if q < 0 else 1
    q = abs(q)
    t = ('pi',) if q.numerator == 1 else mul(N(q.numerator), ('pi',))
    if q.denominator != 1:
        t = div(t, N(q.denominator))
    return neg(t) if s < 0 else t


# ---------------------------------------------------------------- decimals

def dec_parts(text):
    """(value as Fraction, half unit as Fraction, significant figures) of a literal."""
    m, e = text, 0
    for c in 'eE':
        if c in m:
            m, es = m.split(c)
            e = int(es)
    if '.' in m:
        ip, fp = m.split('.')
    else:
        ip, fp = m, ''
    digits = (ip + fp)
    value = Fraction(int(digits or '0'), 10 ** len(fp)) * Fraction(10) ** e
    half = Fraction(1, 2) / Fraction(10) ** len(fp) * Fraction(10) ** e
    sig = len(digits.lstrip('0'))
    return value, half, sig


_dec_cache = {}


def dec_info(text):
    key = (text, mp.prec)
    r = _dec_cache.get(key)
    if r is None:
        v, h, s = dec_parts(text)
        r = (mpf(v.numerator) / v.denominator, mpf(h.numerator) / h.denominator, s, h)
        if len(_dec_cache) > 200000:
            _dec_cache.clear()
        _dec_cache[key] = r
    return r


def fmt_decimal(value, digits_after, style):
    """A literal text for the rational `value` rounded to `digits_after` places (which may
    be negative: rounding to tens, hundreds…), in one of several styles. Returns text or
    None. The sign is not part of the literal (the caller writes it)."""
    v = abs(Fraction(value))
    q = round(v * Fraction(10) ** digits_after)  # an integer count of units
    if style == 'sci' or digits_after < 0:
        # mantissa digits: the units count as an integer, exponent -digits_after
        s = str(q)
        if len(s) > 28:
            return None
        # choose where to put the point
        shift = random_shift_holder[0].randint(0, max(0, len(s) - 1)) if len(s) > 1 else 0
        mant = s if shift == 0 else s[:len(s) - shift] + '.' + s[len(s) - shift:]
        ex = -digits_after + shift
        if abs(ex) > 400:
            return None
        r = random_shift_holder[0]
        return mant + r.choice(['e', 'E']) + ('+' if ex >= 0 and r.random() < 0.2 else '') + str(ex)
    if digits_after == 0:
        return None  # an integer is no decimal; the caller adds a point or an exponent
    s = str(q).rjust(digits_after + 1, '0')
    ip, fp = s[:-digits_after], s[-digits_after:]
    if len(ip + fp) > 30:
        return None
    if ip == '0' and style == 'dot':
        return '.' + fp
    return ip + '.' + fp


random_shift_holder = [random.Random(0)]

# ---------------------------------------------------------------- evaluation with slopes


class Val:
    __slots__ = ('v', 'g', 'nl')

    def __init__(self, v, g, nl):
        self.v, self.g, self.nl = v, g, nl


def _scale(g, c):
    return {k: d * c for k, d in g.items()}


def _comb(ga, ca, gb, cb):
    out = {k: d * ca for k, d in ga.items()}
    for k, d in gb.items():
        out[k] = out[k] + d * cb if k in out else d * cb
    return out


def ev(node):
    t = node[0]
    if t == 'n':
        q = node[1]
        return Val(mpf(q.numerator) / q.denominator, {}, False)
    if t == 'd':
        return Val(dec_info(node[1])[0], {node[1]: mpf(1)}, False)
    if t == 'pi':
        return Val(+mp.pi, {}, False)
    if t == 'dd':
        d = mp.pi / 180
        return Val(dec_info(node[1])[0] * d, {node[1]: d}, False)
    if t == 'deg':
        q = node[1]
        return Val(mp.pi * q.numerator / (180 * q.denominator), {}, False)
    if t == 'neg':
        a = ev(node[1])
        return Val(-a.v, _scale(a.g, -1), a.nl)
    if t == '+' or t == '-':
        a, b = ev(node[1]), ev(node[2])
        s = 1 if t == '+' else -1
        return Val(a.v + s * b.v, _comb(a.g, 1, b.g, s), a.nl or b.nl)
    if t == '*':
        a, b = ev(node[1]), ev(node[2])
        return Val(a.v * b.v, _comb(a.g, b.v, b.g, a.v),
                   a.nl or b.nl or (bool(a.g) and bool(b.g)))
    if t == '/':
        a, b = ev(node[1]), ev(node[2])
        if b.v == 0:
            raise ZeroDivisionError
        return Val(a.v / b.v, _comb(a.g, 1 / b.v, b.g, -a.v / (b.v * b.v)),
                   a.nl or b.nl or bool(b.g))
    if t == '^':
        a = ev(node[1])
        q = node[2]
        e = mpf(q.numerator) / q.denominator
        if q.denominator == 1:
            v = a.v ** q.numerator
            dv = q.numerator * a.v ** (q.numerator - 1) if a.g else 0
        else:
            v = a.v ** e
            dv = e * a.v ** (e - 1) if a.g else 0
        return Val(v, _scale(a.g, dv), a.nl or (bool(a.g) and q != 1))
    if t == 'f':
        nm = node[1]
        a = ev(node[2])
        if nm == 'sqrt':
            v = mp.sqrt(a.v)
            d = 1 / (2 * v) if a.g else 0
        elif nm == 'cos':
            v = mp.cos(a.v)
            d = -mp.sin(a.v) if a.g else 0
        elif nm == 'sin':
            v = mp.sin(a.v)
            d = mp.cos(a.v) if a.g else 0
        elif nm == 'tan':
            v = mp.tan(a.v)
            d = 1 / mp.cos(a.v) ** 2 if a.g else 0
        elif nm == 'atan':
            v = mp.atan(a.v)
            d = 1 / (1 + a.v * a.v) if a.g else 0
        elif nm == 'acos':
            v = mp.acos(a.v)
            d = -1 / mp.sqrt(1 - a.v * a.v) if a.g else 0
        elif nm == 'asin':
            v = mp.asin(a.v)
            d = 1 / mp.sqrt(1 - a.v * a.v) if a.g else 0
        else:
            raise ValueError(nm)
        return Val(v, _scale(a.g, d), a.nl or bool(a.g))
    raise ValueError(t)


def exact_rational(node):
    return rational_of(node) is not None


def tree_size(node):
    if node[0] in ('n', 'd', 'dd', 'pi', 'deg'):
        return 1
    return 1 + sum(tree_size(c) for c in node[1:] if isinstance(c, tuple))


def has_decimal(node):
    t = node[0]
    if t in ('d', 'dd'):
        return True
    if t in ('n', 'pi', 'deg'):
        return False
    if t in ('neg',):
        return has_decimal(node[1])
    if t == '^':
        return has_decimal(node[1])
    if t == 'f':
        return has_decimal(node[2])
    return has_decimal(node[1]) or has_decimal(node[2])


# ---------------------------------------------------------------- rendering

UMINUS = '\u2212'
SUM, PROD, UNARY, POW, ATOM = 1, 2, 3, 4, 5


class Style:
    """One notation, drawn per answer: how products, roots, fractions, pi, minus and angles
    are written."""

    def __init__(self, rng, latex=None):
        self.latex = rng.random() < 0.15 if latex is None else latex
        self.minus = UMINUS if rng.random() < 0.15 else '-'
        self.times = rng.choice(['*', '*', '*', ' * ', '\u00b7', '\u00d7']) if not self.latex \
            else rng.choice(['\\cdot ', '\\times ', '*'])
        self.implicit = rng.random() < 0.5
        self.sqrt = rng.choice(['sqrt', 'sqrt', 'root', 'pow', 'sqrtsp']) if not self.latex else 'latex'
        self.pi = rng.choice(['pi', 'pi', '\u03c0']) if not self.latex else '\\pi '
        self.frac = self.latex and rng.random() < 0.8
        self.deg = rng.random() < 0.3
        self.degmark = rng.choice(['\u00b0', 'deg', '\u00b0']) if not self.latex else '^\\circ'
        self.trigpow = rng.choice(['post', 'pre', 'sup'])
        self.spaces = rng.random() < 0.3
        self.rng = rng


def _paren(text, st):
    if st.latex and st.rng.random() < 0.5:
        return '\\left(' + text + '\\right)'
    return '(' + text + ')'


def render(node, st):
    return _r(node, st)[0]


def _wrap(r, need, st):
    text, p = r
    return _paren(text, st) if p < need else text


def _num_text(q, st):
    """text and precedence of a rational (sign included)."""
    s = ''
    if q < 0:
        s, q = st.minus, -q
    if q.denominator == 1:
        t, p = str(q.numerator), ATOM
    elif st.frac:
        t, p = '\\frac{%d}{%d}' % (q.numerator, q.denominator), ATOM
    else:
        t, p = '%d/%d' % (q.numerator, q.denominator), PROD
    if s:
        return s + t, UNARY
    return t, p


def _r(node, st):
    t = node[0]
    if t == 'n':
        return _num_text(node[1], st)
    if t == 'd':
        return node[1], ATOM
    if t == 'dd':
        return node[1] + st.degmark, ATOM
    if t == 'pi':
        return st.pi, ATOM
    if t == 'deg':
        q = node[1]
        if q.denominator != 1:
            return _r(pi_tree(q / 180), st)
        s = ''
        if q < 0:
            s, q = st.minus, -q
        return s + str(q.numerator) + st.degmark, (UNARY if s else ATOM)
    if t == 'neg':
        a = _r(node[1], st)
        return st.minus + _wrap(a, POW if a[1] != UNARY else ATOM, st), UNARY
    if t in '+-':
        a = _r(node[1], st)
        b = _r(node[2], st)
        op = ' + ' if st.spaces else '+'
        if t == '-':
            op = (' %s ' if st.spaces else '%s') % st.minus
            bt = _wrap(b, PROD, st)
        else:
            bt = _wrap(b, PROD, st) if b[1] == UNARY else b[0]
        return a[0] + op + bt, SUM
    if t == '*':
        a = _r(node[1], st)
        b = _r(node[2], st)
        at = _wrap(a, PROD, st)
        bt = _wrap(b, POW, st)
        # implicit only after an integer, and before a letter, a root or a bracket
        if st.implicit and node[1][0] == 'n' and node[1][1].denominator == 1 and node[1][1] >= 0 \
                and bt[:1] and (bt[0].isalpha() or bt[0] in '(\u221a\u03c0\\'):
            return at + bt, PROD
        return at + st.times + bt, PROD
    if t == '/':
        if st.frac:
            return '\\frac{%s}{%s}' % (_r(node[1], st)[0], _r(node[2], st)[0]), ATOM
        a = _r(node[1], st)
        b = _r(node[2], st)
        return _wrap(a, PROD, st) + '/' + _wrap(b, POW, st), PROD
    if t == '^':
        a = _r(node[1], st)
        q = node[2]
        if q == Fraction(1, 2):
            return _sqrt_text(node[1], st)
        if st.latex and q.denominator > 1 and q.numerator == 1:
            return '\\sqrt[%d]{%s}' % (q.denominator, a[0]), ATOM
        if node[1][0] == 'f' and node[1][1] in ('cos', 'sin') and q.denominator == 1 and q > 0:
            arg = _r(node[1][2], st)[0]
            fn = ('\\' if st.latex else '') + node[1][1]
            if st.trigpow == 'pre' and not st.latex:
                return '%s^%d(%s)' % (fn, q.numerator, arg), ATOM
            if st.trigpow == 'sup' and q.numerator == 2 and not st.latex:
                return '%s\u00b2(%s)' % (fn, arg), ATOM
        et = str(q.numerator) if q.denominator == 1 and q > 0 else \
            '(%s)' % (str(q.numerator) if q.denominator == 1 else '%d/%d' % (q.numerator, q.denominator))
        if st.latex:
            et = '{%s}' % (str(q) if q.denominator == 1 else '%d/%d' % (q.numerator, q.denominator))
        return _wrap(a, ATOM, st) + '^' + et, POW
    if t == 'f':
        nm = node[1]
        if nm == 'sqrt':
            return _sqrt_text(node[2], st)
        arg = node[2]
        q = pi_multiple(arg)
        if q is not None and st.deg and (q * 180).denominator == 1:
            arg = ('deg', q * 180)
        at = _r(arg, st)[0]
        if st.latex:
            return '\\%s%s' % (nm if nm not in ('acos', 'asin', 'atan') else 'arc' + nm[1:], _paren(at, st)), ATOM
        return '%s(%s)' % (nm, at), ATOM
    raise ValueError(t)


def _sqrt_text(arg, st):
    a = _r(arg, st)
    simple = arg[0] == 'n' and arg[1] >= 0 and arg[1].denominator == 1
    k = st.sqrt
    if k == 'latex':
        return '\\sqrt{%s}' % a[0], ATOM
    if k == 'root' and simple:
        return '\u221a' + a[0], ATOM
    if k == 'sqrtsp' and simple:
        return 'sqrt ' + a[0], ATOM
    if k == 'pow':
        return _wrap(a, ATOM, st) + '^(1/2)', POW
    return 'sqrt(%s)' % a[0], ATOM


# ---------------------------------------------------------------- trig identities


def rewrite_trig(node, rng, p=0.5):
    """cos and sin at rational multiples of pi rewritten by an identity (double angle,
    complement), at random."""
    t = node[0]
    if t == 'f':
        arg = node[2]
        q = pi_multiple(arg)
        if q is not None and node[1] in ('cos', 'sin') and rng.random() < p:
            h = pi_tree(q / 2)
            nm = node[1]
            c = rng.randrange(3)
            if nm == 'cos' and c == 0:
                return sub(mul(N(2), ('^', ('f', 'cos', h), Fraction(2))), N(1))
            if nm == 'cos' and c == 1:
                return sub(N(1), mul(N(2), ('^', ('f', 'sin', h), Fraction(2))))
            if nm == 'cos':
                return ('f', 'sin', pi_tree(Fraction(1, 2) - q))
            if c == 0:
                return mul(mul(N(2), ('f', 'sin', h)), ('f', 'cos', h))
            return ('f', 'cos', pi_tree(Fraction(1, 2) - q))
        return ('f', node[1], rewrite_trig(arg, rng, p))
    if t in '+-*/':
        return (t, rewrite_trig(node[1], rng, p), rewrite_trig(node[2], rng, p))
    if t == 'neg':
        return neg(rewrite_trig(node[1], rng, p))
    if t == '^':
        return ('^', rewrite_trig(node[1], rng, p), node[2])
    return node


def rewrite_sqrt(node, rng):
    """sqrt(n) sometimes as n^(1/2)."""
    t = node[0]
    if t == 'f':
        if node[1] == 'sqrt' and rng.random() < 0.2:
            return ('^', rewrite_sqrt(node[2], rng), Fraction(1, 2))
        return ('f', node[1], rewrite_sqrt(node[2], rng))
    if t in '+-*/':
        return (t, rewrite_sqrt(node[1], rng), rewrite_sqrt(node[2], rng))
    if t == 'neg':
        return neg(rewrite_sqrt(node[1], rng))
    return node


# ---------------------------------------------------------------- keys

SPEC_EXERCISES = """\
  - {id: a1, family: complex.add}
  - {id: a2, family: complex.sub}
  - {id: a3, family: complex.mul}
  - {id: a4, family: complex.div}
  - {id: a5, family: complex.reciprocal}
  - {id: a6, family: complex.conjugate}
  - {id: a7, family: complex.modulus}
  - {id: a8, family: complex.polar}
  - {id: a8b, family: complex.polar, params: {argument: "(-pi,pi]"}}
  - {id: a9, family: complex.rotate}
  - {id: a10, family: complex.power}
  - {id: a11, family: complex.roots}
  - {id: b1, family: quaternion.add}
  - {id: b2, family: quaternion.sub}
  - {id: b3, family: quaternion.product}
  - {id: b4, family: quaternion.combine}
  - {id: b5, family: quaternion.conjugate}
  - {id: b6, family: quaternion.inverse}
  - {id: b7, family: quaternion.modulus}
  - {id: b8, family: quaternion.sandwich}
  - {id: b9, family: quaternion.normalise}
  - {id: r1, family: rotation.quaternion}
  - {id: r2, family: rotation.point}
  - {id: r3, family: rotation.triangle}
  - {id: r4, family: rotation.compose}
  - {id: r5, family: rotation.matrix}
  - {id: r6, family: rotation.axis_angle}
  - {id: r7, family: rotation.slerp}
  - {id: r8, family: rotation.from_matrix}
  - {id: r9, family: rotation.euler}
  - {id: r10, family: rotation.gimbal}
  - {id: o1, family: complex.rotate, params: {angle: "20deg"}}
  - {id: o2, family: complex.rotate, params: {angle: "2pi/7"}}
  - {id: o3, family: rotation.quaternion, params: {angle: "40deg"}}
  - {id: o4, family: rotation.point, params: {angle: "100deg"}}
  - {id: o5, family: rotation.matrix, params: {angle: "2pi/9"}}
  - {id: o6, family: complex.polar, params: {z: "3+6i"}}
  - {id: o7, family: complex.polar, params: {z: "-2+i", argument: "(-pi,pi]"}}
  - {id: o8, family: rotation.euler, params: {yaw: "20deg"}}
  - {id: o9, family: rotation.gimbal, params: {yaw: "50deg", roll: "10deg"}}
  - {id: o10, family: complex.roots, params: {z: "8i", n: "5"}}
  - {id: o11, family: rotation.compose, params: {angle1: "40deg"}}
  - {id: o12, family: rotation.slerp, params: {angle1: "80deg"}}
  - {id: o13, family: complex.power, params: {n: "7"}}
"""


def run_hamilton(binary, args, stdin=None, timeout=600):
    """Runs the binary; waits and retries while it is being relinked (missing or failing to
    start)."""
    last = None
    for attempt in range(12):
        try:
            r = subprocess.run([binary] + args, input=stdin, capture_output=True, text=True,
                               timeout=timeout)
            if r.returncode in (0, 2) or attempt >= 11:
                return r
            last = r.stderr
        except (OSError, subprocess.TimeoutExpired) as e:
            last = str(e)
            if attempt >= 11:
                raise
        sys.stderr.write("verdict_fuzz: %s %s failed (%s); retrying in 30 s\n"
                         % (binary, args[0], (last or '').strip()[:200]))
        time.sleep(30)
    raise RuntimeError(last)


def load_keys(binary, seed, variants, cache_dir):
    os.makedirs(cache_dir, exist_ok=True)
    kdir = os.path.join(cache_dir, 'keys-%d-%d' % (seed, variants))
    kfile = os.path.join(kdir, 'key.json')
    if not os.path.exists(kfile):
        spec = os.path.join(cache_dir, 'spec-%d.yaml' % seed)
        with open(spec, 'w') as f:
            f.write('title: verdict fuzz keys\nseed: %d\nvariants: %d\nexercises:\n%s'
                    % (seed, variants, SPEC_EXERCISES))
        r = run_hamilton(binary, ['generate', spec, '--seed', str(seed), '--variants',
                                  str(variants), '--out', kdir])
        if r.returncode != 0 or not os.path.exists(kfile):
            raise RuntimeError('hamilton generate failed: ' + r.stderr.strip())
    with open(kfile) as f:
        key = json.load(f)
    items, skipped = [], []
    for v in key['variants']:
        for q in v['questions']:
            parts = {'': q['answer']} if 'answer' in q else q.get('parts', {})
            mode = (q.get('grading') or {}).get('mode', 'auto')
            for part, a in parts.items():
                try:
                    trees = [KeyParser(c).parse() for c in a['components']]
                    vals = [ev(t).v for t in trees]
                except (KeyParseError, ZeroDivisionError, ValueError) as e:
                    skipped.append((q['family'], a.get('text'), str(e)))
                    continue
                items.append({'family': q['family'], 'params': q.get('params', {}),
                              'part': part, 'kind': a['kind'], 'comps': a['components'],
                              'text': a['text'], 'trees': trees, 'vals': vals, 'mode': mode,
                              'qid': q['id'], 'variant': v['variant']})
    return items, skipped


# ---------------------------------------------------------------- answers

KIND_NCOMP = {'quaternion': 4, 'complex': 2, 'polar': 2, 'point': 3, 'scalar': 1, 'matrix': 9}


def rnd_digits(rng):
    return rng.choice([1, 2, 2, 3, 3, 3, 4, 4, 5, 6, 8, 10, 12])


def decimal_of(value_mp, rng, sig=None, perturb=0):
    """A decimal tree near value_mp: rounded to `sig` significant figures, the last digit
    moved by `perturb`. Returns a tree (sign outside the literal)."""
    sig = sig or rnd_digits(rng)
    v = Fraction(mpmath.nstr(value_mp, 45))
    if v == 0:
        mag = 0
    else:
        mag = int(mpmath.floor(mpmath.log10(abs(value_mp))))
    da = sig - 1 - mag   # digits after the point
    units = round(abs(v) * Fraction(10) ** da) + perturb
    if units < 0:
        units = -units
        v = -v
    val = Fraction(units) / Fraction(10) ** da
    style = rng.choice(['fix', 'fix', 'fix', 'dot', 'sci', 'zeros'])
    if da <= 0 or da > 26:
        style = 'sci'
    if style == 'zeros':
        extra = rng.randint(1, 3)
        da2 = da + extra
        if da2 > 26:
            style = 'fix'
        else:
            da = da2
            style = 'fix'
    text = fmt_decimal(val, da, style)
    if text is None:
        text = fmt_decimal(val, da, 'sci')
    if text is None:
        return None
    node = ('d', text)
    return neg(node) if v < 0 else node


def answer_component(e_tree, e_val, rng, strategy):
    """One component tree for the key component (tree, value) by a strategy."""
    if strategy == 'exact':
        t = rewrite_trig(e_tree, rng, 0.4 if tree_size(e_tree) < 40 else 0.05)
        return rewrite_sqrt(t, rng)
    if strategy == 'round':
        return decimal_of(e_val, rng) or e_tree
    if strategy == 'lastdigit':
        return decimal_of(e_val, rng, perturb=rng.choice([-1, 1])) or e_tree
    if strategy == 'hidden0':
        off = rng.choice([0, 0, Fraction(1, 10 ** rng.randint(3, 12)), -Fraction(1, 10 ** 7)])
        lit = ('d', rng.choice(['1.00e5', '10.0', '1.00e3', '1.00e400', '5.0', '0.5', '1e9']))
        t = e_tree if off == 0 else add(e_tree, N(off))
        return add(t, mul(N(0), lit))
    if strategy == 'boundary':
        # e + c*(L - Lq) + off: slope c, tolerance |c| h_L; off = +-(|c| h) + delta
        L = decimal_of(mpf(rng.choice([1, 3, 7, 0.5, 12.25, 100])) * mpf(rng.random() + 0.1), rng,
                       sig=rng.randint(2, 6))
        if L is None or L[0] != 'd':
            L = ('d', '1.414')
        lv, lh, _, lhf = dec_info(L[1])
        lq, _, _ = dec_parts(L[1])
        c = rng.choice([Fraction(1), Fraction(1), Fraction(2), Fraction(1, 3), Fraction(-1)])
        tol = abs(c) * lhf
        sign = rng.choice([1, -1])
        t = add(e_tree, mul(N(c), sub(L, N(lq)))) if c != 1 else add(e_tree, sub(L, N(lq)))
        # off = sign * (tol + delta): exactly at the tolerance, just inside, just outside
        t = add(t, N(sign * tol))
        d = rng.randrange(7)
        eps = rng.choice([30, 30, 45, 62])   # beyond a 60-digit evaluation: the exact check decides
        if d == 1:
            t = add(t, mul(N(sign), ('^', N(10), Fraction(-eps))))
        elif d == 2:
            t = sub(t, mul(N(sign), ('^', N(10), Fraction(-eps))))
        elif d == 3:
            t = add(t, mul(N(sign * tol), ('^', N(10), Fraction(-7))))
        elif d == 4:
            t = sub(t, mul(N(sign * tol), ('^', N(10), Fraction(-7))))
        elif d == 5:
            t = sub(t, N(sign * tol / 2))
        elif d == 6:
            t = add(t, N(sign * tol))
        return t
    if strategy == 'huge':
        lit = rng.choice(['1.00e400', '5.00e399', '1e-300', '1.0e-300', '1e400', '9.99e399',
                          '1.00E-400', '0.0e-300', '0.00e400'])
        node = ('d', lit)
        return neg(node) if rng.random() < 0.3 else node
    if strategy == 'scaled':
        # m e k * 1e-k style: value near e, literals with huge and tiny exponents
        k = rng.choice([3, 30, 200, 399, 400])
        d = decimal_of(e_val * mpf(10) ** k, rng, sig=rng.randint(3, 8))
        if d is None:
            return e_tree
        small = ('d', rng.choice(['1e-%d' % k, '1.0e-%d' % k, '1.00000e-%d' % k]))
        return mul(d, small) if rng.random() < 0.5 else mul(small, d)
    if strategy == 'cancel':
        # one literal added and taken away: its group's slope is exactly 0 (judged exactly)
        L = ('d', rng.choice(['1.5', '0.5', '10.0', '1.00e5', '2.7']))
        off = rng.choice([0, Fraction(1, 1000), -Fraction(1, 10 ** 6)])
        t = add(sub(add(e_tree, L), L), N(off)) if off else add(sub(e_tree, L), L)
        return t
    if strategy == 'scale':
        # e times a literal near 1 (1.00, 0.999, 1.0001): slope e, linear
        d = rng.randint(1, 6)
        k = rng.choice([0, 0, 1, -1, 2])
        v = Fraction(10 ** d + k, 10 ** d)
        L = ('d', fmt_decimal(v, d, 'fix'))
        return mul(e_tree, L) if rng.random() < 0.7 else mul(L, e_tree)
    if strategy == 'addzero':
        # a rounded value plus a zero written finer or coarser: the finer half unit binds
        d = decimal_of(e_val, rng, sig=rng.randint(2, 6))
        if d is None:
            return e_tree
        z = ('d', '0.' + '0' * rng.randint(1, 8))
        return add(d, z) if rng.random() < 0.5 else add(z, d)
    if strategy == 'inner':
        # a literal inside a function: e + c*(f(L) - f(Lq)); a decimal under sqrt
        L = decimal_of(mpf(rng.choice([2, 3, 0.5, 1.047, 0.785])), rng, sig=rng.randint(2, 5))
        if L is None or L[0] != 'd':
            L = ('d', '2.0')
        lq = dec_parts(L[1])[0]
        f = rng.choice(['sqrt', 'sqrt', 'cos', 'sin'])
        off = rng.choice([0, 0, Fraction(1, 10 ** rng.randint(2, 8)), -Fraction(1, 100)])
        t = add(e_tree, sub(('f', f, L), ('f', f, N(lq))))
        return add(t, N(off)) if off else t
    if strategy == 'offsmall':
        n = rng.randint(1, 40)
        small = N(Fraction(1, 10 ** n)) if n < 25 else ('^', N(10), Fraction(-n))
        return add(e_tree, mul(N(rng.choice([1, -1])), small))
    raise ValueError(strategy)


def power10_tree(q):
    """An exact rational as a tree that stays within the reader's digit bounds: p/q or a
    sum with a power of ten."""
    q = Fraction(q)
    if len(str(q.numerator)) <= 28 and len(str(q.denominator)) <= 28:
        return N(q)
    # q = a + b*10^-n: split off the tiny part
    for n in range(30, 60):
        a = Fraction(round(q * 10 ** 20), 10 ** 20)
        rest = q - a
        if rest == 0:
            return N(a)
        r10 = rest * Fraction(10) ** n
        if r10.denominator == 1 and len(str(abs(r10.numerator))) < 20:
            return add(N(a), mul(N(r10.numerator), ('^', N(10), Fraction(-n))))
    return N(q)


STRATS_AUTO = [('exact', 22), ('round', 30), ('lastdigit', 14), ('hidden0', 6), ('boundary', 12),
               ('huge', 2), ('scaled', 5), ('offsmall', 4), ('cancel', 3), ('scale', 4),
               ('addzero', 3), ('inner', 2)]
_ws = []
for _s, _w in STRATS_AUTO:
    _ws += [_s] * _w


def polar_of(vals):
    z = mpmath.mpc(vals[0], vals[1])
    return abs(z), mpmath.arg(z)


def build_answer(item, rng):
    """Returns dict: text, comps (trees in the key's kind, or None for a kind the key does
    not take), polar_arg (index of a polar argument), cat (category), mode."""
    kind = item['kind']
    trees, vals = item['trees'], item['vals']
    n = len(trees)
    mode = rng.choices(['auto', 'exact', 'numeric'], [85, 10, 5])[0]
    cat = []
    # misconception-like values replace the exact components first
    mis = None
    if rng.random() < 0.12:
        mis, trees, vals = misconception(item, rng)
        cat.append('mis:' + mis)
    whole = rng.random()
    if whole < 0.30:
        strat = ['exact'] * n
    elif whole < 0.55:
        s = rng.choice(_ws)
        strat = [s] * n
    else:
        strat = [rng.choice(_ws) for _ in range(n)]
    tolerance = None
    if mode == 'numeric' and rng.random() < 0.4:
        tolerance = rng.choice([Fraction(1, 100), Fraction(1, 1000), Fraction(1, 10 ** 6), Fraction(1, 2)])
    if mode != 'auto' and rng.random() < 0.5:
        strat = [rng.choice(['exact', 'round', 'lastdigit']) for _ in range(n)]
    if mode == 'numeric' and rng.random() < 0.3:
        strat = ['numboundary' if rng.random() < 0.5 else 'exact' for _ in range(n)]
    st = Style(rng)
    comps = []
    for k in range(n):
        if strat[k] == 'numboundary':
            q = rational_of(trees[k])
            T = tolerance if tolerance is not None else \
                Fraction(1, 1000) * max(Fraction(1), abs(q if q is not None else Fraction(0)))
            if tolerance is None and abs(vals[k]) > 1 and not exact_rational(trees[k]):
                c = trees[k]        # the default tolerance of an irrational is irrational
            else:
                dk = rng.randrange(5)
                off = N(T) if dk == 0 else add(N(T), ('^', N(10), Fraction(-30))) if dk == 1 else \
                    sub(N(T), ('^', N(10), Fraction(-30))) if dk == 2 else N(T / 2) if dk == 3 else N(2 * T)
                c = add(trees[k], mul(N(rng.choice([1, -1])), off))
        else:
            c = answer_component(trees[k], vals[k], rng, strat[k])
        comps.append(c)
    cat.append('+'.join(sorted(set(strat))))
    polar_arg = None
    kind_ok = True
    if kind == 'polar':
        polar_arg = 1
        if rng.random() < 0.05:
            # a Cartesian answer for a polar key: never right (wrong-kind)
            r, th = vals[0], vals[1]
            re_ = decimal_of(r * mp.cos(th), rng, sig=6) or N(0)
            im_ = decimal_of(r * mp.sin(th), rng, sig=6) or N(0)
            text = complex_text([re_, im_], st, rng)
            return {'text': text, 'comps': None, 'polar_arg': None, 'cat': 'wrong-kind', 'mode': mode,
                    'tolerance': tolerance}
        if rng.random() < 0.15 and mode == 'auto':
            comps[1] = add(comps[1], mul(N(2 * rng.choice([-1, 1, 2])), ('pi',)))
            cat.append('2pi')
        elif rng.random() < 0.12:
            # the argument as a decimal in degrees (60.0°, 120.05°): slope pi/180 per unit
            dd = decimal_of(vals[1] * 180 / mp.pi, rng, sig=rng.randint(2, 8),
                            perturb=rng.choice([0, 0, 0, 1, -1]))
            if dd is not None:
                comps[1] = neg(('dd', dd[1][1])) if dd[0] == 'neg' else ('dd', dd[1])
                cat.append('degrees')
        text = polar_text(comps[0], comps[1], st, rng)
    elif kind == 'complex' and rng.random() < 0.12 and not item.get('nopolar'):
        # the complex key answered in polar form, with decimals (or exactly when the
        # argument is a rational multiple of pi)
        r, th = polar_of(vals)
        if r == 0:
            text = complex_text(comps, st, rng)
        else:
            rt = decimal_of(r, rng, sig=rng.randint(3, 9)) or N(1)
            tht = decimal_of(th, rng, sig=rng.randint(3, 9)) if th != 0 else N(0)
            if tht is None:
                tht = N(0)
            if rng.random() < 0.2:
                tht = mul(N(0), ('d', '1.00e3'))
                cat.append('cis0')
            elif rng.random() < 0.25 and th != 0:
                dd = decimal_of(th * 180 / mp.pi, rng, sig=rng.randint(3, 8),
                                perturb=rng.choice([0, 0, 0, 1, -1]))
                if dd is not None:
                    tht = ('dd', dd[1][1]) if dd[0] == 'neg' else ('dd', dd[1])
                    if dd[0] == 'neg':
                        tht = neg(tht)
                    cat.append('degrees')
            comps = [mul(rt, ('f', 'cos', tht)), mul(rt, ('f', 'sin', tht))]
            text = polar_text(rt, tht, st, rng)
            cat = ['polar-for-complex']
    elif kind == 'complex':
        text = complex_text(comps, st, rng)
    elif kind == 'scalar':
        text = render(comps[0], st)
        if rng.random() < 0.05:
            text = text + ' + 0i'
    elif kind == 'quaternion':
        text = quaternion_text(comps, st, rng)
    elif kind == 'point':
        text = point_text(comps, st, rng)
    elif kind == 'matrix':
        rows = [', '.join(render(comps[3 * r + c], st) for c in range(3)) for r in range(3)]
        b = rng.choice(['[]', '()'])
        text = b[0] + ', '.join(b[0] + r + b[1] for r in rows) + b[1]
    else:
        raise ValueError(kind)
    if rng.random() < 0.04 and kind != 'matrix' and not getattr(st, 'labelled', False):
        # a coarse literal times zero on the whole answer: exact zero, widens nothing
        text = _paren(text, st) + ' + 0*' + rng.choice(['1.00e5', '1.00e3', '10.0', '1.00e400']) \
            if kind != 'polar' else text
        cat.append('whole0')
    return {'text': text, 'comps': comps, 'polar_arg': polar_arg, 'cat': ','.join(cat), 'mode': mode,
            'tolerance': tolerance}


def expected_text(item, rng):
    st = Style(rng)
    comps = [rewrite_sqrt(t, rng) for t in item['trees']]
    kind = item['kind']
    if kind == 'polar':
        return polar_text(comps[0], comps[1], st, rng)
    if kind == 'complex':
        return complex_text(comps, st, rng)
    if kind == 'scalar':
        return render(comps[0], st)
    if kind == 'quaternion':
        return quaternion_text(comps, st, rng)
    if kind == 'point':
        return point_text(comps, st, rng)
    rows = [', '.join(render(comps[3 * r + c], st) for c in range(3)) for r in range(3)]
    return '[' + ', '.join('[' + r + ']' for r in rows) + ']'


def misconception(item, rng):
    kind = item['kind']
    trees, vals = list(item['trees']), list(item['vals'])
    n = len(trees)
    choices = ['sign', 'swap', 'plus1']
    if kind in ('quaternion', 'complex'):
        choices += ['conjugate', 'conjugate']
    if kind == 'polar':
        choices += ['half-angle', 'quadrant', 'minus-angle', 'negr']
    if kind == 'scalar':
        choices += ['squared']
    if kind == 'matrix':
        choices += ['transpose']
    if item['family'] == 'quaternion.product':
        choices += ['order', 'order']
    m = rng.choice(choices)
    if m == 'sign':
        k = rng.randrange(n)
        trees[k] = neg(trees[k])
    elif m == 'swap' and n > 1:
        a, b = rng.sample(range(n), 2)
        trees[a], trees[b] = trees[b], trees[a]
    elif m == 'plus1':
        k = rng.randrange(n)
        trees[k] = add(trees[k], N(rng.choice([1, -1, Fraction(1, 2)])))
    elif m == 'conjugate':
        for k in range(1, n):
            trees[k] = neg(trees[k])
    elif m == 'half-angle':
        trees[1] = div(trees[1], N(2))
    elif m == 'quadrant':
        trees[1] = add(trees[1], ('pi',))
    elif m == 'minus-angle':
        trees[1] = neg(trees[1])
    elif m == 'negr':
        # -r cis(theta + pi): the same complex number, but not the polar pair (r, theta)
        trees[0] = neg(trees[0])
        trees[1] = add(trees[1], ('pi',))
    elif m == 'squared':
        trees[0] = ('^', trees[0], Fraction(2))
    elif m == 'transpose':
        trees = [trees[3 * (k % 3) + k // 3] for k in range(9)]
    elif m == 'order':
        pq = product_reversed(item)
        if pq is not None:
            trees = pq
    vals = [ev(t).v for t in trees]
    return m, trees, vals


def parse_quaternion_param(s):
    """'2+3i+k' -> [2, 3, 0, 1] (Fractions); None if not of that simple form."""
    s = s.replace(' ', '').replace('*', '')
    if not s:
        return None
    comps = [Fraction(0)] * 4
    i = 0
    while i < len(s):
        sign = 1
        if s[i] in '+-':
            sign = -1 if s[i] == '-' else 1
            i += 1
        j = i
        while j < len(s) and (s[j].isdigit() or s[j] == '/'):
            j += 1
        num = s[i:j]
        unit = ''
        if j < len(s) and s[j] in 'ijk':
            unit = s[j]
            j += 1
        if not num and not unit:
            return None
        try:
            c = Fraction(num) if num else Fraction(1)
        except (ValueError, ZeroDivisionError):
            return None
        comps[' ijk'.index(unit) if unit else 0] += sign * c
        i = j
    return comps


def product_reversed(item):
    p = parse_quaternion_param(item['params'].get('p', ''))
    q = parse_quaternion_param(item['params'].get('q', ''))
    if p is None or q is None:
        return None
    a1, b1, c1, d1 = q
    a2, b2, c2, d2 = p
    r = [a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
         a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
         a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
         a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2]
    return [N(x) for x in r]


def _is_zero_tree(t):
    return t[0] == 'n' and t[1] == 0


def _neg_split(t):
    """(negative?, tree without the sign) for writing a term after '-'."""
    if t[0] == 'neg':
        return True, t[1]
    if t[0] == 'n' and t[1] < 0:
        return True, N(-t[1])
    return False, t


def unit_term(t, unit, st, rng):
    """a coefficient and a unit: '3i', '(1+sqrt(2))/2*i', 'i'."""
    if t[0] == 'n' and t[1] == 1:
        return unit
    r = _r(t, st)
    if r[1] < PROD or (r[1] == PROD and rng.random() < 0.5) or r[0][:1] in ('-', UMINUS):
        return _paren(r[0], st) + (unit if rng.random() < 0.5 else st.times + unit)
    if rng.random() < 0.3:
        return unit + st.times + _wrap(r, POW, st)
    if r[1] == ATOM and rng.random() < 0.6 and not r[0][-1:].isalpha():
        return r[0] + unit
    return r[0] + st.times + unit


def sum_text(terms, st, rng, keep_zero=False):
    """terms: list of (tree, unit or ''), rendered as a sum in random order."""
    terms = [(t, u) for t, u in terms if keep_zero or not _is_zero_tree(t)]
    if not terms:
        return '0'
    if rng.random() < 0.3:
        rng.shuffle(terms)
    out = ''
    for idx, (t, u) in enumerate(terms):
        negv, body = _neg_split(t)
        if negv and rng.random() < 0.85:
            piece = render(body, st) if not u else unit_term(body, u, st, rng)
            if u == '' and _r(body, st)[1] < PROD:
                piece = _paren(piece, st)
            out += (st.minus if idx == 0 else (' %s ' % st.minus if st.spaces else st.minus)) + piece
        else:
            r = _r(t, st)
            piece = r[0] if not u else unit_term(t, u, st, rng)
            if u == '' and r[1] < SUM + 1 and idx > 0:
                piece = _paren(piece, st)
            if u == '' and r[1] == UNARY and idx > 0:
                piece = _paren(piece, st)
            out += piece if idx == 0 else ((' + ' if st.spaces else '+') + piece)
    return out


def complex_text(comps, st, rng):
    if rng.random() < 0.04:
        return sum_text([(comps[0], ''), (comps[1], 'i'), (N(0), 'j'), (N(0), 'k')], st, rng, keep_zero=True)
    if rng.random() < 0.1:
        return '(%s, %s)' % (render(comps[0], st), render(comps[1], st))
    return sum_text([(comps[0], ''), (comps[1], 'i')], st, rng)


def quaternion_text(comps, st, rng):
    x = rng.random()
    if x < 0.2:
        b = rng.choice(['()', '[]'])
        return b[0] + ', '.join(render(c, st) for c in comps) + b[1]
    return sum_text(list(zip(comps, ['', 'i', 'j', 'k'])), st, rng)


def point_text(comps, st, rng):
    x = rng.random()
    if x < 0.6:
        b = rng.choice(['()', '()', '[]'])
        t = b[0] + ', '.join(render(c, st) for c in comps) + b[1]
        if rng.random() < 0.1:
            t = "A' = " + t
            st.labelled = True
        return t
    if x < 0.7:
        return '(0, ' + ', '.join(render(c, st) for c in comps) + ')'
    if all(_is_zero_tree(c) for c in comps):
        return '(0, 0, 0)'
    return sum_text(list(zip(comps, ['i', 'j', 'k'])), st, rng)


def polar_text(r, th, st, rng):
    rt = _r(r, st)
    tht = render(th, st)
    form = rng.choice(['cis', 'cis', 'cossin', 'exp', 'exp'])
    lead = rt[0]
    if rt[1] < POW or lead[:1] in ('-', UMINUS):
        lead = _paren(lead, st)
    if r[0] == 'n' and r[1] == 1 and rng.random() < 0.5:
        lead = ''
    sep = rng.choice(['', '*', ' ']) if lead else ''
    if lead and lead[-1:].isdigit() and sep == '' and form in ('cis', 'cossin', 'exp'):
        sep = rng.choice(['', ' ', '*'])
    if form == 'cis':
        body = ('\\operatorname{cis}' if st.latex else 'cis') + _paren(tht, st)
    elif form == 'cossin':
        if st.latex:
            body = '(\\cos%s + i\\sin%s)' % (_paren(tht, st), _paren(tht, st))
        else:
            body = '(cos(%s) + i sin(%s))' % (tht, tht)
    else:
        body = 'e^(i*(%s))' % tht if not st.latex else 'e^{i%s}' % _paren(tht, st)
    if sep == '' and lead and form == 'exp' and lead[-1:].isdigit():
        sep = ' '
    return lead + sep + body


# ---------------------------------------------------------------- the judge

ORDER = {'right': 0, 'right-tol': 1, 'ambiguous': 2, 'wrong': 3}


def judge_component(a, e, diff, mode, ans, precise=False):
    """(verdict, diff, tol, binding sig figs, tie) of one Cartesian component, at the
    current precision (450 digits when called for tiny values)."""
    diff = abs(diff)
    scale = max(mpf(1), abs(e))
    eq_eps = mpf(10) ** (-(mp.dps - 20)) * max(abs(e), abs(a.v), mpf(10) ** -(mp.dps - 20))
    exact_equal = diff <= eq_eps
    if mode == 'exact':
        return ('right' if exact_equal else 'wrong'), diff, None, 99, False
    if mode == 'numeric':
        T = ans.get('tolerance')
        tol = mpf('0.001') * scale if T is None else mpf(T.numerator) / T.denominator
        v = 'right' if exact_equal else 'right-tol' if diff <= tol * (1 - NUMERIC_BAND) else \
            'ambiguous' if diff <= tol * (1 + NUMERIC_BAND) else 'wrong'
        return v, diff, tol, 99, False
    groups = [(g, s) for g, s in a.g.items() if s != 0]
    if not groups:
        return ('right' if exact_equal else 'wrong'), diff, None, 99, False
    tol, sig, bind = min((abs(s) * dec_info(g)[1], dec_info(g)[2], g) for g, s in groups)
    tie_eps = mpf(10) ** (-(mp.dps - 15)) * max(tol, eq_eps)
    if a.nl:
        v = 'right-tol' if diff <= tol * (1 - NONLINEAR_BAND) else \
            'ambiguous' if diff <= tol * (1 + NONLINEAR_BAND) else 'wrong'
    else:
        v = 'right-tol' if diff <= tol + tie_eps else 'wrong'
    if v == 'right-tol' and exact_equal:
        v = 'right'
    tie = not a.nl and abs(diff - tol) <= tie_eps
    return v, diff, tol, (sig if v != 'right' else 99), tie


def judge(item, ans, mode):
    """'right', 'right-tol', 'wrong', 'ambiguous'; and a detail dict. Independent of
    hamilton: mpmath values of the key and of the answer's own trees."""
    comps = ans['comps']
    if comps is None:
        return 'wrong', {'why': 'kind'}
    evals = item['vals']
    worst = 'right'
    detail = []
    minsig = 99
    tie = False
    order = ORDER
    for k, (ct, e) in enumerate(zip(comps, evals)):
        try:
            a = ev(ct)
        except ZeroDivisionError:
            return 'wrong', {'why': 'zero division'}
        diff = a.v - e
        if has_decimal(ct) and ans['polar_arg'] != k:
            # a tolerance or an error below 60 digits of the values (1e-300 for 0, a tiny
            # literal beside sqrt(2)): judged again at 450 digits
            scale0 = max(mpf(1), abs(e))
            groups0 = [abs(s) * dec_info(g)[1] for g, s in a.g.items() if s != 0]
            if abs(diff) < mpf(10) ** -60 * scale0 or (groups0 and min(groups0) < mpf(10) ** -60 * scale0):
                # twice, at 450 and 520 digits: what shrinks with the precision is a zero
                # (sin 180° = 0 as a slope or an error), what stays is a value
                with mp.workdps(450):
                    a1 = ev(ct)
                    d1 = a1.v - ev(item['trees'][k]).v
                with mp.workdps(520):
                    a2 = ev(ct)
                    e2 = ev(item['trees'][k]).v
                    d2 = a2.v - e2

                    def noise(x1, x2):
                        return x2 == 0 or abs(x2) <= mpf(10) ** -40 * abs(x1)
                    g = {t: (mpf(0) if noise(a1.g.get(t, 0), x) else x) for t, x in a2.g.items()}
                    diff = mpf(0) if noise(d1, d2) else d2
                    hp = judge_component(Val(a2.v, g, a2.nl), e2, diff, mode, ans, precise=True)
                detail.append((k,) + hp[:3])
                minsig = min(minsig, hp[3])
                tie = tie or hp[4]
                if order[hp[0]] > order[worst]:
                    worst = hp[0]
                continue
        if ans['polar_arg'] == k and abs(a.v) > mpf(10) ** 50:
            # an argument too large to reduce modulo 2 pi at this precision: not judged
            if worst != 'wrong':
                worst = 'ambiguous'
            detail.append((k, 'ambiguous', abs(a.v), None))
            continue
        if ans['polar_arg'] == k:
            tp = 2 * mp.pi
            diff = diff - tp * mpmath.floor(diff / tp + mpf(1) / 2)
        diff = abs(diff)
        scale = max(mpf(1), abs(e))
        exact_equal = diff <= EXACT_EPS * scale
        if mode == 'exact':
            verdict = 'right' if exact_equal else 'wrong'
            detail.append((k, verdict, diff, None))
        elif mode == 'numeric':
            T = ans.get('tolerance')
            tol = mpf('0.001') * scale if T is None else mpf(T.numerator) / T.denominator
            if exact_equal:
                verdict = 'right'
            elif diff <= tol * (1 - NUMERIC_BAND):
                verdict = 'right-tol'
            elif diff <= tol * (1 + NUMERIC_BAND):
                # within 1e-12 of the tolerance: what a double makes of it; not judged
                verdict = 'ambiguous'
            else:
                verdict = 'wrong'
            detail.append((k, verdict, diff, tol))
        else:
            groups = [(g, s) for g, s in a.g.items() if s != 0]
            if not groups:
                verdict = 'right' if exact_equal else 'wrong'
                detail.append((k, verdict, diff, None))
            else:
                # the binding literal: the smallest |s| h; on a tie, the one with the
                # fewest significant figures
                tol, _, bind = min((abs(s) * dec_info(g)[1], dec_info(g)[2], g) for g, s in groups)
                if not exact_equal:
                    minsig = min(minsig, dec_info(bind)[2])
                if exact_equal and diff <= tol:
                    verdict = 'right'
                elif a.nl:
                    if diff <= tol * (1 - NONLINEAR_BAND):
                        verdict = 'right-tol'
                    elif diff <= tol * (1 + NONLINEAR_BAND):
                        verdict = 'ambiguous'
                    else:
                        verdict = 'wrong'
                else:
                    verdict = 'right-tol' if diff <= tol + TIE_EPS * scale else 'wrong'
                    if abs(diff - tol) <= TIE_EPS * scale:
                        tie = True
                detail.append((k, verdict, diff, tol))
        if order[verdict] > order[worst]:
            worst = verdict
    any_dec = any(has_decimal(c) for c in comps)
    return worst, {'components': [(k, v, mpmath.nstr(d, 8), None if t is None else mpmath.nstr(t, 8))
                                  for k, v, d, t in detail], 'decimals': any_dec,
                   'binding_sig': minsig if minsig < 99 else None, 'tie': tie}


# ---------------------------------------------------------------- the judge's own test

def D(t):
    return ('d', t)


SELFTEST = [
    # (kind, key components, answer component trees, polar argument index, mode, verdict)
    ('scalar', ['1/2'], [D('1.00e400')], None, 'auto', 'wrong'),
    ('scalar', ['1/2'], [D('5.00e399')], None, 'auto', 'wrong'),
    ('scalar', ['1/2'], [D('1e-300')], None, 'auto', 'wrong'),
    ('scalar', ['1/2'], [neg(neg(D('0.5')))], None, 'exact', 'right'),
    ('scalar', ['-1/2'], [neg(D('0.5'))], None, 'exact', 'right'),
    ('scalar', ['1/8'], [D('0.12')], None, 'auto', 'right-tol'),          # a tie: <=
    ('scalar', ['1/8'], [sub(D('0.12'), ('^', N(10), Fraction(-30)))], None, 'auto', 'wrong'),
    ('scalar', ['sqrt(2)'], [add(('f', 'sqrt', N(2)), mul(N(0), D('1.00e5')))], None, 'auto', 'right'),
    ('scalar', ['3/2'], [add(('f', 'sqrt', N(2)), mul(N(0), D('1.00e5')))], None, 'auto', 'wrong'),
    ('scalar', ['sqrt(2)'], [add(add(('f', 'sqrt', N(2)), N(Fraction(1, 1000))), mul(N(0), D('1.00e5')))],
     None, 'auto', 'wrong'),
    ('scalar', ['sqrt(74)'], [add(add(('f', 'sqrt', N(74)), D('0.0400')), mul(N(0), D('10.0')))],
     None, 'auto', 'wrong'),
    ('scalar', ['sqrt(2)'], [D('1.414')], None, 'auto', 'right-tol'),
    ('scalar', ['sqrt(2)'], [D('1.415')], None, 'auto', 'wrong'),
    ('scalar', ['sqrt(2)'], [add(D('1.41'), D('0.000'))], None, 'auto', 'wrong'),  # the finer zero binds
    ('scalar', ['sqrt(2)'], [add(sub(add(('f', 'sqrt', N(2)), D('1.5')), D('1.5')), N(Fraction(1, 1000)))],
     None, 'auto', 'wrong'),                                                     # slope 1 - 1 = 0
    ('scalar', ['22'], [mul(D('220.000e199'), D('1.00000e-200'))], None, 'auto', 'right'),
    ('scalar', ['22'], [add(mul(D('220.000e199'), D('1.00000e-200')), N(Fraction(1, 10 ** 4)))],
     None, 'auto', 'wrong'),                                                     # min: 5e-5
    ('polar', ['13', '0'], [N(13), mul(N(0), D('1.00e3'))], 1, 'auto', 'right'),
    ('polar', ['13', '1/1000'], [N(13), mul(N(0), D('1.00e3'))], 1, 'auto', 'wrong'),
    ('polar', ['4', 'pi/3'], [N(4), add(D('1.047'), mul(N(2), ('pi',)))], 1, 'auto', 'right-tol'),
    ('complex', ['1/2', 'sqrt(3)/2'], [mul(D('1.00'), ('f', 'cos', D('1.047'))),
                                       mul(D('1.00'), ('f', 'sin', D('1.047')))], None, 'auto', 'right-tol'),
    ('point', ['1', '2', '3'], [D('1.00'), D('2.00'), D('3.01')], None, 'numeric', 'wrong'),
    ('point', ['1', '2', '3'], [D('1.00'), D('2.00'), D('3.002')], None, 'numeric', 'right-tol'),
    ('scalar', ['sqrt(2)'], [add(('f', 'sqrt', D('0.5000')), N(Fraction(1, 10 ** 6)))], None, 'auto', 'wrong'),
    ('scalar', ['sqrt(2)/2'], [add(('f', 'sqrt', D('0.5000')), N(Fraction(1, 10 ** 6)))], None, 'auto', 'right-tol'),
    # below 60 digits: judged again at 450
    ('complex', ['0', '8^(1/5)'], [D('1e-300'), D('1.5157')], None, 'auto', 'wrong'),
    ('scalar', ['sqrt(2)'], [add(('f', 'sqrt', N(2)), mul(D('0.5'), D('1e-300')))], None, 'auto', 'wrong'),
    ('scalar', ['sqrt(2)'], [add(('f', 'sqrt', N(2)), mul(N(0), D('1e-300')))], None, 'auto', 'right'),
    ('scalar', ['0'], [D('0.0e-300')], None, 'exact', 'right'),
    ('scalar', ['0'], [D('1e-300')], None, 'exact', 'wrong'),
    ('scalar', ['0'], [D('1e-300')], None, 'auto', 'wrong'),
    ('scalar', ['0'], [D('0e-300')], None, 'auto', 'right'),
    ('complex', ['-2', '0'], [mul(D('2.0000000'), ('f', 'cos', ('dd', '180.00'))),
                              mul(D('2.0000000'), ('f', 'sin', ('dd', '180.00')))], None, 'auto', 'right'),
]


def selftest():
    bad = 0
    for kind, keys, comps, parg, mode, want in SELFTEST:
        trees = [KeyParser(c).parse() for c in keys]
        item = {'trees': trees, 'vals': [ev(t).v for t in trees], 'kind': kind}
        got, detail = judge(item, {'comps': comps, 'polar_arg': parg, 'tolerance': None}, mode)
        if got != want:
            bad += 1
            sys.stderr.write('judge self-test: %s %s %s: got %s, want %s (%s)\n'
                             % (kind, keys, render(comps[-1], Style(random.Random(0), latex=False)),
                                got, want, detail))
    print('judge self-test: %d cases, %d wrong' % (len(SELFTEST), bad))
    return bad


# ---------------------------------------------------------------- driver

STATE = {}


def pair_lines(seed, block, count):
    rng = random.Random('%d:%d' % (seed, block))
    random_shift_holder[0] = rng
    items = STATE['items']
    out = []
    for j in range(count):
        item = items[rng.randrange(len(items))]
        ans = None
        for _ in range(5):
            try:
                ans = build_answer(item, rng)
            except (ZeroDivisionError, ValueError, OverflowError):
                ans = None
                continue
            if len(ans['text']) <= 900:
                break
            ans = None
        if ans is None:
            continue
        pid = '%d:%d:%d' % (seed, block, j)
        expected = item['text']
        if rng.random() < 0.15 and sum(tree_size(t) for t in item['trees']) < 60:
            # the key itself in another notation (compare reads both sides)
            expected = expected_text(item, rng)
        line = {'id': pid, 'kind': item['kind'], 'expected': expected,
                'answer': ans['text'], 'mode': ans['mode']}
        if ans.get('tolerance') is not None:
            T = ans['tolerance']
            line['tolerance'] = float(T)   # 0.01, 0.001, 1e-06, 0.5: read as those decimals
        out.append((item, ans, line))
    return out


def run_block(args):
    seed, block, count = args
    binary = STATE['binary']
    pairs = pair_lines(seed, block, count)
    stdin = ''.join(json.dumps(l, ensure_ascii=False) + '\n' for _, _, l in pairs)
    for attempt in range(12):
        r = run_hamilton(binary, ['compare'], stdin=stdin)
        outs = r.stdout.splitlines()
        if r.returncode == 0 and len(outs) == len(pairs):
            break
        sys.stderr.write('verdict_fuzz: compare gave %d lines for %d (exit %d: %s); retrying in 30 s\n'
                         % (len(outs), len(pairs), r.returncode, r.stderr.strip()[:200]))
        time.sleep(30)
    else:
        raise RuntimeError('compare keeps failing')
    res = new_counts()
    for (item, ans, line), o in zip(pairs, outs):
        tally(res, item, ans, line, json.loads(o))
    return res


def new_counts():
    return {'pairs': 0, 'compare': {'true': 0, 'false': 0, 'null': 0, 'error': 0},
            'judge': {'right': 0, 'right-tol': 0, 'wrong': 0, 'ambiguous': 0},
            'by_mode': {}, 'false_accepts': 0, 'exact_false_rejects': 0,
            'rejected_within_tolerance': 0, 'undecided': 0, 'errors': 0,
            'ambiguous_accept': 0, 'ambiguous_reject': 0,
            'rejected_within_tolerance_few_figures': 0, 'rejected_within_tolerance_3_figures': 0,
            'failures': [], 'samples': {'rejected_within_tolerance': [], 'undecided': [],
                                        'rejected_within_tolerance_few_figures': [],
                                        'errors': [], 'exact_undecided': []},
            'by_category': {}, 'by_family': {}}


SAMPLE_MAX = 60


def tally(res, item, ans, line, out):
    res['pairs'] += 1
    mode = ans['mode']
    bm = res['by_mode'].setdefault(mode, {'pairs': 0, 'true': 0, 'false': 0, 'null': 0, 'error': 0})
    bm['pairs'] += 1
    jv, jd = judge(item, ans, mode)
    res['judge'][jv] += 1
    if 'error' in out:
        res['compare']['error'] += 1
        bm['error'] += 1
        res['errors'] += 1
        if len(res['samples']['errors']) < SAMPLE_MAX:
            res['samples']['errors'].append(dict(line, error=out['error'], judge=jv))
        return
    eq = out.get('equal')
    key = 'true' if eq is True else 'false' if eq is False else 'null'
    res['compare'][key] += 1
    bm[key] += 1
    cat = ans['cat']
    bc = res['by_category'].setdefault(cat.split(',')[0], {'pairs': 0, 'true': 0, 'false': 0, 'null': 0})
    bc['pairs'] += 1
    bc[key] += 1
    fam = res['by_family'].setdefault(item['family'], {'pairs': 0, 'fa': 0, 'fr': 0, 'null': 0})
    fam['pairs'] += 1
    rec = dict(line, judge=jv, judge_detail=jd, category=cat, family=item['family'],
               parsed=out.get('parsed'))
    if eq is None:
        res['undecided'] += 1
        fam['null'] += 1
        s = res['samples']['exact_undecided' if not jd.get('decimals') else 'undecided']
        if len(s) < SAMPLE_MAX:
            s.append(rec)
        return
    if jd.get('tie') and jv == 'right-tol' and eq is not None and mode == 'auto' \
            and (jd.get('binding_sig') is None or jd['binding_sig'] >= 3):
        res['exact_ties'] = res.get('exact_ties', 0) + 1
        if eq:
            res['exact_ties_accepted'] = res.get('exact_ties_accepted', 0) + 1
    if eq is True and jv == 'wrong':
        res['false_accepts'] += 1
        fam['fa'] += 1
        res['failures'].append(dict(rec, failure='false-accept', want_equal=False))
    elif eq is True and jv == 'ambiguous':
        res['ambiguous_accept'] += 1
        if len(res['samples'].setdefault('boundary_accepts', [])) < SAMPLE_MAX:
            res['samples']['boundary_accepts'].append(rec)
    elif eq is False and jv == 'right' and not jd.get('decimals'):
        res['exact_false_rejects'] += 1
        fam['fr'] += 1
        res['failures'].append(dict(rec, failure='exact-false-reject', want_equal=True))
    elif eq is False and jv in ('right', 'right-tol'):
        res['rejected_within_tolerance'] += 1
        few = jv == 'right-tol' and mode == 'auto' and jd.get('binding_sig') is not None \
            and jd['binding_sig'] < 3
        k = 'rejected_within_tolerance_few_figures' if few else 'rejected_within_tolerance_3_figures'
        res[k] = res.get(k, 0) + 1
        if jd.get('tie'):
            res['rejected_at_exact_tie'] = res.get('rejected_at_exact_tie', 0) + 1
        sk = 'rejected_within_tolerance' if not few else 'rejected_within_tolerance_few_figures'
        if len(res['samples'].setdefault(sk, [])) < SAMPLE_MAX:
            res['samples'][sk].append(rec)
    elif eq is False and jv == 'ambiguous':
        res['ambiguous_reject'] += 1


def merge(a, b):
    for k, v in b.items():
        if isinstance(v, int):
            a[k] = a.get(k, 0) + v
        elif isinstance(v, list):
            a.setdefault(k, []).extend(v)
        elif isinstance(v, dict):
            if k == 'samples':
                for sk, sv in v.items():
                    lst = a.setdefault(k, {}).setdefault(sk, [])
                    lst.extend(sv[:max(0, SAMPLE_MAX - len(lst))])
            else:
                merge(a.setdefault(k, {}), v)
    return a


def spot_check(items, seed, count, binary):
    """`hamilton check` on a sample: correct=true must never come for a value the judge
    refutes, and never with a misconception code."""
    rng = random.Random('check:%d' % seed)
    random_shift_holder[0] = rng
    stats = {'checked': 0, 'correct': 0, 'false_accepts': 0, 'skipped': 0, 'failures': []}
    mis_codes = {'order-reversed', 'conjugate-not-inverse', 'modulus-squared', 'full-angle',
                 'wrong-direction', 'axis-not-normalised', 'argument-quadrant', 'sign-error',
                 'long-arc', 'angle-not-doubled', 'euler-order', 'angle-not-multiplied',
                 'missing-branch', 'conjugate-dropped', 'degrees-as-radians', 'radians-as-degrees'}
    for _ in range(count):
        item = items[rng.randrange(len(items))]
        try:
            ans = build_answer(item, rng)
        except (ZeroDivisionError, ValueError, OverflowError):
            continue
        fam = item['family']
        if fam in ('rotation.axis_angle', 'rotation.gimbal') or item['kind'] == 'matrix' and False:
            pass
        args = ['check', fam] + ['%s=%s' % kv for kv in item['params'].items()]
        if item['part']:
            args += ['--part', item['part']]
        args += ['--mode', ans['mode']]
        if ans.get('tolerance') is not None:
            args += ['--tolerance', repr(float(ans['tolerance']))]
        args += ['--answer=' + ans['text'], '--json']
        r = run_hamilton(binary, args)
        if r.returncode != 0:
            stats['skipped'] += 1
            continue
        try:
            out = json.loads(r.stdout)
        except ValueError:
            stats['skipped'] += 1
            continue
        stats['checked'] += 1
        jv, jd = judge(item, ans, ans['mode'])
        fb = set(out.get('feedback', []))
        if out.get('correct'):
            stats['correct'] += 1
            # -q for a rotation quaternion and any axis for theta = 0 are right by the family
            alt = fam.startswith('rotation.') and item['kind'] == 'quaternion' and \
                _is_negated(item, ans)
            if (jv == 'wrong' and not alt) or (fb & mis_codes):
                stats['false_accepts'] += 1
                stats['failures'].append({'check': args[1:], 'out': out, 'judge': jv,
                                          'category': ans['cat'], 'failure': 'check-false-accept'})
    return stats


def _is_negated(item, ans):
    try:
        return all(abs(ev(c).v + e) <= mpf(10) ** -40 * max(1, abs(e))
                   for c, e in zip(ans['comps'], item['vals']))
    except Exception:
        return False


def find_binary(explicit):
    b = explicit or os.environ.get('HAMILTON_BINARY') or os.path.join(ROOT, 'build', 'hamilton')
    if not (os.path.isfile(b) and os.access(b, os.X_OK)):
        # it may be relinking: wait a little
        for _ in range(4):
            time.sleep(30)
            if os.path.isfile(b) and os.access(b, os.X_OK):
                break
        else:
            sys.stderr.write('verdict_fuzz: no hamilton binary at %s (build it first)\n' % b)
            sys.exit(2)
    return b


def run_regressions(path, binary):
    lines, want = [], []
    with open(path) as f:
        for raw in f:
            raw = raw.strip()
            if not raw or raw.startswith('#'):
                continue
            rec = json.loads(raw)
            lines.append({k: rec[k] for k in ('id', 'kind', 'expected', 'answer', 'mode', 'tolerance') if k in rec})
            want.append(rec)
    stdin = ''.join(json.dumps(l, ensure_ascii=False) + '\n' for l in lines)
    r = run_hamilton(binary, ['compare'], stdin=stdin)
    outs = [json.loads(o) for o in r.stdout.splitlines()]
    bad, info = [], []
    for rec, o in zip(want, outs):
        eq = o.get('equal')
        # informational cases (a right-by-tolerance answer rejected, an undecided one) are
        # reported, never failed: only false accepts and exact false rejects fail
        sink = info if rec.get('informational') else bad
        if eq is None and 'error' not in o and rec.get('informational'):
            info.append((rec, o))
        if rec['want_equal'] is False and eq is True:
            sink.append((rec, o))
        if rec['want_equal'] is True and eq is False:
            sink.append((rec, o))
        if 'error' in o and not rec.get('informational'):
            bad.append((rec, o))
    if len(outs) != len(lines):
        sys.stderr.write('verdict_fuzz: compare answered %d of %d regression lines\n' % (len(outs), len(lines)))
        return len(lines), len(lines)
    for rec, o in info:
        print('informational %s (not a failure): %s -> %s' % (rec.get('failure'), json.dumps(
            {k: rec[k] for k in ('id', 'kind', 'expected', 'answer', 'mode', 'tolerance') if k in rec},
            ensure_ascii=False), json.dumps(o, ensure_ascii=False)))
    for rec, o in bad:
        sys.stderr.write('REGRESSION %s: %s -> %s\n' % (rec.get('failure'), json.dumps(
            {k: rec[k] for k in ('id', 'kind', 'expected', 'answer', 'mode', 'tolerance') if k in rec},
            ensure_ascii=False),
            json.dumps(o, ensure_ascii=False)))
    return len(lines), len(bad)


def summary_text(res, elapsed, jobs):
    c = res['compare']
    lines = [
        'pairs %d in %.1f s (%.0f pairs/s, %d jobs)' % (res['pairs'], elapsed, res['pairs'] / max(elapsed, 1e-9), jobs),
        'compare: equal true %d, false %d, undecided %d, error %d' % (c['true'], c['false'], c['null'], c['error']),
        'judge: right (exact) %d, right (by tolerance) %d, wrong %d, at the boundary %d' % (
            res['judge']['right'], res['judge']['right-tol'], res['judge']['wrong'], res['judge']['ambiguous']),
        'by mode: ' + ', '.join('%s %d' % (m, v['pairs']) for m, v in sorted(res['by_mode'].items())),
        'FALSE ACCEPTS %d' % res['false_accepts'],
        'EXACT FALSE REJECTS %d' % res['exact_false_rejects'],
        'rejected though within tolerance %d (binding literal under 3 significant figures, too-imprecise: %d; '
        'at least 3 figures or not auto: %d)' % (res['rejected_within_tolerance'],
                                             res['rejected_within_tolerance_few_figures'],
                                             res['rejected_within_tolerance_3_figures']),
        'answers exactly at a tolerance (|c - e| = tol, right by <=; auto, 3 figures or more): %d, accepted %d' % (
            res.get('exact_ties', 0), res.get('exact_ties_accepted', 0)),
        'undecided %d; errors %d; at the boundary (nonlinear within 1e-3, numeric within 1e-12 of the tolerance; not judged): accepted %d, rejected %d' % (
            res['undecided'], res['errors'], res['ambiguous_accept'], res['ambiguous_reject']),
    ]
    return '\n'.join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--pairs', type=int, default=10000)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--out', help='folder for failures.jsonl, samples.json, summary.json')
    ap.add_argument('--jobs', type=int, default=1)
    ap.add_argument('--variants', type=int, default=40, help='key variants per run')
    ap.add_argument('--check', type=int, default=0, help='spot-check this many pairs with `hamilton check`')
    ap.add_argument('--binary')
    ap.add_argument('--cache', help='folder for the keys (default: --out, else a temporary folder)')
    ap.add_argument('--regressions', help='a regressions.jsonl to replay instead of fuzzing')
    ap.add_argument('--aggregate', help='sum the summary.json files of a campaign folder')
    ap.add_argument('--quiet', action='store_true')
    ap.add_argument('--selftest', action='store_true', help="test the judge alone on known cases")
    a = ap.parse_args()

    if a.aggregate:
        return aggregate(a.aggregate)
    if a.selftest:
        return 1 if selftest() else 0
    binary = find_binary(a.binary)
    if a.regressions:
        n, bad = run_regressions(a.regressions, binary)
        print('regressions: %d lines, %d failing' % (n, bad))
        return 1 if bad else 0

    t0 = time.time()
    cache = a.cache or a.out or tempfile.mkdtemp(prefix='verdict-keys-')
    items, skipped = load_keys(binary, a.seed, a.variants, cache)
    if not items:
        sys.stderr.write('verdict_fuzz: no key item could be read\n')
        return 2
    STATE['items'] = items
    STATE['binary'] = binary
    blocks = []
    left, b = a.pairs, 0
    while left > 0:
        blocks.append((a.seed, b, min(BLOCK, left)))
        left -= BLOCK
        b += 1
    res = new_counts()
    if a.jobs > 1:
        import multiprocessing
        with multiprocessing.get_context('fork').Pool(a.jobs) as pool:
            for r in pool.imap(run_block, blocks):
                merge(res, r)
    else:
        for blk in blocks:
            merge(res, run_block(blk))
    chk = None
    if a.check:
        chk = spot_check(items, a.seed, a.check, binary)
    elapsed = time.time() - t0
    fams = sorted(set(i['family'] for i in items))
    res['families'] = len(fams)
    res['key_items'] = len(items)
    res['key_items_skipped'] = len(skipped)
    print(summary_text(res, elapsed, a.jobs))
    print('keys: %d answers of %d families (%d not read by the judge)' % (len(items), len(fams), len(skipped)))
    if chk:
        print('check spot-check: %d checked, %d correct, %d false accepts, %d not run' % (
            chk['checked'], chk['correct'], chk['false_accepts'], chk['skipped']))
    fails = res['failures'] + (chk['failures'] if chk else [])
    if fails and not a.quiet:
        for f in fails[:20]:
            print('FAIL %s: %s' % (f['failure'], json.dumps(
                {k: f[k] for k in ('id', 'kind', 'expected', 'answer', 'mode', 'tolerance') if k in f}
                if 'check' not in f
                else {'check': f['check']}, ensure_ascii=False)))
        if len(fails) > 20:
            print('… %d more' % (len(fails) - 20))
    if a.out:
        os.makedirs(a.out, exist_ok=True)
        with open(os.path.join(a.out, 'failures.jsonl'), 'w') as f:
            for x in fails:
                f.write(json.dumps(x, ensure_ascii=False, default=str) + '\n')
        with open(os.path.join(a.out, 'samples.json'), 'w') as f:
            json.dump(res['samples'], f, ensure_ascii=False, indent=1, default=str)
        summ = {k: v for k, v in res.items() if k not in ('failures', 'samples')}
        summ.update({'seed': a.seed, 'seconds': round(elapsed, 1), 'jobs': a.jobs,
                     'date': time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime()),
                     'failures': len(fails), 'check': {k: v for k, v in (chk or {}).items() if k != 'failures'}})
        with open(os.path.join(a.out, 'summary.json'), 'w') as f:
            json.dump(summ, f, indent=1)
    return 1 if fails else 0


def aggregate(folder):
    tot = {}
    n = 0
    secs = 0.0
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name, 'summary.json')
        if name.startswith('chunk-') and os.path.isfile(path):
            with open(path) as f:
                s = json.load(f)
            secs += s.pop('seconds', 0)
            for k in ('seed', 'date', 'jobs', 'families', 'key_items', 'key_items_skipped'):
                s.pop(k, None)
            merge(tot, s)
            n += 1
    tot['chunks'] = n
    tot['chunk_seconds'] = round(secs, 1)
    print(json.dumps(tot, indent=1))
    return 0


if __name__ == '__main__':
    sys.exit(main())
