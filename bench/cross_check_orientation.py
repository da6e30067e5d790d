#!/usr/bin/env python3
"""Cross-check the orientation families' exact keys against SymPy, an independent CAS.

For rotation.axis_angle, rotation.slerp, rotation.from_matrix, rotation.euler,
rotation.gimbal and complex.roots this takes (a) hand-picked, notes-style cases with their
edge cases (run through `hamilton solve … --json`) and (b) the random draws of a generated
sheet (`hamilton generate` of a spec listing each family without parameters, read back from
key.json), and checks each answer against what SymPy computes from the parameters alone,
with its own quaternion arithmetic and matrix formulas:

- axis_angle: |n| = 1, θ in [0, π], and cos(θ/2) + sin(θ/2) n = ±q;
- slerp: sin((1−t)Ω)/sin Ω q₁ + sin(tΩ)/sin Ω q₂, Ω = acos(q₁·q₂), q₂ → −q₂ when q₁·q₂ < 0;
- from_matrix: w ≥ 0, |q| = 1 and the matrix of q equals the given matrix;
- euler: the matrix of q equals R_z(yaw) R_y(pitch) R_x(roll), and q = ±q_z q_y q_x;
- gimbal: φ' in (−π, π], φ' ≡ yaw − roll (mod 2π), and q_z(yaw) q_y(90°) q_x(roll) = ±q_z(φ') q_y(90°);
- roots: parts k0 … k{n−1}, w_k^n = z and w_k = r^(1/n) cis((θ + 2πk)/n), θ = arg z in [0, 2π).

Equality is proved exactly (expansion, the minimal polynomial of the difference, simplify,
`.equals`); what none of them proves within its time limit but agrees to 60 digits is
counted as "60-digit only". Inequalities (w ≥ 0, θ in [0, π]) are decided by an exact
equality at the boundary or by the sign of a 60-digit evaluation. The house style of every
answer component is checked too: no float, no cos/sin raised to a power, no trig in a
denominator, no radical in a denominator (docs/HOUSE-STYLE.md).

    python3 bench/cross_check_orientation.py [build/hamilton]
Prints one line per failing case and a per-family summary; exit status 1 if any case
disagrees or breaks the style. Not a test: it needs SymPy (and takes a minute or two).
"""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

import sympy as sp

sys.dont_write_bytecode = True          # no bench/__pycache__ left behind by the import below
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cross_check_sympy import vec  # noqa: E402  (the rotation cross-check's axis reader)
from cross_check_sympy import angle_of as _angle_of  # noqa: E402

HAMILTON = sys.argv[1] if len(sys.argv) > 1 else "build/hamilton"
FAMILIES = ["rotation.axis_angle", "rotation.slerp", "rotation.from_matrix", "rotation.euler",
            "rotation.gimbal", "complex.roots"]
VARIANTS = 80          # random draws per family (complex.roots has only 30 distinct exercises)
SEED = 4711
PROOF_SECONDS = 8      # time limit of one proof method on one difference
X = sp.Symbol("x")


# ---------------------------------------------------------------------------------------------
# running hamilton (the binary may be relinked under us: retry then)

def run(args):
    for attempt in range(6):
        try:
            p = subprocess.run([HAMILTON] + args, capture_output=True, text=True, timeout=120)
        except OSError:                                # ETXTBSY / ENOENT while relinking
            time.sleep(30)
            continue
        if p.returncode in (0, 2) or attempt == 5:
            return p
        time.sleep(30)                                 # crashed or half-written binary
    return p


def solve(family, params):
    p = run(["solve", family] + [f"{k}={v}" for k, v in params.items()] + ["--json"])
    if p.returncode != 0:
        return None, (p.stderr.strip() or p.stdout.strip())
    return json.loads(p.stdout), None


def random_draws():
    spec = [f"title: orientation cross-check\nseed: {SEED}\nvariants: {VARIANTS}\nexercises:"]
    for f in FAMILIES:
        spec.append(f"  - id: {f.replace('.', '_')}\n    family: {f}")
    with tempfile.TemporaryDirectory(prefix="xcheck-orientation-") as tmp:
        with open(os.path.join(tmp, "spec.yaml"), "w") as fh:
            fh.write("\n".join(spec) + "\n")
        out = os.path.join(tmp, "out")
        p = run(["generate", os.path.join(tmp, "spec.yaml"), "--out", out])
        if p.returncode != 0:
            sys.exit(f"hamilton generate failed: {p.stderr.strip()}")
        with open(os.path.join(out, "key.json")) as fh:
            key = json.load(fh)
    return [q for v in key["variants"] for q in v["questions"]]


# ---------------------------------------------------------------------------------------------
# reading parameters and components

def angle_of(text):
    text = text.strip().replace("°", "deg").replace(" ", "")
    return _angle_of(text)


def implicit_products(text):
    text = re.sub(r"(\d)\s*(?=[A-Za-z(√])", r"\1*", text)
    return re.sub(r"\)\s*(?=[A-Za-z0-9(])", ")*", text)


def quaternion_of(text):
    """'-sqrt(2)/2 - (3*sqrt(2)/14)i + (1/2)k' (or a complex number with i) as (w, x, y, z)."""
    t = text.replace("^", "**").replace("−", "-").replace("√", "sqrt")
    out, last = [], 0
    for m in re.finditer(r"(?<![A-Za-z_])([ijk])(?![A-Za-z_(])", t):
        before = t[last:m.start()]
        out.append(before)
        prev = "".join(out).rstrip()
        out.append(("*" if prev and (prev[-1] == ")" or prev[-1].isdigit()) else "") + "Q" + m.group(1))
        last = m.end()
    out.append(t[last:])
    t = implicit_products("".join(out).replace("**", "^")).replace("^", "**")
    qi, qj, qk = sp.symbols("Qi Qj Qk")
    e = sp.expand(sp.sympify(t, locals={"Qi": qi, "Qj": qj, "Qk": qk, "pi": sp.pi}))
    return (e.subs({qi: 0, qj: 0, qk: 0}), e.coeff(qi), e.coeff(qj), e.coeff(qk))


def complex_of(text):
    w, x, _, _ = quaternion_of(text)
    return w + sp.I * x


def matrix_of(text):
    rows = sp.sympify(text.replace("^", "**"), locals={"pi": sp.pi})
    return sp.Matrix(rows)


def parse(component):
    return sp.sympify(component.replace("^", "**"),
                      locals={"pi": sp.pi, "acos": sp.acos, "asin": sp.asin, "atan": sp.atan})


def hamilton_text(e):
    """A SymPy value in hamilton's parameter notation."""
    return str(e).replace("**", "^")


# ---------------------------------------------------------------------------------------------
# the style rules

TRIG = re.compile(r"(?<![A-Za-z])(cos|sin|tan)\s*\(")
FLOAT = re.compile(r"\d\.\d|\d\.(?!\d)|(?<![\w)])\.\d|\d[eE][-+]?\d")


def closing(text, i):
    """index of the parenthesis closing the one at text[i]"""
    depth = 0
    for j in range(i, len(text)):
        depth += {"(": 1, ")": -1}.get(text[j], 0)
        if depth == 0:
            return j
    return len(text) - 1


def style_problems(c):
    problems = []
    if FLOAT.search(c) or parse(c).atoms(sp.Float):
        problems.append("a float")
    for i, ch in enumerate(c):
        if ch == "(":
            j = closing(c, i)
            after = c[j + 1:].lstrip()
            if (after.startswith("^") or after.startswith("**")) and TRIG.search(c[max(0, i - 4):j + 1]):
                problems.append("cos/sin raised to a power")
        elif ch == "/":
            k = i + 1
            while k < len(c) and c[k] == " ":
                k += 1
            if k < len(c) and c[k] == "(":
                e = closing(c, k) + 1
            else:
                m = re.match(r"[A-Za-z_]\w*|\d+", c[k:])
                e = k + (m.end() if m else 0)
                if m and e < len(c) and c[e] == "(":
                    e = closing(c, e) + 1
            m = re.match(r"\s*\^\s*(\(|-?\w+)", c[e:])          # a power of the divisor
            if m:
                e = closing(c, e + m.end() - 1) + 1 if m.group(1) == "(" else e + m.end()
            operand = c[k:e]
            if TRIG.search(operand):
                problems.append("trig in a denominator")
            if re.search(r"sqrt\(|\^\s*\(\s*-?\d+\s*/\s*\d+\s*\)", operand):
                problems.append("a radical in a denominator")
    if re.search(r"\^\s*\(?\s*-", c) and TRIG.search(c):
        problems.append("trig under a negative power")
    return sorted(set(problems))


# ---------------------------------------------------------------------------------------------
# proofs

class ProofTimeout(BaseException):   # not an Exception: SymPy's `except Exception` won't eat it
    pass


def _alarm(signum, frame):
    raise ProofTimeout()


signal.signal(signal.SIGALRM, _alarm)


def limited(fn, seconds=PROOF_SECONDS):
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return fn()
    except ProofTimeout:
        return None
    except Exception:
        return None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def _primes_of_sqrt(n):
    """n = s^2 m with m squarefree: (s, the primes of m)"""
    s, primes = 1, []
    for prime, e in sp.factorint(n).items():
        s *= prime ** (e // 2)
        if e % 2:
            primes.append(prime)
    return s, primes


def cyclotomic_zero(d):
    """Decide d = 0 exactly for d in Q(cos, sin of rational multiples of π, square roots of
    integers): write everything as a polynomial in ζ = e^(iπ/M) (√p by its Gauss sum) and
    reduce it modulo the cyclotomic polynomial Φ_2M. True/False, or None outside that field."""
    trig = d.atoms(sp.cos, sp.sin, sp.tan)
    roots = [a for a in d.atoms(sp.Pow) if not a.exp.is_Integer]
    M = 4
    for f in trig:
        r = sp.nsimplify(f.args[0] / sp.pi)
        if not r.is_Rational:
            return None
        M = sp.ilcm(M, r.q)
    for a in roots:
        if not (a.base.is_Integer and a.base > 0 and a.exp.is_Rational and a.exp.q == 2):
            return None
        for prime in _primes_of_sqrt(int(a.base))[1]:
            if prime > 2:
                M = sp.ilcm(M, prime)
    if M > 2000 or d.has(sp.acos, sp.asin, sp.atan, sp.exp, sp.log):
        return None
    z = sp.Symbol("zeta")
    i_ = z ** (M // 2)                                  # e^(iπ/2)

    def zeta(r):                                        # e^(iπr) for rational r
        return z ** int(r * M)

    def sqrt_of(prime):
        if prime == 2:
            return zeta(sp.Rational(1, 4)) + zeta(sp.Rational(-1, 4))
        gauss = sum(sp.legendre_symbol(a, prime) * zeta(sp.Rational(2 * a, prime)) for a in range(1, prime))
        return gauss if prime % 4 == 1 else -i_ * gauss

    subs = {}
    for f in trig:
        r = sp.nsimplify(f.args[0] / sp.pi)
        c, s_ = (zeta(r) + zeta(-r)) / 2, (zeta(r) - zeta(-r)) / (2 * i_)
        subs[f] = {sp.cos: c, sp.sin: s_, sp.tan: s_ / c}[f.func]
    for a in roots:
        s_, primes = _primes_of_sqrt(int(a.base))
        value = s_ * sp.Mul(*[sqrt_of(p) for p in primes])
        subs[a] = value ** int(a.exp * 2)
    e = d.xreplace(subs)
    if e.has(sp.I):
        e = e.xreplace({sp.I: i_})
    num, den = sp.fraction(sp.together(e))
    phi = sp.Poly(sp.cyclotomic_poly(2 * M, z), z)
    try:
        num, den = sp.Poly(sp.expand(num), z), sp.Poly(sp.expand(den), z)
    except sp.PolynomialError:
        return None
    if not (num.domain.is_QQ or num.domain.is_ZZ):
        return None
    if den.rem(phi).is_zero:
        return None
    return num.rem(phi).is_zero


def numeric(e, digits=60):
    return sp.N(e, digits)


def is_zero(d):
    """'proved', 'numeric' (|d| < 1e-45 at 60 digits, not proved) or None (d is not 0)"""
    d = sp.sympify(d)
    if d == 0 or limited(lambda: sp.expand(d)) == 0:
        return "proved"
    v = limited(lambda: numeric(d), 30)
    if v is None or abs(v) > sp.Float("1e-45"):
        return None
    if limited(lambda: cyclotomic_zero(d)) is True:
        return "proved"
    if not d.has(sp.acos, sp.asin, sp.atan):       # algebraic: cos/sin of rational multiples of π
        if limited(lambda: sp.minimal_polynomial(d, X)) == X:
            return "proved"
    if limited(lambda: sp.simplify(d)) == 0:
        return "proved"
    if limited(lambda: sp.simplify(sp.radsimp(d.rewrite(sp.exp)))) == 0:
        return "proved"
    if limited(lambda: d.equals(0)) is True:
        return "proved"
    return "numeric"


def sign(e):
    """0 (proved or to 60 digits), +1 or -1"""
    z = is_zero(e)
    if z:
        return 0
    return 1 if numeric(e) > 0 else -1


def tidy(e):
    """a shorter form of a SymPy value for the report"""
    e = sp.sympify(e)
    t = limited(lambda: sp.nsimplify(sp.radsimp(sp.expand(e))), 3)
    return t if t is not None and sp.count_ops(t) <= sp.count_ops(e) else e


class Case:
    """the checks of one exercise: equalities to prove and conditions that must hold"""

    def __init__(self, family, params, origin):
        self.family, self.params, self.origin = family, params, origin
        self.verdicts, self.problems, self.notes = [], [], []

    def equal(self, label, got, want):
        v = is_zero(sp.sympify(got) - sp.sympify(want))
        if v is None:
            self.problems.append(f"{label}: ours {got}, SymPy's {tidy(want)}")
        else:
            self.verdicts.append(v)
        return v is not None

    def equal_all(self, label, got, want):
        return all([self.equal(f"{label}[{k}]", g, w) for k, (g, w) in enumerate(zip(got, want))])

    def holds(self, label, ok):
        if not ok:
            self.problems.append(label)

    def verdict_of_values(self):
        return "equal to 60 digits only" if "numeric" in self.verdicts else "proved equal"

    @property
    def verdict(self):
        if self.problems:
            return "FAILED"
        return "numeric" if "numeric" in self.verdicts else "proved"


# ---------------------------------------------------------------------------------------------
# SymPy's own quaternions and matrices

def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def qrot(axis, theta):
    n = axis / sp.sqrt(axis.dot(axis))
    return (sp.cos(theta / 2), sp.sin(theta / 2) * n[0], sp.sin(theta / 2) * n[1], sp.sin(theta / 2) * n[2])


def qdot(a, b):
    return sum(u * v for u, v in zip(a, b))


def matrix_of_q(q):
    w, x, y, z = q
    return sp.Matrix([[1 - 2 * (y**2 + z**2), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                      [2 * (x * y + w * z), 1 - 2 * (x**2 + z**2), 2 * (y * z - w * x)],
                      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x**2 + y**2)]])


def Rx(a):
    return sp.Matrix([[1, 0, 0], [0, sp.cos(a), -sp.sin(a)], [0, sp.sin(a), sp.cos(a)]])


def Ry(a):
    return sp.Matrix([[sp.cos(a), 0, sp.sin(a)], [0, 1, 0], [-sp.sin(a), 0, sp.cos(a)]])


def Rz(a):
    return sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])


def rodrigues_matrix(axis, theta):
    n = axis / sp.sqrt(axis.dot(axis))
    K = sp.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return sp.eye(3) + sp.sin(theta) * K + (1 - sp.cos(theta)) * K * K


def exact_angle(c):
    """acos(c) as a rational multiple of π when it is one (verified exactly), else acos(c)"""
    a = sp.acos(c)
    if not a.has(sp.acos):
        return a
    guess = sp.nsimplify(numeric(a / sp.pi, 50), rational=True, tolerance=sp.Float("1e-40"))
    if guess.q <= 720 and is_zero(sp.cos(guess * sp.pi) - c) == "proved":
        return guess * sp.pi
    return a


def same_up_to_sign(case, label, got, want):
    """got = want or got = -want, the sign read from the largest component"""
    k = max(range(len(want)), key=lambda i: abs(numeric(want[i], 20)))
    s = 1 if numeric(got[k] * want[k], 20) >= 0 else -1
    return case.equal_all(label, got, [s * w for w in want]), s


# ---------------------------------------------------------------------------------------------
# the families

def check_axis_angle(case, parts):
    q = quaternion_of(case.params["q"])
    n = [parse(c) for c in parts["axis"]["components"]]
    theta = parse(parts["angle"]["components"][0])
    case.equal("|q|^2 (the parameter)", sum(c**2 for c in q), 1)
    if sign(q[0]) < 0:
        case.notes.append("w < 0")
    if sign(abs(q[0]) - 1) == 0:
        case.notes.append("θ = 0")
    elif sign(q[0]) == 0:
        case.notes.append("θ = π")
    case.equal("|axis|^2", sum(c**2 for c in n), 1)
    case.holds(f"angle {theta} not in [0, pi]", sign(theta) >= 0 and sign(theta - sp.pi) <= 0)
    rebuilt = [sp.cos(theta / 2)] + [sp.sin(theta / 2) * c for c in n]
    same_up_to_sign(case, "cos(θ/2) + sin(θ/2) n vs ±q", rebuilt, list(q))
    want_theta = 2 * sp.acos(abs(q[0]))
    case.equal("angle = 2 acos|w|", theta, want_theta)
    v = sp.Matrix(q[1:])
    s = -1 if sign(q[0]) < 0 else 1
    return {"axis": list(s * v / sp.sqrt(v.dot(v))) if v != sp.zeros(3, 1) else "any", "angle": want_theta}


def check_slerp(case, got):
    p = case.params
    q1 = qrot(vec(p["axis1"]), angle_of(p["angle1"]))
    q2 = qrot(vec(p["axis2"]), angle_of(p["angle2"]))
    t = sp.Rational(p["t"])
    d = qdot(q1, q2)
    if sign(d) < 0:
        q2, d = tuple(-c for c in q2), -d
        case.notes.append("q1·q2 < 0")
    elif sign(d) == 0:
        case.notes.append("q1·q2 = 0")
    omega = exact_angle(d)
    if is_zero(omega):
        want = list(q1)
    else:
        a, b = sp.sin((1 - t) * omega) / sp.sin(omega), sp.sin(t * omega) / sp.sin(omega)
        want = [a * u + b * v for u, v in zip(q1, q2)]
    case.equal_all("slerp", got, want)
    return want


def check_from_matrix(case, got):
    M = matrix_of(case.params["matrix"])
    case.equal_all("the parameter: M^T M = I", list(M.T * M), list(sp.eye(3)))
    case.equal("the parameter: det M = 1", M.det(), 1)
    case.holds(f"w = {got[0]} < 0", sign(got[0]) >= 0)
    diag = [("trace", M.trace()), ("R11", M[0, 0]), ("R22", M[1, 1]), ("R33", M[2, 2])]
    case.notes.append("largest " + max(diag, key=lambda kv: numeric(kv[1], 30))[0])
    case.equal("|q|^2", sum(c**2 for c in got), 1)
    case.equal_all("matrix of q vs M", list(matrix_of_q(got)), list(M))
    return quaternion_of_matrix(M)


def quaternion_of_matrix(M):
    """SymPy's own q (w ≥ 0) of a rotation matrix, for the report (Shepperd's method)"""
    t = M.trace()
    k = max(range(4), key=lambda i: numeric(t if i == 0 else M[i - 1, i - 1], 30))
    if k == 0:
        w = sp.sqrt(1 + t) / 2
        q = [w, (M[2, 1] - M[1, 2]) / (4 * w), (M[0, 2] - M[2, 0]) / (4 * w), (M[1, 0] - M[0, 1]) / (4 * w)]
    else:
        a, b, c = k - 1, k % 3, (k + 1) % 3
        v = [0, 0, 0]
        v[a] = sp.sqrt(1 + 2 * M[a, a] - t) / 2
        v[b] = (M[a, b] + M[b, a]) / (4 * v[a])
        v[c] = (M[a, c] + M[c, a]) / (4 * v[a])
        w = (M[c, b] - M[b, c]) / (4 * v[a])
        q = [w] + v
    s = -1 if sign(q[0]) < 0 else 1
    # for the report, each |component| from the diagonal: w² = (1 + T)/4, x² = (1 + 2 R11 − T)/4, …
    squares = [(1 + t) / 4] + [(1 + 2 * M[i, i] - t) / 4 for i in range(3)]
    return [s * sign(e) * sp.sqrtdenest(sp.sqrt(sp.radsimp(sq))) for e, sq in zip(q, squares)]


def check_euler(case, got):
    y, p, r = (angle_of(case.params[k]) for k in ("yaw", "pitch", "roll"))
    case.equal("|q|^2", sum(c**2 for c in got), 1)
    R = Rz(y) * Ry(p) * Rx(r)
    case.equal_all("matrix of q vs Rz Ry Rx", list(matrix_of_q(got)), list(R))
    prod = qmul(qmul(qrot(sp.Matrix([0, 0, 1]), y), qrot(sp.Matrix([0, 1, 0]), p)), qrot(sp.Matrix([1, 0, 0]), r))
    ok, s = same_up_to_sign(case, "q vs ±q_z q_y q_x", got, list(prod))
    if ok and s < 0:
        case.notes.append("the key is -q_z(yaw) q_y(pitch) q_x(roll)")
    return list(prod)


def check_gimbal(case, got):
    y, r = angle_of(case.params["yaw"]), angle_of(case.params["roll"])
    phi = got[0]
    if not (sign(y - r + sp.pi) > 0 and sign(y - r - sp.pi) <= 0):
        case.notes.append("yaw − roll outside (−π, π]")
    case.holds(f"phi' = {phi} not in (-pi, pi]", sign(phi + sp.pi) > 0 and sign(phi - sp.pi) <= 0)
    m = sp.nsimplify(numeric((y - r - phi) / (2 * sp.pi), 40), rational=True, tolerance=sp.Float("1e-30"))
    case.holds(f"yaw - roll - phi' = {sp.nsimplify(y - r - phi)} is not a multiple of 2 pi",
               m.is_integer and is_zero(y - r - phi - 2 * sp.pi * m) is not None)
    ez, ey, ex = sp.Matrix([0, 0, 1]), sp.Matrix([0, 1, 0]), sp.Matrix([1, 0, 0])
    left = qmul(qmul(qrot(ez, y), qrot(ey, sp.pi / 2)), qrot(ex, r))
    right = qmul(qrot(ez, phi), qrot(ey, sp.pi / 2))
    same_up_to_sign(case, "q_z(yaw) q_y(90°) q_x(roll) vs ±q_z(phi') q_y(90°)", list(right), list(left))
    want = y - r - 2 * sp.pi * sp.floor((y - r + sp.pi) / (2 * sp.pi))
    if want == -sp.pi:
        want = sp.pi
    case.equal("phi' = yaw - roll reduced into (-pi, pi]", phi, want)
    return [want]


def check_roots(case, parts):
    z, n = complex_of(case.params["z"]), int(case.params["n"])
    case.holds(f"parts {sorted(parts)} are not k0..k{n - 1}", sorted(parts) == sorted(f"k{k}" for k in range(n)))
    r = sp.Abs(z)
    case.notes.append("z < 0" if sign(sp.im(z)) == 0 and sign(sp.re(z)) < 0 else
                      "z > 0" if sign(sp.im(z)) == 0 else "z on iℝ" if sign(sp.re(z)) == 0 else "z off the axes")
    theta = sp.arg(z)
    if sign(theta) < 0:
        theta += 2 * sp.pi
    wants = {}
    for k in range(n):
        if f"k{k}" not in parts:
            continue
        x, y = (parse(c) for c in parts[f"k{k}"]["components"])
        phi = (theta + 2 * sp.pi * k) / n
        want = [r ** sp.Rational(1, n) * sp.cos(phi), r ** sp.Rational(1, n) * sp.sin(phi)]
        wants[f"k{k}"] = want
        case.equal_all(f"k{k} vs r^(1/n) cis((θ+2πk)/n)", [x, y], want)
        power = sp.expand((x + sp.I * y) ** n)
        case.equal_all(f"k{k}^n vs z", [sp.re(power), sp.im(power)], [sp.re(z), sp.im(z)])
    return wants


def check(family, params, answer, origin):
    """answer: the key's "answer" or "parts" object"""
    case = Case(family, params, origin)
    if "components" in answer:
        comps = {"": answer["components"]}
    else:
        comps = {k: v["components"] for k, v in answer.items()}
    for part, cs in comps.items():
        for k, c in enumerate(cs):
            for problem in style_problems(c):
                case.problems.append(f"style: {part}[{k}] = {c}: {problem}")
    try:
        if family == "rotation.axis_angle":
            want = check_axis_angle(case, answer)
        elif family == "complex.roots":
            want = check_roots(case, answer)
        else:
            got = [parse(c) for c in answer["components"]]
            want = {"rotation.slerp": check_slerp, "rotation.from_matrix": check_from_matrix,
                    "rotation.euler": check_euler, "rotation.gimbal": check_gimbal}[family](case, got)
    except Exception as e:                 # a component SymPy cannot read is a failure too
        case.problems.append(f"could not check: {type(e).__name__}: {e}")
        want = None
    case.ours, case.sympys = comps, want
    return case


# ---------------------------------------------------------------------------------------------
# the hand-picked cases (notes-style, with the edge cases)

def matrix_text(axis, theta):
    M = rodrigues_matrix(sp.Matrix(axis), theta)
    return "[" + ", ".join("[" + ", ".join(hamilton_text(sp.together(sp.radsimp(M[i, j]))) for j in range(3)) + "]"
                           for i in range(3)) + "]"


HAND = {
    "rotation.axis_angle": [
        {"q": "1/2+1/2i+1/2j+1/2k"},                   # 120° about (1, 1, 1)
        {"q": "-1/2+1/2i+1/2j+1/2k"},                  # w < 0: 120° about -(1, 1, 1)
        {"q": "-sqrt(3)/2+1/2j"},                      # w < 0: 60° about -y
        {"q": "sqrt(2)/2+(sqrt(2)/2)k"},               # 90° about z
        {"q": "1"},                                    # θ = 0, any axis
        {"q": "-1"},                                   # θ = 0 again (a full turn)
        {"q": "i"},                                    # θ = π
        {"q": "(sqrt(2)/2)i-(sqrt(2)/2)k"},            # θ = π, oblique axis
        {"q": "1/5+2/5i+2/5j+4/5k"},                   # no table angle: 2 acos(1/5)
        {"q": "cos(pi/7)+sin(pi/7)k"},                 # any angle: 2π/7 about z
    ],
    "rotation.slerp": [
        {"axis1": "(0,0,1)", "angle1": "0deg", "axis2": "(0,0,1)", "angle2": "90deg", "t": "1/3"},
        {"axis1": "(1,0,0)", "angle1": "90deg", "axis2": "(0,1,0)", "angle2": "90deg", "t": "1/2"},
        {"axis1": "(0,0,1)", "angle1": "0deg", "axis2": "(0,0,1)", "angle2": "300deg", "t": "1/2"},  # q1.q2 < 0
        {"axis1": "(0,0,1)", "angle1": "90deg", "axis2": "(0,0,1)", "angle2": "330deg", "t": "1/4"},  # q1.q2 = -1/2
        {"axis1": "(1,0,0)", "angle1": "60deg", "axis2": "(1,0,0)", "angle2": "300deg", "t": "1"},   # t = 1, flipped: -q2
        {"axis1": "(1,0,0)", "angle1": "180deg", "axis2": "(0,1,0)", "angle2": "180deg", "t": "1/3"},  # q1.q2 = 0
        {"axis1": "(1,1,1)", "angle1": "120deg", "axis2": "(1,1,1)", "angle2": "120deg", "t": "1/2"},  # q1 = q2
        {"axis1": "(0,0,1)", "angle1": "20deg", "axis2": "(0,0,1)", "angle2": "80deg", "t": "1/2"},   # any angle
    ],
    "rotation.from_matrix": [
        {"matrix": "[[0,-1,0],[1,0,0],[0,0,1]]"},                          # 90° about z: the trace
        {"matrix": "[[1,0,0],[0,1,0],[0,0,1]]"},                           # identity
        {"matrix": "[[0,0,1],[1,0,0],[0,1,0]]"},                           # 120° about (1,1,1): trace = R11 = 0
        {"matrix": "[[1,0,0],[0,-1,0],[0,0,-1]]"},                         # 180° about x: R11, w = 0
        {"matrix": matrix_text([6, 2, 3], 2 * sp.pi / 3)},                 # R11 largest (trace 0)
        {"matrix": matrix_text([2, 6, 3], 2 * sp.pi / 3)},                 # R22 largest
        {"matrix": matrix_text([2, 3, 6], 2 * sp.pi / 3)},                 # R33 largest
        {"matrix": matrix_text([2, 6, 3], 5 * sp.pi / 6)},                 # R22 largest, trace < 0
        {"matrix": matrix_text([6, 2, 3], sp.pi)},                         # 180°, R11 largest
        {"matrix": "[[0,1,0],[1,0,0],[0,0,-1]]"},                          # 180° about (1,1,0): R11 = R22
        {"matrix": "[[sqrt(2)/2,-sqrt(2)/2,0],[sqrt(2)/2,sqrt(2)/2,0],[0,0,1]]"},  # 45° about z: the trace
        {"matrix": matrix_text([0, 1, 0], 3 * sp.pi / 4)},                 # 135° about y: R22
        {"matrix": matrix_text([1, 0, 0], sp.pi / 5)},                     # 36°: nested radicals
        {"matrix": matrix_text([0, 0, 1], 2 * sp.pi / 7)},                 # any angle
    ],
    "rotation.euler": [
        {"yaw": "90deg", "pitch": "45deg", "roll": "30deg"},
        {"yaw": "0deg", "pitch": "0deg", "roll": "0deg"},
        {"yaw": "30deg", "pitch": "-60deg", "roll": "45deg"},
        {"yaw": "180deg", "pitch": "90deg", "roll": "180deg"},
        {"yaw": "-135deg", "pitch": "120deg", "roll": "-90deg"},
        {"yaw": "20deg", "pitch": "40deg", "roll": "10deg"},               # any angle
    ],
    "rotation.gimbal": [
        {"yaw": "170deg", "roll": "-60deg"},                               # 230° -> -130°
        {"yaw": "-170deg", "roll": "20deg"},                               # -190° -> 170°
        {"yaw": "180deg", "roll": "-180deg"},                              # 360° -> 0
        {"yaw": "-90deg", "roll": "90deg"},                                # -180° -> 180°
        {"yaw": "90deg", "roll": "-90deg"},                                # 180° stays
        {"yaw": "30deg", "roll": "10deg"},                                 # 20°
        {"yaw": "300deg", "roll": "-100deg"},                              # 400° -> 40°
        {"yaw": "pi/7", "roll": "-6pi/7"},                                 # π
    ],
    "complex.roots": [
        {"z": "-8", "n": "3"},
        {"z": "-1", "n": "2"},
        {"z": "-16", "n": "4"},
        {"z": "i", "n": "2"},
        {"z": "i", "n": "4"},
        {"z": "-i", "n": "3"},
        {"z": "-1", "n": "5"},
        {"z": "1+i", "n": "3"},
        {"z": "-2+2sqrt(3)i", "n": "4"},
        {"z": "2", "n": "7"},                                              # any angle
    ],
}


def show(x):
    if isinstance(x, dict):
        return "{" + ", ".join(f"{k}: {show(v)}" for k, v in x.items()) + "}"
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(show(v) for v in x) + "]"
    return str(x)


def main():
    start = time.time()
    cases = []
    for family in FAMILIES:
        for params in HAND[family]:
            out, err = solve(family, params)
            if out is None:
                c = Case(family, params, "hand")
                c.problems.append(f"hamilton solve refused it: {err}")
                c.ours = c.sympys = None
                cases.append(c)
                continue
            cases.append(check(family, params, out.get("answer") or out.get("parts"), "hand"))
    draws = random_draws()
    seen = {}
    for q in draws:
        if q["family"] not in FAMILIES:
            continue
        k = (q["family"], json.dumps(q["params"], sort_keys=True))
        if k not in seen:
            seen[k] = check(q["family"], q["params"], q.get("answer") or q.get("parts"), "random")
        cases.append(seen[k])
    draw_count = {f: sum(1 for q in draws if q["family"] == f) for f in FAMILIES}
    distinct = {f: sum(1 for k in seen if k[0] == f) for f in FAMILIES}

    failed = [c for c in cases if c.verdict == "FAILED"]
    reported = set()
    for c in failed:
        if id(c) in reported:
            continue
        reported.add(id(c))
        print(f"FAILED {c.family} ({c.origin}) {show(c.params)}")
        for p in c.problems:
            print(f"    {p}")
        if all(p.startswith("style:") for p in c.problems):
            print(f"    (the values themselves: {c.verdict_of_values()})")
        print(f"    ours:  {show(c.ours.get('', c.ours) if isinstance(c.ours, dict) else c.ours)}")
        print(f"    SymPy: {show(c.sympys)}")
    numeric_only = {id(c): c for c in cases if c.verdict == "numeric"}.values()
    for c in numeric_only:
        print(f"60-digit only: {c.family} ({c.origin}) {show(c.params)}")

    print()
    print("cases: the hand-picked ones and the distinct random draws")
    print(f"{'family':<22} {'hand':>5} {'random draws':>19} {'proved':>7} {'60-digit only':>14} {'FAILED':>7}")
    for f in FAMILIES:
        mine = list({id(c): c for c in cases if c.family == f}.values())
        n = {v: sum(1 for c in mine if c.verdict == v) for v in ("proved", "numeric", "FAILED")}
        hand = sum(1 for c in mine if c.origin == "hand")
        rnd = f"{draw_count[f]} ({distinct[f]} distinct)"
        print(f"{f:<22} {hand:>5} {rnd:>19} {n['proved']:>7} {n['numeric']:>14} {n['FAILED']:>7}")
    total = len({id(c) for c in cases})
    for f in FAMILIES:
        tags = {}
        for c in {id(c): c for c in cases if c.family == f}.values():
            for t in c.notes:
                tags[t] = tags.get(t, 0) + 1
        print(f"  {f}: " + ", ".join(f"{t}: {n}" for t, n in sorted(tags.items())))
    print(f"{total} cases, {len(reported)} failed, {time.time() - start:.0f} s")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
