# Exercise at the end of section 1.7: rotate the triangle ABC, and its area is unchanged.
title: Rotations 2 - rotating a triangle
seed: 60
variants: 5
exercises:
  - id: notes-triangle
    given: {a: "(1,-1,0)", b: "(2,1,-1)", c: "(-1,1,2)", u: "(0,0,1)", t: 60deg}
    parts:
      q: "rotor(u, t)"
      A: "rotate(a, q)"
      B: "rotate(b, q)"
      C: "rotate(c, q)"
      area: "abs(cross(B - A, C - A))/2"
      original: "abs(cross(b - a, c - a))/2"
    points: 5
  - id: drawn-triangle
    given:
      a: "(1,0,0)"
      b: "(0,2,0)"
      c: "(0,0,3)"
      u: {draw: axis}
      t: {draw: angle, from: [90deg, 120deg, 180deg, 270deg]}
    parts:
      q: "rotor(u, t)"
      A: "rotate(a, q)"
      B: "rotate(b, q)"
      C: "rotate(c, q)"
      area: "abs(cross(B - A, C - A))/2"
