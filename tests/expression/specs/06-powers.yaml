# Section 1.3 remark: moduli multiply and arguments add; powers and quotients in polar form.
title: Complex numbers 3 - powers and quotients
seed: 1827
variants: 5
exercises:
  - id: power
    given:
      z: {draw: complex, range: [-3, 3], on_axis: false}
      n: {draw: integer, from: 3, to: 6}
    parts:
      zn: "z^n"
      polar_form: "polar(zn)"
  - id: negative-power
    given: {z: {draw: complex, range: [-3, 3], on_axis: false}}
    ask: "z^-2"
  - id: fixed-power
    given: {z: "1+i"}
    parts:
      eighth: "z^8"
      inverse_fourth: "z^(-4)"
  - id: quotient-polar
    given: {z: {draw: complex, range: [-6, 6], on_axis: false}, w: "1+i"}
    ask: "polar(z^3/conj(w))"
  - id: unit-rotation
    given:
      z: {draw: complex, range: [-4, 4], on_axis: false}
      t: {draw: angle, from: [30deg, 45deg, 60deg, 90deg, 120deg, 135deg]}
    ask: "z (cos(t) + i sin(t))"
