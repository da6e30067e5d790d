# Remark after 1.7: the 3x3 rotation matrix of a quaternion (acting on column vectors).
title: Rotations 4 - rotation matrices
seed: 45
variants: 5
exercises:
  - id: about-z
    given: {t: {draw: angle, from: [30deg, 45deg, 60deg, 90deg]}}
    ask: "matrix(rotor((0,0,1), t))"
  - id: notes-axis
    given: {u: "(1,1,1)", t: 120deg}
    ask: "matrix(rotor(u, t))"
  - id: drawn
    given:
      u: {draw: axis}
      t: {draw: angle, from: [60deg, 90deg, 120deg, 180deg]}
    parts:
      q: "rotor(u, t)"
      m: "matrix(q)"
      mt: "matrix(inv(q))"
  - id: non-unit
    given: {q: {draw: quaternion, range: [-2, 2]}}
    ask: "matrix(q)"
  - id: composite
    given: {u1: "(1,0,0)", u2: "(0,1,0)", t: 90deg}
    parts:
      m1: "matrix(rotor(u1, t))"
      m2: "matrix(rotor(u2, t))"
      m: "matrix(rotor(u2, t) rotor(u1, t))"
