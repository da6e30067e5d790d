# The exercise at the end of notes 1.7: the triangle A(1,-1,0), B(2,1,-1), C(-1,1,2) turned
# through 60° about the z-axis, its three vertices from one rotor q, and its area unchanged.
#   hamilton generate examples/own/07-triangle.yaml --out out --pdf
title: Rotating a triangle
course: Mathematics for Computer Graphics
seed: 60
variants: 2
exercises:
  - id: notes
    given: {a: "(1,-1,0)", b: "(2,1,-1)", c: "(-1,1,2)", u: "(0,0,1)", t: 60deg}
    parts:
      q: "rotor(u, t)"
      A: "rotate(a, q)"
      B: "rotate(b, q)"
      C: "rotate(c, q)"
      area: "abs(cross(B - A, C - A))/2"
    statement: "Using quaternions, rotate the triangle with vertices $a = {{a}}$, $b = {{b}}$, $c = {{c}}$ through ${{t}}$ anticlockwise about the $z$-axis, and find the area of the rotated triangle $ABC$."
    follow-through: true
    points: 5
