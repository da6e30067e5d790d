# Notes 1.7, first example: the point (1, 2, 3) turned through 120° about (1, 1, 1) by
# q r q^-1, asked step by step with follow-through; then a drawn point about the z-axis,
# asked as one answer, with its diagram on the sheet.
#   hamilton generate examples/own/06-rotate-point.yaml --out out --pdf
title: Rotating a point with a quaternion
course: Mathematics for Computer Graphics
seed: 120
variants: 3
exercises:
  - id: notes
    given: {r: "(1,2,3)", u: "(1,1,1)", t: 120deg}
    parts:
      q: "rotor(u, t)"
      qinv: "inv(q)"
      qr: "q r"
      image: "vec(qr qinv)"
    statement: "Rotate the point $r = {{r}}$ through $t = {{t}}$ anticlockwise about the axis $u = {{u}}$, as $r' = q\\,r\\,q^{-1}$."
    follow-through: true
    points: 4
  - id: drawn
    given:
      r: {draw: point, range: [-3, 3]}
      u: "(0,0,1)"
      t: {draw: angle, from: [60deg, 90deg, 120deg]}
    ask: "rotate(r, u, t)"
    points: 2
    diagram: true
