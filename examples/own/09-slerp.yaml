# Notes 1.7 remark 3: a smooth transition between two orientations. Spherical linear
# interpolation between two rotors about one axis, then one that takes the shorter arc.
#   hamilton generate examples/own/09-slerp.yaml --out out --pdf
title: Interpolating between two rotations
course: Mathematics for Computer Graphics
seed: 3
variants: 3
exercises:
  - id: halfway
    given:
      u: {draw: axis}
      t1: {draw: angle, from: [0deg, 60deg]}
      t2: {draw: angle, from: [120deg, 180deg]}
    parts:
      q1: "rotor(u, t1)"
      q2: "rotor(u, t2)"
      m: "slerp(q1, q2, 1/2)"
    statement: "Let $q_1$ and $q_2$ be the rotations through $t_1 = {{t1}}$ and $t_2 = {{t2}}$ about $u = {{u}}$. Find them, and the orientation halfway between them, $\\operatorname{slerp}(q_1, q_2; \\tfrac12)$."
    points: 3
  - id: shorter-arc
    given: {u: "(0,0,1)", t1: 0deg, t2: 270deg}
    ask: "slerp(rotor(u, t1), rotor(u, t2), 1/3)"
    statement: "Let $q_1$ and $q_2$ be the rotations through ${{t1}}$ and ${{t2}}$ about $u = {{u}}$. Find $\\operatorname{slerp}(q_1, q_2; \\tfrac13)$ along the shorter arc."
    points: 2
