# De Moivre: z = r(cos θ + i sin θ) gives z^n = r^n(cos nθ + i sin nθ). The exponent n is
# drawn once for the whole exercise (every variant is the same work), z per variant.
#   hamilton generate examples/own/05-powers.yaml --out out --pdf
title: Powers of a complex number
course: Mathematics for Computer Graphics
seed: 5
variants: 3
exercises:
  - id: power
    given:
      z: {draw: complex, range: [-1, 1], on_axis: false}
      n: {draw: integer, from: 4, to: 8}
    parts:
      r: "abs(z)"
      t: "arg(z)"
      zn: "z^n"
    statement: "Let $z = {{z}}$. Find the modulus $r$ and the principal argument $t \\in [0, 2\\pi)$ of $z$, then $z^{ {{n}} }$ in the form $x + yi$."
    points: 3
