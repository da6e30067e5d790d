# Reading a rotation back off its quaternion (notes 1.6): q = cos(θ/2) + sin(θ/2) n, so the
# vector part v is sin(θ/2) n, |v| = sin(θ/2), Re q = cos(θ/2), and θ/2 is the argument of
# the complex number cos(θ/2) + i sin(θ/2). First the notes' q of 1.7, then a drawn rotor.
#   hamilton generate examples/own/11-axis-angle.yaml --out out --pdf
title: Axis and angle of a rotation quaternion
course: Mathematics for Computer Graphics
seed: 11
variants: 3
exercises:
  - id: notes
    given: {q: "1/2+1/2i+1/2j+1/2k"}
    parts:
      v: "vec(q)"
      s: "abs(v)"
      n: "normalise(v)"
      angle: "2 arg(re(q) + s i)"
    statement: "The unit quaternion $q = {{q}}$ is $\\cos\\frac{\\theta}{2} + \\sin\\frac{\\theta}{2}\\,\\hat n$. Find its vector part $v$, $\\sin\\frac{\\theta}{2} = |v|$, the unit axis $\\hat n = v/|v|$ and the angle $\\theta$, from $\\frac{\\theta}{2} = \\arg\\left(\\cos\\frac{\\theta}{2} + i \\sin\\frac{\\theta}{2}\\right)$."
    points: 4
  - id: drawn
    given:
      u: {draw: axis}
      t: {draw: angle, from: [60deg, 90deg, 120deg]}
    parts:
      q: "rotor(u, t)"
      s: "abs(vec(q))"
      c: "re(q)"
      n: "normalise(vec(q))"
    statement: "Let $q$ be the quaternion of the rotation through $t = {{t}}$ about $u = {{u}}$. Find $q$; then read back $\\sin\\frac{t}{2} = |\\operatorname{vec} q|$, $\\cos\\frac{t}{2} = \\operatorname{Re} q$ and the unit axis."
    points: 4
