# "Show that q (conj(q) r) = |q|^2 r": both sides asked as parts, so a student who gets the
# same answer twice has shown it. From notes 1.5: q conj(q) = |q|^2.
#   hamilton generate examples/own/10-identity.yaml --out out --pdf
title: An identity, both sides
course: Mathematics for Computer Graphics
seed: 7
variants: 3
exercises:
  - id: show
    given:
      q: {draw: quaternion, range: [-2, 2]}
      r: {draw: point, range: [-3, 3]}
    parts:
      lhs: "vec(q (conj(q) r))"      # vec: the pure quaternion as a point, like the other side
      rhs: "abs(q)^2 r"
    statement: "Let $q = {{q}}$ and $r = {{r}}$. Show that $q\\,(\\bar q\\, r) = |q|^2\\, r$ by working out both sides."
    draw: {zero_components: false}
    points: 2
