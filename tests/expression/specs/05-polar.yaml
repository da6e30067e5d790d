# Section 1.3: the polar form r(cos theta + i sin theta), theta the principal argument in [0, 2pi).
title: Complex numbers 2 - polar form
seed: 4
variants: 5
exercises:
  - id: notes-i
    given: {z: "3 + 3i"}
    ask: "polar(z)"
  - id: notes-ii
    given: {z: "2 + 2sqrt(3)i"}
    ask: "polar(z)"
  - id: notes-iii
    given: {z: "-sqrt(6) - sqrt(2)i"}
    ask: "polar(z)"
  - id: drawn
    given: {z: {draw: complex, range: [-6, 6], on_axis: false}}
    parts:
      r: "abs(z)"
      theta: "arg(z)"
      form: "polar(z)"
  - id: conjugate
    given: {z: {draw: complex, range: [-5, 5], on_axis: false}}
    parts:
      zbar: "polar(conj(z))"
      negative: "polar(-z)"
