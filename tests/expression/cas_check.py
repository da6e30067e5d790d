#!/usr/bin/env python3
"""Independent sympy judge for teacher-written expression exercises in a hamilton key.json.

Usage: python3 cas_check.py [--stats] [--strict-form] KEY.json [KEY.json ...]   (or --selftest)

For every question whose family is "expression:...", each part's expression (definition.parts)
is re-evaluated from the question's params by this file's own parser and evaluator (it shares no
code with the C++), and every exact component in the key is compared with the recomputed value.
Equality must be *proven*: mine - key is reduced to exact zero (structurally, by simplify, or by a
minimal polynomial for algebraic numbers; angles are compared through exact cos/sin/tan plus a
30-digit bound on the difference). A 30-digit numeric evaluation is only a safety net: numerically
different is a mismatch at once, numerically equal but not proven is reported as "unproven".

Also checked, because they are what the key promises: fixed givens appear unchanged in params,
drawn params obey their draw rules, components are exact (no decimals), a polar theta is
principal in [0, 2pi). An atan(...) in the key that is proven to be a rational multiple of pi is
a FORM warning (the value is right; the contract promises p*pi/q there); --strict-form fails on it.

Exit 0 when every expression question agrees, 1 on any mismatch, or when no expression question
was found at all (so it can never pass vacuously); 2 for a usage error or unreadable key.
"""

import json
import signal
from fractions import Fraction
import sys

import sympy as sp
from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations

PI = sp.pi
DIGITS = 30
EPS = sp.Float(10) ** -25

# --------------------------------------------------------------------------------------------
# Values


class CheckError(Exception):
    """An expression this judge cannot read or evaluate (a failure, never a silent pass)."""


class V:
    """A value with a kind: scalar (c = expr), complex (c = (re, im)), quaternion (w, x, y, z),
    point (x, y, z), matrix (sympy 3x3 Matrix), polar (c = (re, im) of the complex number; its
    answer is [r, theta])."""

    __slots__ = ("kind", "c")

    def __init__(self, kind, c):
        self.kind = kind
        if kind == "matrix":
            self.c = sp.Matrix(c)
        elif kind == "scalar":
            self.c = sp.sympify(c)
        else:
            self.c = tuple(sp.sympify(x) for x in c)

    def __repr__(self):
        return "%s%r" % (self.kind, self.c)


def S(x):
    return V("scalar", x)


def is_num(v):
    return v.kind in ("scalar", "complex", "quaternion", "point", "polar")


# the numeric tower scalar < complex < quaternion; a point is a pure quaternion in products
RANK = {"scalar": 0, "complex": 1, "polar": 1, "quaternion": 2, "point": 2}


ZERO = sp.Integer(0)


def as_quat(v):
    if v.kind == "scalar":
        return (v.c, ZERO, ZERO, ZERO)
    if v.kind in ("complex", "polar"):
        return (v.c[0], v.c[1], ZERO, ZERO)
    if v.kind == "quaternion":
        return v.c
    if v.kind == "point":
        return (ZERO,) + v.c
    raise CheckError("a %s is not a number" % v.kind)


def from_quat(q, kind):
    q = tuple(sp.expand(x) for x in q)
    if kind == "scalar":
        return S(q[0])
    if kind == "complex":
        return V("complex", q[:2])
    return V("quaternion", q)


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def qconj(q):
    return (q[0], -q[1], -q[2], -q[3])


def qnorm2(q):
    return sp.expand(sum(x * x for x in q))


def qinv(q):
    n2 = qnorm2(q)
    if exact_zero(n2):
        raise CheckError("inverse of zero")
    return tuple(sp.radsimp(x / n2) for x in qconj(q))


def tidy(x):
    x = sp.radsimp(sp.expand(x))
    return sp.expand(x)


def result_kind(a, b):
    ra, rb = RANK[a.kind], RANK[b.kind]
    r = max(ra, rb)
    return {0: "scalar", 1: "complex", 2: "quaternion"}[r]


def add(a, b, sign=1):
    if a.kind == "matrix" and b.kind == "matrix":
        return V("matrix", a.c + sign * b.c)
    if a.kind == "point" and b.kind == "point":
        return V("point", [tidy(x + sign * y) for x, y in zip(a.c, b.c)])
    if not (is_num(a) and is_num(b)):
        raise CheckError("cannot add %s and %s" % (a.kind, b.kind))
    qa, qb = as_quat(a), as_quat(b)
    return from_quat([tidy(x + sign * y) for x, y in zip(qa, qb)], result_kind(a, b))


def scale(v, s):
    if v.kind == "matrix":
        return V("matrix", (v.c * s).applyfunc(tidy))
    if v.kind == "scalar":
        return S(tidy(v.c * s))
    if v.kind == "polar":
        return V("complex", [tidy(x * s) for x in v.c])
    return V(v.kind, [tidy(x * s) for x in v.c])


def mul(a, b):
    if a.kind == "scalar":
        return scale(b, a.c)
    if b.kind == "scalar":
        return scale(a, b.c)
    if a.kind == "matrix" and b.kind == "matrix":
        return V("matrix", (a.c * b.c).applyfunc(tidy))
    if a.kind == "matrix" and b.kind == "point":
        return V("point", list((a.c * sp.Matrix(b.c)).applyfunc(tidy)))
    if a.kind == "matrix" or b.kind == "matrix":
        raise CheckError("cannot multiply %s by %s" % (a.kind, b.kind))
    return from_quat([tidy(x) for x in qmul(as_quat(a), as_quat(b))], result_kind(a, b))


def inverse(v):
    if v.kind == "scalar":
        if exact_zero(v.c):
            raise CheckError("division by zero")
        return S(tidy(1 / v.c))
    if v.kind == "matrix":
        if exact_zero(v.c.det()):
            raise CheckError("singular matrix")
        return V("matrix", v.c.inv().applyfunc(tidy))
    kind = "complex" if v.kind in ("complex", "polar") else "quaternion"
    return from_quat(qinv(as_quat(v)), kind)


def div(a, b):
    if b.kind == "scalar":
        if exact_zero(b.c):
            raise CheckError("division by zero")
        return scale(a, 1 / b.c)
    return mul(a, inverse(b))


def power(v, n):
    if v.kind == "scalar":
        if n < 0 and exact_zero(v.c):
            raise CheckError("division by zero")
        return S(tidy(v.c ** n))
    if n < 0:
        v = inverse(v)
        n = -n
    if v.kind == "matrix":
        r = V("matrix", sp.eye(3))
    else:
        r = S(1)
        if v.kind == "point":
            v = V("quaternion", as_quat(v))
    for _ in range(n):
        r = mul(r, v)
    if r.kind == "scalar" and v.kind != "scalar":  # n == 0
        r = from_quat(as_quat(r), "complex" if v.kind in ("complex", "polar") else "quaternion")
    return r


def modulus(v):
    if v.kind == "scalar":
        return S(sp.Abs(v.c))
    if is_num(v):
        return S(tidy(sp.sqrt(qnorm2(as_quat(v)))))
    raise CheckError("abs takes a number or a point, not a %s" % v.kind)


def arg_of(x, y):
    """Principal argument of x + yi in [0, 2pi), by quadrant, from atan of the exact ratio."""
    sx, sy = sign(x), sign(y)
    if sx == 0 and sy == 0:
        raise CheckError("argument of zero")
    if sx == 0:
        return PI / 2 if sy > 0 else 3 * PI / 2
    t = sp.atan(tidy(y / x))
    if sx > 0:
        return t if sy >= 0 else 2 * PI + t
    return PI + t


def sign(x):
    if exact_zero(x):
        return 0
    v = sp.N(x, DIGITS)
    if not v.is_real:
        raise CheckError("not a real number: %s" % x)
    if abs(v) < EPS:
        raise CheckError("cannot decide the sign of %s (zero to %d digits, not proven)" % (x, DIGITS))
    return 1 if v > 0 else -1


def need(v, kinds, fn):
    if v.kind not in kinds:
        raise CheckError("%s takes %s, not a %s" % (fn, "/".join(kinds), v.kind))


def vec_of(v):
    q = as_quat(v)
    return V("point", q[1:])


def rotor(axis, angle):
    need(axis, ("point",), "rotor")
    need(angle, ("scalar",), "rotor")
    n = tidy(sp.sqrt(sum(x * x for x in axis.c)))
    if exact_zero(n):
        raise CheckError("rotor about a zero axis")
    h = angle.c / 2
    c, s = sp.cos(h), sp.sin(h)
    return V("quaternion", [tidy(c)] + [tidy(s * x / n) for x in axis.c])


def rotate(pt, q):
    need(pt, ("point",), "rotate")
    need(q, ("quaternion", "complex", "scalar"), "rotate")
    qq = as_quat(q)
    r = qmul(qmul(qq, as_quat(pt)), qinv(qq))
    return V("point", [tidy(x) for x in r[1:]])


def rot_matrix(q):
    need(q, ("quaternion", "complex", "scalar"), "matrix")
    cols = []
    for e in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
        cols.append(rotate(V("point", e), q).c)
    return V("matrix", [[cols[j][i] for j in range(3)] for i in range(3)])


def slerp(a, b, t):
    need(t, ("scalar",), "slerp")
    qa, qb = list(as_quat(a)), list(as_quat(b))
    d = tidy(sum(x * y for x, y in zip(qa, qb)))
    if sign(d) < 0:
        qb = [-x for x in qb]
        d = -d
    na = tidy(sp.sqrt(qnorm2(qa)))
    nb = tidy(sp.sqrt(qnorm2(qb)))
    cosw = tidy(d / (na * nb))
    omega = sp.acos(cosw)
    if exact_zero(sp.sin(omega)):
        # the same rotation: the interpolation is constant (for unit rotors)
        return V("quaternion", [tidy(x) for x in qa])
    so = sp.sin(omega)
    ca = sp.sin((1 - t.c) * omega) / so
    cb = sp.sin(t.c * omega) / so
    return V("quaternion", [tidy(ca * x + cb * y) for x, y in zip(qa, qb)])


def call(name, args):
    def arity(*ns):
        if len(args) not in ns:
            raise CheckError("%s takes %s argument(s), got %d" % (name, " or ".join(map(str, ns)), len(args)))
    if name == "conj":
        arity(1)
        v = args[0]
        if v.kind == "scalar":
            return v
        need(v, ("complex", "quaternion", "polar"), "conj")
        return from_quat(qconj(as_quat(v)), "complex" if v.kind in ("complex", "polar") else "quaternion")
    if name == "inv":
        arity(1)
        return inverse(args[0])
    if name == "abs":
        arity(1)
        return modulus(args[0])
    if name in ("normalise", "normalize"):
        arity(1)
        v = args[0]
        m = modulus(v).c
        if exact_zero(m):
            raise CheckError("normalise of zero")
        return scale(v, 1 / m)
    if name == "re":
        arity(1)
        return S(as_quat(args[0])[0])
    if name == "im":
        arity(1)
        need(args[0], ("scalar", "complex", "polar"), "im")
        return S(as_quat(args[0])[1])
    if name == "arg":
        arity(1)
        need(args[0], ("scalar", "complex", "polar"), "arg")
        q = as_quat(args[0])
        return S(arg_of(q[0], q[1]))
    if name == "polar":
        arity(1)
        need(args[0], ("scalar", "complex", "polar"), "polar")
        q = as_quat(args[0])
        return V("polar", q[:2])
    if name == "rotor":
        arity(2)
        return rotor(*args)
    if name == "rotate":
        arity(2, 3)
        if len(args) == 3:
            return rotate(args[0], rotor(args[1], args[2]))
        return rotate(*args)
    if name == "matrix":
        arity(1)
        return rot_matrix(args[0])
    if name == "slerp":
        arity(3)
        return slerp(*args)
    if name == "dot":
        arity(2)
        a, b = args
        if a.kind == "point" and b.kind == "point":
            return S(tidy(sum(x * y for x, y in zip(a.c, b.c))))
        return S(tidy(sum(x * y for x, y in zip(as_quat(a), as_quat(b)))))
    if name == "cross":
        arity(2)
        a, b = args
        need(a, ("point",), "cross")
        need(b, ("point",), "cross")
        (a1, a2, a3), (b1, b2, b3) = a.c, b.c
        return V("point", [tidy(a2 * b3 - a3 * b2), tidy(a3 * b1 - a1 * b3), tidy(a1 * b2 - a2 * b1)])
    if name == "vec":
        arity(1)
        return vec_of(args[0])
    if name in ("cos", "sin", "sqrt"):
        arity(1)
        need(args[0], ("scalar",), name)
        f = {"cos": sp.cos, "sin": sp.sin, "sqrt": sp.sqrt}[name]
        return S(tidy(f(args[0].c)))
    raise CheckError("unknown function %s" % name)


FUNCTIONS = {"conj", "inv", "abs", "normalise", "normalize", "re", "im", "arg", "polar", "rotor",
             "rotate", "matrix", "slerp", "dot", "cross", "vec", "cos", "sin", "sqrt"}
CONSTANTS = {
    "i": V("complex", (0, 1)),
    "j": V("quaternion", (0, 0, 1, 0)),
    "k": V("quaternion", (0, 0, 0, 1)),
    "pi": S(PI),
}

# --------------------------------------------------------------------------------------------
# Parser: hand-written lexer + recursive descent, each rule above its method.


class Tok:
    __slots__ = ("t", "v", "pos")

    def __init__(self, t, v, pos):
        self.t, self.v, self.pos = t, v, pos

    def __repr__(self):
        return "%s:%r" % (self.t, self.v)


UNICODE = {"\u2212": "-", "\u00b7": "*", "\u00d7": "*", "\u03c0": " pi ", "\u221a": " sqrt "}


def lex(text):
    for a, b in UNICODE.items():
        text = text.replace(a, b)
    toks, n, p = [], len(text), 0
    while p < n:
        ch = text[p]
        if ch.isspace():
            p += 1
        elif ch.isdigit() or (ch == "." and p + 1 < n and text[p + 1].isdigit()):
            q = p
            while q < n and (text[q].isdigit() or text[q] == "."):
                q += 1
            lit = text[p:q]
            if lit.count(".") > 1:
                raise CheckError("bad number %r at column %d" % (lit, p + 1))
            toks.append(Tok("num", sp.Rational(lit), p))  # decimals are exact decimals
            p = q
        elif ch.isalpha() or ch == "_":
            q = p
            while q < n and (text[q].isalnum() or text[q] == "_"):
                q += 1
            toks.append(Tok("id", text[p:q], p))
            p = q
        elif ch == "\u00b0":
            toks.append(Tok("id", "deg", p))
            p += 1
        elif ch in "+-*/^(),[]":
            toks.append(Tok(ch, ch, p))
            p += 1
        else:
            raise CheckError("unexpected %r at column %d" % (ch, p + 1))
    toks.append(Tok("end", None, n))
    return toks


class Parser:
    def __init__(self, text, env):
        self.text = text
        self.env = env  # name -> V
        self.toks = self._split_ids(lex(text))
        self.p = 0
        self.depth = 0

    def _split_ids(self, toks):
        """An identifier that is neither a function (before '('), a name, a constant nor 'deg'
        is read as a juxtaposition of known names: 'qr' is q r, 'pq' is p q."""
        out = []
        for idx, t in enumerate(toks):
            if t.t != "id":
                out.append(t)
                continue
            nxt = toks[idx + 1].t if idx + 1 < len(toks) else "end"
            if (t.v in FUNCTIONS and nxt == "(") or t.v in self.env or t.v in CONSTANTS or t.v == "deg":
                out.append(t)
                continue
            pieces = self._segment(t.v)
            if pieces is None:
                raise CheckError("unknown name %r at column %d" % (t.v, t.pos + 1))
            off = t.pos
            for piece in pieces:
                out.append(Tok("id", piece, off))
                off += len(piece)
        return out

    def _segment(self, s):
        names = set(self.env) | set(CONSTANTS)
        memo = {}

        def go(i):
            if i == len(s):
                return []
            if i in memo:
                return memo[i]
            memo[i] = None
            for e in range(len(s), i, -1):  # longest name first
                if s[i:e] in names:
                    rest = go(e)
                    if rest is not None:
                        memo[i] = [s[i:e]] + rest
                        break
            return memo[i]
        return go(0)

    def peek(self):
        return self.toks[self.p]

    def eat(self, t):
        tok = self.peek()
        if tok.t != t:
            raise CheckError("expected %r at column %d of %r" % (t, tok.pos + 1, self.text))
        self.p += 1
        return tok

    def parse(self):
        v = self.expr()
        if self.peek().t != "end":
            raise CheckError("unexpected %r at column %d of %r" % (self.peek().v, self.peek().pos + 1, self.text))
        return v

    # expr := term (('+'|'-') term)*
    def expr(self):
        self.depth += 1
        if self.depth > 64:
            raise CheckError("expression too deep")
        v = self.term()
        while self.peek().t in "+-":
            op = self.eat(self.peek().t).t
            w = self.term()
            v = add(v, w, 1 if op == "+" else -1)
        self.depth -= 1
        return v

    def starts_factor(self):
        t = self.peek().t
        return t in ("num", "id", "(", "[")

    # term := unary (('*' | '/' | juxtaposition) unary)*      left to right: a/b c = (a/b) c
    def term(self):
        v = self.unary()
        while True:
            t = self.peek().t
            if t == "*":
                self.eat("*")
                v = mul(v, self.unary())
            elif t == "/":
                self.eat("/")
                v = div(v, self.unary())
            elif self.starts_factor():
                v = mul(v, self.power())
            else:
                return v

    # unary := ('-' | '+') unary | power
    def unary(self):
        t = self.peek().t
        if t == "-":
            self.eat("-")
            return scale(self.unary(), -1)
        if t == "+":
            self.eat("+")
            return self.unary()
        return self.power()

    # power := postfix ('^' exponent)?      exponent := ('-'|'+')? postfix, an integer
    def power(self):
        base = self.postfix()
        if self.peek().t == "^":
            self.eat("^")
            neg = False
            while self.peek().t in "+-":
                if self.eat(self.peek().t).t == "-":
                    neg = not neg
            e = self.postfix()
            if e.kind != "scalar" or not sp.sympify(e.c).is_integer:
                raise CheckError("exponent is not an integer: %r" % (e,))
            n = int(e.c)
            return power(base, -n if neg else n)
        return base

    # postfix := primary ('deg')?
    def postfix(self):
        v = self.primary()
        if self.peek().t == "id" and self.peek().v == "deg":
            self.eat("id")
            v = scale(v, PI / 180)
        return v

    # primary := number | name | constant | function '(' args ')' | '(' expr (',' expr)* ')'
    #          | '[' ... ']' (a matrix [[..],[..],[..]] or a tuple)
    def primary(self):
        tok = self.peek()
        if tok.t == "num":
            self.eat("num")
            return S(tok.v)
        if tok.t == "id":
            self.eat("id")
            name = tok.v
            if name in FUNCTIONS and self.peek().t == "(" and name not in self.env:
                self.eat("(")
                args = [self.expr()]
                while self.peek().t == ",":
                    self.eat(",")
                    args.append(self.expr())
                self.eat(")")
                return call(name, args)
            if name in self.env:
                return self.env[name]
            if name in CONSTANTS:
                return CONSTANTS[name]
            raise CheckError("unknown name %r at column %d" % (name, tok.pos + 1))
        if tok.t == "[" and self.toks[self.p + 1].t == "[":
            self.eat("[")
            rows = [self.row()]
            while self.peek().t == ",":
                self.eat(",")
                rows.append(self.row())
            self.eat("]")
            if len(rows) != 3 or any(len(r) != 3 for r in rows):
                raise CheckError("a matrix must be 3x3 (column %d)" % (tok.pos + 1))
            return V("matrix", rows)
        if tok.t in "([":
            close = ")" if tok.t == "(" else "]"
            self.eat(tok.t)
            items = self.items(close)
            if len(items) == 1 and tok.t == "(":
                return items[0]
            cs = self.reals(items, tok)
            if len(cs) == 3:
                return V("point", cs)
            if len(cs) == 4:
                return V("quaternion", cs)
            raise CheckError("a tuple has 3 (point) or 4 (quaternion) entries (column %d)" % (tok.pos + 1))
        raise CheckError("unexpected %r at column %d of %r" % (tok.v, tok.pos + 1, self.text))

    def items(self, close):
        items = [self.expr()]
        while self.peek().t == ",":
            self.eat(",")
            items.append(self.expr())
        self.eat(close)
        return items

    # row := '[' expr ',' expr ',' expr ']'      (a matrix row)
    def row(self):
        tok = self.eat("[")
        return self.reals(self.items("]"), tok)

    def reals(self, items, tok):
        if not all(it.kind == "scalar" for it in items):
            raise CheckError("tuple entries must be real scalars (column %d)" % (tok.pos + 1))
        return [it.c for it in items]


def evaluate(text, env):
    return Parser(text, env).parse()



# --------------------------------------------------------------------------------------------
# Exact comparison

X = sp.Symbol("x")


class _Timeout(Exception):
    pass


def _alarm(signum, frame):
    raise _Timeout()


def bounded(f, *args, seconds=4.0):
    """f(*args), or None when it raises or takes longer than `seconds` (a simplifier that gives
    up only fails to prove; it never proves)."""
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return f(*args)
    except _Timeout:
        return None
    except Exception:  # noqa: BLE001
        return None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def _rat_gcd(values):
    g = sp.Integer(0)
    for v in values:
        g = sp.Rational(sp.igcd(g.p * v.q, v.p * g.q), g.q * v.q) if g != 0 else abs(v)
    return g


def trig_reduced(e):
    """Write every cos(m b), sin(m b) in e (b the gcd of the angles: a rational multiple of pi,
    or a plain rational) as (Z^m +- Z^-m)/(2 or 2i) with Z = e^(i b), reduce Z^q = (-1)^p for
    b = (p/q) pi, and return the coefficients of the powers of Z (None if e has other trig).
    All coefficients zero proves e = 0 (the converse need not hold)."""
    atoms = e.atoms(sp.cos, sp.sin)
    if not atoms:
        return None
    groups = {}
    for at in atoms:
        arg = at.args[0]
        c = arg / PI
        if c.is_Rational:
            groups.setdefault("pi", {})[at] = c
        elif arg.is_Rational:
            groups.setdefault("one", {})[at] = arg
        else:
            return None
    subs, syms = {}, {}
    for gname, members in groups.items():
        base = _rat_gcd(list(members.values()))
        z = sp.Symbol("Z_" + gname)
        syms[z] = base if gname == "pi" else None
        for at, c in members.items():
            m = int(c / base)
            if isinstance(at, sp.cos):
                subs[at] = (z ** m + z ** -m) / 2
            else:
                subs[at] = (z ** m - z ** -m) / (2 * sp.I)
    poly = sp.expand(e.xreplace(subs))
    coeffs = {}
    for term in sp.Add.make_args(poly):
        powers = term.as_powers_dict()
        key, factor = [], sp.Integer(1)
        for z, base in syms.items():
            n = int(powers.get(z, 0))
            if base is not None:
                q, p = base.q, base.p
                k, r = divmod(n, q)
                factor *= (-1) ** (p * k)
                n = r
            key.append(n)
        coeff = term.xreplace({z: 1 for z in syms})
        coeffs[tuple(key)] = coeffs.get(tuple(key), 0) + factor * coeff
    return list(coeffs.values())


PROOFS = {}  # how each proven equality was proven (for --stats)


def proved(how):
    PROOFS[how] = PROOFS.get(how, 0) + 1
    return True


def exact_zero(d):
    """True only when d is proven to be exactly 0."""
    d = sp.sympify(d)
    if d == 0:
        return proved("structural")
    e = sp.expand(d)
    if e == 0:
        return proved("expand")
    try:
        v = sp.N(e, DIGITS)
        if v.is_Number and abs(v) > EPS:
            return False
        if v.is_Add and abs(v) > EPS:  # a complex number a + b i
            return False
    except (TypeError, ValueError):
        pass
    for f in (sp.radsimp, sp.sqrtdenest):
        r = bounded(f, e)
        if r is not None and sp.expand(r) == 0:
            return proved(f.__name__)
    if e.has(sp.cos, sp.sin):
        coeffs = bounded(trig_reduced, e, seconds=10)
        if coeffs is not None and all(exact_zero(c) for c in coeffs):
            return proved("trig-reduced")
    if not e.has(sp.atan, sp.acos, sp.asin):
        r = bounded(sp.minimal_polynomial, e, X)
        if r is not None and r == X:
            return proved("minimal_polynomial")
    r = bounded(sp.simplify, e)
    if r is not None and r == 0:
        return proved("simplify")
    return False


def numeric_zero(d):
    try:
        v = sp.N(sp.sympify(d), DIGITS)
        return abs(v) < EPS
    except (TypeError, ValueError):
        return False


def equal(a, b):
    """'equal' (proven), 'different' (numerically), or 'unproven'."""
    d = sp.sympify(a) - sp.sympify(b)
    if not numeric_zero(d):
        return "different"
    if exact_zero(d):
        return "equal"
    # an angle (with atan): equal tan, and a difference below pi, prove equality
    if d.has(sp.atan):
        for f in (sp.tan,):
            try:
                if exact_zero(sp.expand_trig(f(sp.sympify(a))) - sp.expand_trig(f(sp.sympify(b)))):
                    return "equal"
            except Exception:  # noqa: BLE001
                pass
    return "unproven"


def equal_mod_2pi(a, b):
    """Angles equal modulo 2pi: numerically (a-b)/(2pi) an integer, and exactly equal tan (or
    equal cos and sin)."""
    a, b = sp.sympify(a), sp.sympify(b)
    n = sp.N((a - b) / (2 * PI), DIGITS)
    if abs(n - round(n)) > EPS:
        return "different"
    if exact_zero(a - b - 2 * PI * int(round(n))):
        return "equal"
    if abs(sp.N(sp.cos(b), DIGITS)) > sp.Rational(1, 10**6):  # tan is defined: a = b + m pi
        if exact_zero(sp.expand_trig(sp.tan(a)) - sp.expand_trig(sp.tan(b))):
            return "equal"
    for f in (sp.cos, sp.sin):
        if not exact_zero(sp.expand_trig(f(a)) - sp.expand_trig(f(b))):
            return "unproven"
    return "equal"


def atan_form_problem(text, k):
    """The contract writes atan(...) only for an angle that is no rational multiple of pi: if
    this component is proven to be p/q pi, say so."""
    if "atan" not in text:
        return None
    v = sp.N(k / PI, DIGITS)
    if not v.is_real:
        return None
    r = Fraction(str(v)).limit_denominator(720)
    r = sp.Rational(r.numerator, r.denominator)
    if abs(v - r) > EPS:
        return None
    if equal(k, r * PI) == "equal":
        return "%s is exactly %s, a rational multiple of pi; the key should say so" % (text, r * PI)
    return None


KEY_LOCALS = {"pi": PI, "sqrt": sp.sqrt, "atan": sp.atan, "cos": sp.cos, "sin": sp.sin,
              "tan": sp.tan, "acos": sp.acos, "asin": sp.asin}


def parse_key_component(text):
    if not isinstance(text, str) or not text.strip():
        raise CheckError("component is not a non-empty string: %r" % (text,))
    if any(c.isdigit() for c in text) and "." in text:
        raise CheckError("component %r is a decimal, not exact" % text)
    for ch in text:
        if not (ch.isalnum() or ch in " +-*/^()_"):
            raise CheckError("component %r has %r, not plain CAS syntax" % (text, ch))
    try:
        e = parse_expr(text, local_dict=dict(KEY_LOCALS), global_dict={"Integer": sp.Integer,
                       "Rational": sp.Rational, "Symbol": sp.Symbol, "Float": sp.Float},
                       transformations=standard_transformations + (convert_xor,), evaluate=True)
    except Exception as exc:  # noqa: BLE001
        raise CheckError("component %r is not plain CAS syntax (%s)" % (text, exc))
    if e.free_symbols:
        raise CheckError("component %r has unknown names %s" % (text, sorted(map(str, e.free_symbols))))
    return e


def answer_components(v):
    """The components the key should hold for my value v, in v's own kind."""
    if v.kind == "scalar":
        return "scalar", [v.c]
    if v.kind == "polar":
        x, y = v.c
        return "polar", [tidy(sp.sqrt(sp.expand(x * x + y * y))), arg_of(x, y)]
    if v.kind == "matrix":
        return "matrix", list(v.c)
    return v.kind, list(v.c)


def convert(v, kind):
    """My value v written in the key's kind, when that loses nothing (else None)."""
    if v.kind == kind:
        return answer_components(v)[1]
    if kind == "matrix" or v.kind == "matrix":
        return None
    if kind == "polar":
        if v.kind in ("scalar", "complex"):
            return answer_components(V("polar", as_quat(v)[:2]))[1]
        return None
    if v.kind == "polar":
        v = V("complex", v.c)
    q = as_quat(v)
    if kind == "scalar":
        return [q[0]] if all(exact_zero(x) for x in q[1:]) else None
    if kind == "complex":
        return list(q[:2]) if all(exact_zero(x) for x in q[2:]) else None
    if kind == "quaternion":
        return list(q)
    if kind == "point":
        return list(q[1:]) if exact_zero(q[0]) else None
    return None


COMPARED = {}
NCOMP = {"scalar": 1, "complex": 2, "polar": 2, "quaternion": 4, "point": 3, "matrix": 9}

# --------------------------------------------------------------------------------------------
# Draw rules (what a drawn param promises)


def check_draw(g, v, text):
    """Problems with a drawn value v (text) against its given g, as strings."""
    d = g.get("draw")
    probs = []
    if d == "quaternion":
        lo, hi = g.get("range", [None, None])
        if v.kind not in ("quaternion", "complex", "scalar"):
            return ["drawn quaternion %r is a %s" % (text, v.kind)]
        q = as_quat(v)
        if all(exact_zero(x) for x in q):
            probs.append("drawn quaternion %r is zero" % text)
        for x in q:
            if not (x.is_integer and (lo is None or lo <= x <= hi)):
                probs.append("drawn quaternion %r: component %s is not an integer in %s" % (text, x, [lo, hi]))
    elif d == "complex":
        lo, hi = g.get("range", [None, None])
        if v.kind not in ("complex", "scalar"):
            return ["drawn complex %r is a %s" % (text, v.kind)]
        q = as_quat(v)
        if all(exact_zero(x) for x in q[:2]):
            probs.append("drawn complex %r is zero" % text)
        for x in q[:2]:
            if not (x.is_integer and (lo is None or lo <= x <= hi)):
                probs.append("drawn complex %r: %s is not an integer in %s" % (text, x, [lo, hi]))
        if g.get("on_axis") is False and (exact_zero(q[0]) or exact_zero(q[1])):
            probs.append("drawn complex %r lies on an axis (on_axis: false)" % text)
    elif d == "integer":
        lo, hi = (g.get("range") or [g.get("from"), g.get("to")])[:2]
        if v.kind != "scalar" or not v.c.is_integer or (lo is not None and v.c < lo) or (hi is not None and v.c > hi):
            probs.append("drawn integer %r not an integer in [%s, %s]" % (text, lo, hi))
    elif d == "angle":
        if v.kind != "scalar":
            return ["drawn angle %r is a %s" % (text, v.kind)]
        choices = g.get("angles", g.get("from"))
        if isinstance(choices, list):
            ok = False
            for c in choices:
                try:
                    cv = evaluate(str(c), {})
                except CheckError:
                    continue
                if cv.kind == "scalar" and exact_zero(cv.c - v.c):
                    ok = True
                    break
            if not ok:
                probs.append("drawn angle %r is not one of %s" % (text, choices))
    elif d == "axis":
        if v.kind != "point":
            return ["drawn axis %r is a %s" % (text, v.kind)]
        # "normalisation stays exact" allows (1,1,1)/sqrt(3): only a zero axis is wrong here
        if exact_zero(tidy(sum(x * x for x in v.c))):
            probs.append("drawn axis %r is zero" % text)
    return probs

def draw_choices(g):
    """How many values a draw can take (None when unbounded or unknown)."""
    d = g.get("draw")
    if d == "integer":
        # docs/EXERCISES.md: "An integer draw is made once for the exercise, from the seed
        # alone, as complex.power's n" -- the same in every variant by design
        return None
    if d == "angle":
        a = g.get("angles", g.get("from"))
        return len(a) if isinstance(a, list) else None
    if d in ("quaternion", "complex"):
        lo, hi = (g.get("range") or [0, 0])[:2]
        return (hi - lo + 1) ** 2 - 1 if isinstance(lo, int) and isinstance(hi, int) else None
    return None


def constant_draws(path, seen):
    """'Each variant draws its own random parameters': a draw with at least 3 possible values
    that is the same in 8 or more variants has a chance below (1/3)^7 < 0.05% of being luck.
    A warning, not a failure (the answers may still all be right)."""
    out = []
    for qid, rows in seen.items():
        if len(rows) < 8:
            continue
        for g in rows[0][0].get("given") or []:
            name, n = g.get("name"), draw_choices(g)
            if g.get("draw") in (None, "fixed") or not n or n < 3:
                continue
            values = {str(p.get(name)) for _, p in rows}
            if len(values) == 1:
                out.append("DRAW %s question %s: %s (%s, %d possible values) is %s in all %d variants"
                           % (path, qid, name, g.get("draw"), n, values.pop(), len(rows)))
    return out


# --------------------------------------------------------------------------------------------
# Driver


class Report:
    def __init__(self):
        self.questions = 0
        self.answers = 0
        self.failures = []
        self.notes = []
        self.form = []  # the key's value is right but not in the promised form
        self.draws = []  # a draw that never varies over many variants

    def fail(self, where, msg):
        self.failures.append("MISMATCH %s: %s" % (where, msg))


def check_question(path, variant, q, rep):
    qid = q.get("id")
    params = q.get("params") or {}
    definition = q.get("definition") or {}
    parts = definition.get("parts")
    where0 = "%s variant %s question %s" % (path, variant, qid)
    if not isinstance(parts, list) or not parts:
        rep.fail(where0, "no definition.parts")
        return
    rep.questions += 1
    ptxt = json.dumps(params, ensure_ascii=False, sort_keys=True)

    env = {}
    for name, text in params.items():
        try:
            env[name] = evaluate(str(text), {})
        except CheckError as e:
            rep.fail(where0, "param %s = %r unreadable: %s; params %s" % (name, text, e, ptxt))
            return
    for g in definition.get("given") or []:
        name = g.get("name")
        if name not in params:
            rep.fail(where0, "given %r missing from params %s" % (name, ptxt))
            continue
        if g.get("draw") == "fixed":
            if str(g.get("value")) != str(params[name]):
                rep.fail(where0, "fixed given %s = %r but params say %r" % (name, g.get("value"), params[name]))
        else:
            for pr in check_draw(g, env[name], params[name]):
                rep.fail(where0, pr + "; params %s" % ptxt)

    for pid, text in parts:
        label = qid if pid == "" else "%s.%s" % (qid, pid)
        where = "%s variant %s %s [%s]" % (path, variant, label, text)
        ans = q.get("answer") if pid == "" else (q.get("parts") or {}).get(pid)
        if not isinstance(ans, dict):
            rep.fail(where, "the key has no answer for this part")
            continue
        try:
            mine = evaluate(text, env)
        except CheckError as e:
            rep.fail(where, "could not evaluate: %s; params %s" % (e, ptxt))
            continue
        if pid != "":
            env[pid] = mine
        kind = ans.get("kind")
        comps = ans.get("components")
        if kind not in NCOMP or not isinstance(comps, list) or len(comps) != NCOMP[kind]:
            rep.fail(where, "bad answer kind/components %r %r" % (kind, comps))
            continue
        try:
            keyvals = [parse_key_component(c) for c in comps]
        except CheckError as e:
            rep.fail(where, "%s; params %s" % (e, ptxt))
            continue
        if mine.kind != kind and not (mine.kind == "matrix" and kind == "matrix"):
            rep.notes.append("note %s: key kind %s, mine %s" % (where, kind, mine.kind))
        mycomps = convert(mine, kind)
        if mycomps is None:
            rep.fail(where, "key kind %s but the value is a %s %s; params %s"
                     % (kind, mine.kind, [str(c) for c in answer_components(mine)[1]], ptxt))
            continue
        for idx, k in enumerate(keyvals):
            if kind in ("scalar", "polar"):
                fp = atan_form_problem(comps[idx], k)
                if fp:
                    rep.form.append("FORM %s: component %d: %s; params %s" % (where, idx, fp, ptxt))
        bad = []
        for idx, (m, k) in enumerate(zip(mycomps, keyvals)):
            rep.answers += 1
            if kind == "polar" and idx == 1:
                verdict = equal_mod_2pi(m, k)
                kv = sp.N(k, DIGITS)
                if verdict == "equal" and not (kv >= -EPS and kv < 2 * PI - EPS):
                    bad.append("theta %s is not principal in [0, 2pi) (mine %s)" % (comps[idx], m))
                    continue
            else:
                verdict = equal(m, k)
            COMPARED[verdict] = COMPARED.get(verdict, 0) + 1
            if verdict != "equal":
                bad.append("component %d: key %s, mine %s (%s; numerically key %s, mine %s)"
                           % (idx, comps[idx], sp.sstr(m), verdict,
                              sp.N(k, 15), sp.N(m, 15)))
        if bad:
            rep.fail(where, "; ".join(bad) + "; params %s" % ptxt)
        # later parts must see the key's own value only through their names: I use mine


# The judge's own self-test: worked examples from the lecture notes (seed/quaternions-and-rotations)
# and identities, each (expression, names, expected kind, expected components).
SELFTEST = [
    ("(2+3i+k)(4+2i+3j)", {}, "quaternion", ["2", "13", "8", "13"]),
    ("p q", {"p": "1-2i+j+3k", "q": "0+2i-j+4k"}, "quaternion", ["-7", "9", "13", "4"]),
    ("pq", {"p": "1-2i+j+3k", "q": "0+2i-j+4k"}, "quaternion", ["-7", "9", "13", "4"]),
    ("2 q1 - 4 q2", {"q1": "2+i+3j", "q2": "-1+4i-2j+k"}, "quaternion", ["8", "-14", "14", "-4"]),
    ("inv(q)", {"q": "2-3i+j+4k"}, "quaternion", ["1/15", "1/10", "-1/30", "-2/15"]),
    ("q q^-1", {"q": "2-3i+j+4k"}, "quaternion", ["1", "0", "0", "0"]),
    ("q^(-2) q^2", {"q": "2-3i+j+4k"}, "quaternion", ["1", "0", "0", "0"]),
    ("i j k", {}, "quaternion", ["-1", "0", "0", "0"]),
    ("i^2", {}, "complex", ["-1", "0"]),
    ("-z^2", {"z": "1+i"}, "complex", ["0", "-2"]),
    ("(1+i) i", {}, "complex", ["-1", "1"]),
    ("(6+6i)/(6-4i)", {}, "complex", ["3/13", "15/13"]),
    ("polar(3+3i)", {}, "polar", ["3*sqrt(2)", "pi/4"]),
    ("polar(2+2sqrt(3)i)", {}, "polar", ["4", "pi/3"]),
    ("polar(-sqrt(6)-sqrt(2)i)", {}, "polar", ["2*sqrt(2)", "7*pi/6"]),
    ("polar(z)", {"z": "3-6i"}, "polar", ["3*sqrt(5)", "2*pi - atan(2)"]),
    ("arg(-1)", {}, "scalar", ["pi"]),
    ("abs(3+4i)", {}, "scalar", ["5"]),
    ("abs((1,2,2))", {}, "scalar", ["3"]),
    ("rotor(u, t)", {"u": "(1,1,1)", "t": "120deg"}, "quaternion", ["1/2", "1/2", "1/2", "1/2"]),
    ("rotate(r, u, t)", {"r": "(1,2,3)", "u": "(1,1,1)", "t": "120deg"}, "point", ["3", "1", "2"]),
    ("rotate(r, rotor((0,0,1), pi/2))", {"r": "(1,2,3)"}, "point", ["-2", "1", "3"]),
    ("rotate((1,-1,0), (0,0,1), 60deg)", {}, "point", ["1/2+sqrt(3)/2", "sqrt(3)/2-1/2", "0"]),
    ("matrix(rotor((0,0,1), 90deg))", {}, "matrix", ["0", "-1", "0", "1", "0", "0", "0", "0", "1"]),
    ("matrix(2 rotor((1,0,0), 2pi/3))", {}, "matrix",
     ["1", "0", "0", "0", "-1/2", "-sqrt(3)/2", "0", "sqrt(3)/2", "-1/2"]),
    ("slerp(1, rotor((0,0,1), 90deg), 1/2)", {}, "quaternion", ["cos(pi/8)", "0", "0", "sin(pi/8)"]),
    ("slerp(1, -rotor((0,0,1), 90deg), 1/2)", {}, "quaternion", ["cos(pi/8)", "0", "0", "sin(pi/8)"]),
    ("dot(a, b) + abs(cross(a, b))", {"a": "(1,0,0)", "b": "(0,2,0)"}, "scalar", ["2"]),
    ("vec(2+3i-j+4k)", {}, "point", ["3", "-1", "4"]),
    ("normalise(q)", {"q": "1+i+j+k"}, "quaternion", ["1/2", "1/2", "1/2", "1/2"]),
    ("re(z) + im(z) + 0.25", {"z": "2 - 5i"}, "scalar", ["-11/4"]),
    ("1/30 (2+3i-j-4k)", {}, "quaternion", ["1/15", "1/10", "-1/30", "-2/15"]),
    ("cos(t)^2 + sin(t)^2", {"t": "20deg"}, "scalar", ["1"]),
    ("[[1,2,3],[0,1,0],[0,0,1]] [[1,-2,0],[0,1,0],[0,0,1]]", {}, "matrix",
     ["1", "0", "3", "0", "1", "0", "0", "0", "1"]),
]


def selftest():
    bad = 0
    for text, names, kind, comps in SELFTEST:
        try:
            env = {n: evaluate(t, {}) for n, t in names.items()}
            v = evaluate(text, env)
            mine = convert(v, kind)
            want = [parse_key_component(c) for c in comps]
            if mine is None:
                raise CheckError("kind %s, wanted %s" % (v.kind, kind))
            for idx, (m, w) in enumerate(zip(mine, want)):
                ok = equal_mod_2pi(m, w) if kind == "polar" and idx == 1 else equal(m, w)
                if ok != "equal":
                    raise CheckError("component %d: %s, wanted %s (%s)" % (idx, m, w, ok))
        except CheckError as e:
            bad += 1
            print("cas_check selftest: %s: %s" % (text, e))
    # and the judge can say "different"
    for a, b in (("1/2", "sqrt(3)/2"), ("pi - atan(11/2)", "atan(11/2)"), ("80*sqrt(5)", "81*sqrt(5)")):
        if equal(parse_key_component(a), parse_key_component(b)) == "equal":
            bad += 1
            print("cas_check selftest: %s judged equal to %s" % (a, b))
    print("cas_check selftest: %d of %d examples %s" % (len(SELFTEST) - bad, len(SELFTEST), "agree" if not bad else "FAILED"))
    return 1 if bad else 0


def main(argv):
    if len(argv) == 2 and argv[1] == "--selftest":
        return selftest()
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    stats = "--stats" in argv
    strict_form = "--strict-form" in argv
    argv = [a for a in argv if a not in ("--stats", "--strict-form")]
    rep = Report()
    for path in argv[1:]:
        try:
            with open(path, encoding="utf-8") as f:
                key = json.load(f)
        except (OSError, ValueError) as e:
            print("cas_check: %s: unreadable key: %s" % (path, e), file=sys.stderr)
            return 2
        seen = {}  # question id -> [(definition, params)] over the variants
        for var in key.get("variants") or []:
            for q in var.get("questions") or []:
                if str(q.get("family", "")).startswith("expression:"):
                    check_question(path, var.get("variant"), q, rep)
                    seen.setdefault(q.get("id"), []).append((q.get("definition") or {}, q.get("params") or {}))
        rep.draws += constant_draws(path, seen)
    for n in rep.notes:
        print(n)
    if stats:
        print("cas_check stats: verdicts %s; zero proofs by %s" % (COMPARED, PROOFS))
    for line in rep.form + rep.draws:
        print(line)
    if strict_form:
        rep.failures += rep.form
    for line in rep.failures:
        print(line)
    if rep.questions == 0:
        print("cas_check: FAIL: no expression questions found in %s" % " ".join(argv[1:]))
        return 1
    if rep.failures:
        print("cas_check: FAIL: %d mismatch(es); %d answers of %d questions checked"
              % (len(rep.failures), rep.answers, rep.questions))
        return 1
    print("cas_check: %d answers of %d questions agree%s" % (rep.answers, rep.questions,
          " (%d FORM warning(s): right value, not the promised form)" % len(rep.form) if rep.form else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
