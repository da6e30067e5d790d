# Section 1.5 of the notes: sums, scalar multiples and products of quaternions.
title: Quaternion algebra 1 - sums and products
seed: 1843
variants: 5
exercises:
  - id: combine
    given: {q1: "2 + i + 3j + 0k", q2: "-1 + 4i - 2j + k"}
    ask: "2 q1 - 4 q2"
    statement: "Given $q_1 = {{q1}}$ and $q_2 = {{q2}}$, find $2q_1 - 4q_2$."
  - id: notes-product
    given: {q1: "2 + 3i + 0j + k", q2: "4 + 2i + 3j + 0k"}
    ask: "q1 q2"
  - id: both-orders
    given:
      p: {draw: quaternion, range: [-4, 4]}
      q: {draw: quaternion, range: [-4, 4]}
    parts:
      pq: "p q"
      qp: "q p"
      difference: "pq - qp"
    points: 3
  - id: units
    given: {q: {draw: quaternion, range: [-3, 3]}}
    parts:
      iq: "i q"
      qi: "q i"
      ijk: "i j k q"
  - id: square
    given: {q: {draw: quaternion, range: [-3, 3]}}
    ask: "q^2 - 2 re(q) q"
