# "Any angle" (second edition): keys stay exact at angles with no table value.
title: Rotations 7 - angles off the table
seed: 72
variants: 5
exercises:
  - id: pentagon
    given: {u: "(0,0,1)", t: 72deg, r: "(1,0,0)"}
    parts:
      q: "rotor(u, t)"
      image: "rotate(r, q)"
  - id: forty
    given: {t: {draw: angle, from: [20deg, 40deg, 80deg]}, u: "(1,2,2)"}
    parts:
      q: "rotor(u, t)"
      image: "rotate((0,0,3), q)"
  - id: complex-turn
    given: {z: {draw: complex, range: [-3, 3], on_axis: false}, t: 36deg}
    ask: "z (cos(t) + i sin(t))^5"
  - id: decimal
    given: {z: "0.5 + 1.25i", w: "2 - 0.5i"}
    ask: "z w"
  - id: de-moivre
    given:
      t: {draw: angle, from: [20deg, 40deg, 80deg]}
      n: {draw: integer, from: 2, to: 5}
    parts:
      w: "(cos(t) + i sin(t))^n"
      form: "polar(w)"
