# Section 1.5: conjugate, modulus and inverse, and the check q q^-1 = 1.
title: Quaternion algebra 2 - conjugates and inverses
seed: 30
variants: 5
exercises:
  - id: notes-inverse
    given: {q: "2 - 3i + j + 4k"}
    parts:
      conjugate: "conj(q)"
      modulus: "abs(q)"
      inverse: "inv(q)"
      check: "q inverse"
  - id: drawn-inverse
    given: {q: {draw: quaternion, range: [-5, 5]}}
    parts:
      qbar: "conj(q)"
      qinv: "q^-1"
      left: "qinv q"
  - id: quotient
    given:
      p: {draw: quaternion, range: [-3, 3]}
      q: {draw: quaternion, range: [-3, 3]}
    ask: "p/q"
    statement: "Find $p q^{-1}$ where $p = {{p}}$ and $q = {{q}}$."
  - id: inverse-of-product
    given:
      p: {draw: quaternion, range: [-3, 3]}
      q: {draw: quaternion, range: [-3, 3]}
    parts:
      lhs: "inv(p q)"
      rhs: "inv(q) inv(p)"
  - id: unit
    given: {q: {draw: quaternion, range: [-4, 4]}}
    parts:
      n: "normalise(q)"
      length: "abs(n)"
