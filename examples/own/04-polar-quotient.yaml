# Notes 1.3: moduli multiply and arguments add. The notes' z = 2 + 2sqrt(3)i (exercise ii)
# cubed and divided by the conjugate of a drawn w, asked in polar form r(cos θ + i sin θ),
# θ the principal value in [0, 2π).
#   hamilton generate examples/own/04-polar-quotient.yaml --out out --pdf
title: Quotients in polar form
course: Mathematics for Computer Graphics
seed: 1827
variants: 3
exercises:
  - id: quotient
    given:
      z: "2+2sqrt(3)i"
      w: {draw: complex, range: [-1, 1], on_axis: false}
    ask: "polar(z^3/conj(w))"
    statement: "Let $z = {{z}}$ and $w = {{w}}$. Write $z^3 / \\bar w$ in polar form $r(\\cos\\theta + i \\sin\\theta)$, with $0 \\le \\theta < 2\\pi$."
    points: 2
