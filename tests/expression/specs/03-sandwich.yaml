# Exercise at the end of section 1.5: q1 q2 conj(q1), and q1 q1^-1 = 1.
title: Quaternion algebra 3 - the product p q p-bar
seed: 16
variants: 5
exercises:
  - id: notes-exercise
    given: {q1: "1 + i - 4j + 6k", q2: "2 + 4i - 0j + 3k"}
    parts:
      sandwich: "q1 q2 conj(q1)"
      identity: "q1 q1^-1"
  - id: drawn
    given: {p: "2+3i+k", q: {draw: quaternion, range: [-4, 4]}}
    ask: "p q conj(p)"
  - id: juxtaposed
    given:
      p: {draw: quaternion, range: [-2, 2]}
      q: {draw: quaternion, range: [-3, 3]}
    ask: "pq conj(p)/abs(p)^2"
  - id: pure
    given: {p: {draw: quaternion, range: [-3, 3]}, r: "(1,2,3)"}
    parts:
      image: "p r conj(p)"
      vector: "vec(image)"
