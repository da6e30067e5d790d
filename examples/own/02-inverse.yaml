# Notes 1.5: the inverse q^-1 = conj(q)/|q|^2, checked by q q^-1 = 1 (the notes' own
# q = 2 - 3i + j + 4k), and an inverse inside a product: (p + q)^-1 conj(p).
#   hamilton generate examples/own/02-inverse.yaml --out out --pdf
title: Conjugates and inverses
course: Mathematics for Computer Graphics
seed: 30
variants: 3
exercises:
  - id: notes
    given: {q: "2-3i+j+4k"}
    parts:
      qbar: "conj(q)"
      qinv: "inv(q)"
      check: "q inv(q)"          # inv(q) is part qinv: its working is not repeated
    points: 3
  - id: mixed
    given:
      p: {draw: quaternion, range: [-3, 3]}
      q: "4+2i+3j"
    ask: "inv(p + q) conj(p)"
    statement: "Let $p = {{p}}$ and $q = {{q}}$. Find $(p + q)^{-1}\\,\\bar p$."
    points: 2
