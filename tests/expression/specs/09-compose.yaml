# Remark after 1.7: two rotations in sequence are one quaternion product, q2 q1 (q1 first).
title: Rotations 3 - composite rotations
seed: 28
variants: 5
exercises:
  - id: fixed
    given: {u1: "(1,0,0)", t1: 90deg, u2: "(0,0,1)", t2: 90deg, r: "(1,2,3)"}
    parts:
      q1: "rotor(u1, t1)"
      q2: "rotor(u2, t2)"
      q: "q2 q1"
      image: "rotate(r, q)"
      stepwise: "rotate(rotate(r, q1), q2)"
  - id: drawn
    given:
      u1: {draw: axis}
      t1: {draw: angle, from: [60deg, 90deg, 120deg]}
      u2: {draw: axis}
      t2: {draw: angle, from: [60deg, 90deg, 180deg]}
    parts:
      q1: "rotor(u1, t1)"
      q2: "rotor(u2, t2)"
      q: "q2 q1"
      m: "matrix(q)"
  - id: order-matters
    given: {t: {draw: angle, from: [90deg, 120deg]}}
    parts:
      xy: "rotor((0,1,0), t) rotor((1,0,0), t)"
      yx: "rotor((1,0,0), t) rotor((0,1,0), t)"
