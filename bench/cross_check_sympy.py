#!/usr/bin/env python3
"""Cross-check hamilton's exact keys at non-table angles against SymPy, an independent CAS.

For every angle family and a spread of angles with no closed form in square roots (20°, 40°,
π/7, …) and table angles whose half angles nest (72°, 15°, 36°, 18°), this runs
`hamilton solve … --json`, reads the key's components with SymPy, and compares them with the
value SymPy computes on its own: Rodrigues' formula for rotated points and matrices,
sympy.algebras.Quaternion for rotation quaternions and compositions, exp(iθ)·z for complex
rotations. Equality is proved by simplification or, for algebraic values SymPy cannot simplify, by
the minimal polynomial of the difference; what neither proves is reported as equal to
60 digits only. It also checks the house style: no cos or sin
raised to a power, none in a denominator.

    bench/cross_check_sympy.py [build/hamilton]      # prints one line per case and a summary
Exit status 1 if any case disagrees or breaks the style. Not a test: it needs SymPy.
"""
import json
import re
import subprocess
import sys

import sympy as sp
from sympy.algebras.quaternion import Quaternion

HAMILTON = sys.argv[1] if len(sys.argv) > 1 else "build/hamilton"
ANGLES = ["20deg", "40deg", "50deg", "70deg", "80deg", "100deg", "140deg", "160deg", "200deg", "10deg",
          "pi/7", "2pi/7", "3pi/7", "pi/11", "5pi/9", "72deg", "36deg", "15deg", "18deg", "54deg"]
AXES = ["(1,2,2)", "(2,3,6)", "(0,0,1)", "(1,1,1)", "(2,-3,6)"]


def angle_of(text):
    if text.endswith("deg"):
        return sp.Rational(text[:-3]) * sp.pi / 180
    return sp.sympify(text.replace("pi", "*pi").lstrip("*"))


def vec(text):
    return sp.Matrix([sp.sympify(x) for x in text.strip("()").split(",")])


def solve(family, **params):
    args = [HAMILTON, "solve", family] + [f"{k}={v}" for k, v in params.items()] + ["--json"]
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


def parse(component):
    return sp.sympify(component.replace("^", "**"), locals={"pi": sp.pi, "atan": sp.atan})


def bad_style(component):
    # cos(…)^2 or (cos(…))^(2); a division by anything holding cos or sin
    power = re.search(r"(cos|sin)\([^()]*(\([^()]*\))?[^()]*\)\)?\^", component)
    return power or re.search(r"/\s*\(?[^()]*(cos|sin)", component)


def rodrigues(axis, theta, r):
    n = axis / sp.sqrt(axis.dot(axis))
    return r * sp.cos(theta) + n.cross(r) * sp.sin(theta) + n * n.dot(r) * (1 - sp.cos(theta))


def rotation_q(axis, theta):
    n = axis / sp.sqrt(axis.dot(axis))
    return Quaternion(sp.cos(theta / 2), *(sp.sin(theta / 2) * n))


def same(a, b):
    d = sp.simplify(sp.expand_trig(a - b))
    if d == 0:
        return "proved"
    if abs(sp.N(a - b, 60)) < sp.Float("1e-50"):
        # an algebraic difference is 0 exactly when its minimal polynomial is x (radicals
        # only: with cos(π/9) beside nested radicals SymPy takes minutes, and swallows alarms)
        if not (a - b).has(sp.cos, sp.sin):
            try:
                x = sp.Symbol("x")
                if sp.minimal_polynomial(a - b, x) == x:
                    return "proved"
            except Exception:
                pass
        return "numeric"
    return None


def main():
    results = {"proved": 0, "numeric": 0}
    failures = []
    r = sp.Matrix([1, 2, 3])
    for i, angle in enumerate(ANGLES):
        axis = AXES[i % len(AXES)]
        theta, a = angle_of(angle), vec(axis)
        cases = []
        out = solve("rotation.point", point="(1,2,3)", axis=axis, angle=angle)
        cases.append(("rotation.point", out["answer"]["components"], list(rodrigues(a, theta, r))))
        q = rotation_q(a, theta)
        out = solve("rotation.quaternion", axis=axis, angle=angle)
        cases.append(("rotation.quaternion", out["answer"]["components"], [q.a, q.b, q.c, q.d]))
        out = solve("rotation.matrix", axis=axis, angle=angle)
        m = sp.Matrix.hstack(*[rodrigues(a, theta, e) for e in (sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1]))])
        cases.append(("rotation.matrix", out["answer"]["components"], list(m.reshape(9, 1))))
        axis2, angle2 = AXES[(i + 1) % len(AXES)], ANGLES[(i + 3) % len(ANGLES)]
        out = solve("rotation.compose", axis1=axis, angle1=angle, axis2=axis2, angle2=angle2)
        qc = rotation_q(vec(axis2), angle_of(angle2)) * q
        cases.append(("rotation.compose", out["answer"]["components"], [qc.a, qc.b, qc.c, qc.d]))
        out = solve("complex.rotate", z="3+4i", angle=angle)
        w = sp.expand((3 + 4 * sp.I) * sp.exp(sp.I * theta), complex=True)
        cases.append(("complex.rotate", out["answer"]["components"], [sp.re(w), sp.im(w)]))
        for family, got, want in cases:
            for k, (g, e) in enumerate(zip(got, want)):
                verdict = same(parse(g), e)
                style = bad_style(g)
                if verdict and not style:
                    results[verdict] += 1
                else:
                    failures.append(f"{family} {axis} {angle} [{k}]: {g}" + (" (style)" if style else " (differs)"))
        print(f"{angle:>7} about {axis:<9} ok")
    print(f"components: {results['proved']} proved equal by SymPy, {results['numeric']} equal to 60 digits "
          f"(not proved by SymPy), {len(failures)} failures")
    for f in failures:
        print("  " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
