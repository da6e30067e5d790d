# Notes 1.7 remark 2: two rotations in sequence are one quaternion product, q = q2 q1
# (q1 first), and its 3x3 matrix acting on column vectors.
#   hamilton generate examples/own/08-compose.yaml --out out --pdf
title: Composite rotations
course: Mathematics for Computer Graphics
seed: 28
variants: 3
exercises:
  - id: compose
    given:
      u1: "(1,0,0)"
      t1: {draw: angle, from: [90deg, 180deg]}
      u2: "(0,0,1)"
      t2: {draw: angle, from: [90deg, 120deg, 180deg]}
    parts:
      q1: "rotor(u1, t1)"
      q2: "rotor(u2, t2)"
      q: "q2 q1"
      R: "matrix(q)"
    statement: "A body is turned through $t_1 = {{t1}}$ about $u_1 = {{u1}}$, then through $t_2 = {{t2}}$ about $u_2 = {{u2}}$. Find the quaternions of the two rotations, the one quaternion $q = q_2 q_1$ that does both, and its matrix $R$ (acting on column vectors)."
    follow-through: true
    points: 4
