# Bracketed exponents that name a given integer: z^(-n) = z^-3, z^(n) = z^3, z^(n-1) = z^2
# (found refused by this judge at first; the key must agree).
title: Complex numbers - negative powers
seed: 5
variants: 5
exercises:
  - id: negative-power
    given:
      z: {draw: complex, range: [-3, 3], on_axis: false}
      n: {draw: integer, from: 2, to: 4}
    parts:
      positive: "z^(n)"
      negative: "z^(-n)"
      previous: "z^(n-1)"
