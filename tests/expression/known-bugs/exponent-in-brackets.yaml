# Known bug (found by tests/expression): a bracketed exponent that names an integer is refused
# with "an exponent must be a whole number from -12 to 12", though z^n and z^(-2) are accepted
# and n = 3 is in range. Expected: z^(-n) = z^-3, z^(n) = z^3, z^(n-1) = z^2.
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
