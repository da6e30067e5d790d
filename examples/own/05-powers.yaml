# De Moivre by hand: z^n with the exponent n drawn (once for the whole exercise, so every
# variant is the same work), then the power in polar form.
#   hamilton generate examples/own/05-powers.yaml --out out --pdf
title: Powers of a complex number
course: Mathematics for Computer Graphics
seed: 5
variants: 3
exercises:
  - id: power
    given:
      z: {draw: complex, range: [-2, 2], on_axis: false}
      n: {draw: integer, from: 3, to: 6}
    parts:
      zn: "z^n"
      form: "polar(zn)"
    points: 2
