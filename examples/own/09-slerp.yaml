# Notes 1.7 remark 3: a smooth transition between two orientations. Spherical linear
# interpolation between two rotors about one axis, along the shorter arc.
#   hamilton generate examples/own/09-slerp.yaml --out out --pdf
title: Interpolating between two rotations
course: Mathematics for Computer Graphics
seed: 3
variants: 3
exercises:
  - id: slerp
    given:
      u: {draw: axis}
      t1: {draw: angle, from: [30deg, 60deg]}
      t2: {draw: angle, from: [120deg, 150deg]}
    parts:
      q1: "rotor(u, t1)"
      q2: "rotor(u, t2)"
      m: "slerp(q1, q2, 1/2)"
    points: 3
  - id: shorter-arc
    given: {u: "(0,0,1)", t1: 0deg, t2: 270deg}
    ask: "slerp(rotor(u, t1), rotor(u, t2), 1/3)"
    points: 2
