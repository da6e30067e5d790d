# Notes 1.3 remark: moduli multiply and arguments add. A quotient z^3 / conj(w) asked in
# polar form r(cos θ + i sin θ), θ the principal value in [0, 2π).
#   hamilton generate examples/own/04-polar-quotient.yaml --out out --pdf
title: Powers and quotients in polar form
course: Mathematics for Computer Graphics
seed: 1827
variants: 3
exercises:
  - id: quotient
    given:
      z: {draw: complex, range: [-2, 2], on_axis: false}
      w: "1+i"
    ask: "polar(z^3/conj(w))"
    points: 2
