# Section 1.2: complex products, quotients, reciprocals, conjugates and moduli.
title: Complex numbers 1 - arithmetic
seed: 1805
variants: 5
exercises:
  - id: product
    given:
      z: {draw: complex, range: [-6, 6], on_axis: false}
      w: {draw: complex, range: [-6, 6], on_axis: false}
    parts:
      zw: "z w"
      quotient: "z/w"
      reciprocal: "1/z"
  - id: conjugate-product
    given: {z: {draw: complex, range: [-5, 5], on_axis: false}}
    parts:
      zbar: "conj(z)"
      real: "z zbar"
      modulus: "abs(z)"
  - id: notes-quotient
    given: {z: "6+6i", w: "6-4i"}
    ask: "z/w"
  - id: rotate-by-i
    given: {z1: "1+i", z2: "i"}
    parts:
      product: "z1 z2"
      argument: "arg(product)"
  - id: parts-of
    given: {z: {draw: complex, range: [-4, 4], on_axis: false}, w: "2 - i"}
    parts:
      real_part: "re(z w)"
      imaginary_part: "im(z/w)"
