# A rotation keeps lengths and angles: the dot product of two rotated vectors is the dot
# product of the vectors, and the cross product turns with them.
#   hamilton generate examples/own/12-dot-cross.yaml --out out --pdf
title: Dot and cross products after a rotation
course: Mathematics for Computer Graphics
seed: 90
variants: 3
exercises:
  - id: keep
    given:
      a: "(1,2,3)"
      b: "(2,-1,1)"
      u: {draw: axis}
      t: {draw: angle, from: [90deg, 120deg, 180deg]}
    parts:
      q: "rotor(u, t)"
      A: "rotate(a, q)"
      B: "rotate(b, q)"
      d: "dot(A, B)"
      x: "cross(A, B)"
      y: "rotate(cross(a, b), q)"
    statement: "Rotate $a = {{a}}$ and $b = {{b}}$ through $t = {{t}}$ about $u = {{u}}$ to $A$ and $B$. Compare $A \\cdot B$ with $a \\cdot b$, and $A \\times B$ with the rotated $a \\times b$."
    points: 6
