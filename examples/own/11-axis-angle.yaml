# Reading a rotation back off its quaternion (notes 1.6): q = cos(θ/2) + sin(θ/2) n, so the
# vector part is sin(θ/2) n, its length sin(θ/2), and the scalar part cos(θ/2).
#   hamilton generate examples/own/11-axis-angle.yaml --out out --pdf
title: Axis and angle of a rotor
course: Mathematics for Computer Graphics
seed: 11
variants: 3
exercises:
  - id: back
    given:
      u: {draw: axis}
      t: {draw: angle, from: [60deg, 90deg, 120deg]}
    parts:
      q: "rotor(u, t)"
      v: "vec(q)"
      s: "abs(v)"
      c: "re(q)"
      n: "normalise(v)"
    statement: "Let $q$ be the quaternion of the rotation through ${{t}}$ about $u = {{u}}$. Find $q$, its vector part $v$, and from them $\\sin\\frac{\\theta}{2} = |v|$, $\\cos\\frac{\\theta}{2}$ and the unit axis $v/|v|$."
    points: 4
