# Rotations keep lengths and angles: dot and cross products of rotated vectors.
title: Rotations 6 - dot and cross products after a rotation
seed: 90
variants: 5
exercises:
  - id: invariants
    given:
      a: "(1,2,3)"
      b: "(2,-1,1)"
      u: {draw: axis}
      t: {draw: angle, from: [60deg, 90deg, 120deg, 180deg]}
    parts:
      q: "rotor(u, t)"
      ra: "rotate(a, q)"
      rb: "rotate(b, q)"
      ab_dot: "dot(ra, rb)"
      ab_cross: "cross(ra, rb)"
      rotated_cross: "rotate(cross(a, b), q)"
      length: "abs(ra)"
  - id: product-parts
    given: {a: "(1,-1,2)", b: "(0,3,1)"}
    parts:
      ab: "a b"
      scalar: "re(ab)"
      vector: "vec(ab)"
      check: "cross(a, b) - vec(ab)"
  - id: normal
    given: {a: "(1,-1,0)", b: "(2,1,-1)", c: "(-1,1,2)"}
    parts:
      n: "cross(b - a, c - a)"
      unit: "normalise(n)"
