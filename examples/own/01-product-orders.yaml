# Notes 1.5: quaternion multiplication is not commutative. The notes' own product
# q1 q2 = (2 + 3i + k)(4 + 2i + 3j) in both orders, then the same with drawn quaternions.
#   hamilton generate examples/own/01-product-orders.yaml --out out --pdf
title: Quaternion products in both orders
course: Mathematics for Computer Graphics
seed: 1843
variants: 3
exercises:
  - id: notes
    given: {p: "2+3i+k", q: "4+2i+3j"}
    parts:
      pq: "p q"
      qp: "q p"
    statement: "Multiply $p = {{p}}$ and $q = {{q}}$ in both orders. Is $pq = qp$?"
    points: 2
  - id: drawn
    given:
      p: {draw: quaternion, range: [-4, 4]}
      q: {draw: quaternion, range: [-4, 4]}
    parts:
      pq: "p q"
      qp: "q p"
      d: "pq - qp"
    points: 3
