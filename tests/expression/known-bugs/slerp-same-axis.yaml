# Known bug (found by tests/expression): halfway between rotations of 20deg and 100deg about one
# axis is exactly the rotation of 60deg (1/2 + (sqrt(3)/2) n), yet generate refuses it:
# "slerp's weights leave trig below a fraction bar; choose quaternions that meet at a table angle".
title: Rotations - interpolating about one axis
seed: 6
variants: 5
exercises:
  - id: halfway
    given: {u: "(1,2,2)", s: 20deg, t: 100deg}
    parts:
      q1: "rotor(u, s)"
      q2: "rotor(u, t)"
      mid: "slerp(q1, q2, 1/2)"
  - id: two-axes
    # the same refusal when q1.q2 = 3/4 (t = 60deg): slerp at 1/2 is (q1 + q2)/|q1 + q2|, exact
    given: {t: 60deg}
    ask: "slerp(rotor((1,0,0), t), rotor((0,1,0), t), 1/2)"
