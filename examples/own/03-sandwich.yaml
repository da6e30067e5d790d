# The exercise at the end of notes 1.5: q1 q2 conj(q1), and q1 q1^-1 = 1; then p q conj(p)
# with the notes' first p and a drawn q.
#   hamilton generate examples/own/03-sandwich.yaml --out out --pdf
title: Sandwich products
course: Mathematics for Computer Graphics
seed: 16
variants: 3
exercises:
  - id: notes
    given: {q1: "1+i-4j+6k", q2: "2+4i+3k"}
    parts:
      s: "q1 q2 conj(q1)"
      w: "q1 inv(q1)"
    statement: "Given $q_1 = {{q1}}$ and $q_2 = {{q2}}$, evaluate $q_1 q_2 \\bar q_1$ and show that $q_1 q_1^{-1} = 1$."
    points: 4
  - id: drawn
    given:
      p: "2+3i+k"
      q: {draw: quaternion, range: [-3, 3]}
    ask: "p q conj(p)"
    points: 2
