# Remark after 1.7, point 3: smooth interpolation between two orientations (slerp, shorter arc).
title: Rotations 5 - interpolating rotations
seed: 3
variants: 5
exercises:
  - id: halfway
    given: {u: "(0,0,1)", t: 90deg}
    parts:
      q1: "rotor(u, 0deg)"
      q2: "rotor(u, t)"
      mid: "slerp(q1, q2, 1/2)"
  - id: drawn
    given:
      u: {draw: axis}
      t1: {draw: angle, from: [30deg, 60deg]}
      t2: {draw: angle, from: [90deg, 120deg, 150deg]}
    parts:
      q1: "rotor(u, t1)"
      q2: "rotor(u, t2)"
      third: "slerp(q1, q2, 1/3)"
  - id: shorter-arc
    given: {u: "(1,0,0)", t1: 0deg, t2: 300deg}
    parts:
      q1: "rotor(u, t1)"
      q2: "rotor(u, t2)"
      q1q2: "re(q1 conj(q2))"
      mid: "slerp(q1, q2, 1/2)"
  - id: two-axes
    # 60deg and 120deg would be redrawn: generate refuses q1.q2 = 3/4 or 1/4 (see run.sh's
    # known-bugs/slerp-same-axis.yaml), though slerp at 1/2 is (q1 + q2)/|q1 + q2|, exact.
    given: {t: {draw: angle, from: [90deg, 180deg]}}
    ask: "slerp(rotor((1,0,0), t), rotor((0,1,0), t), 1/2)"
