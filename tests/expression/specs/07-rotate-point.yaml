# Sections 1.6-1.7: rotate a point r by q r q^-1 with q = cos(theta/2) + sin(theta/2) n.
title: Rotations 1 - rotating a point
seed: 120
variants: 5
exercises:
  - id: notes-example-1
    given: {r: "(1,2,3)", u: "(1,1,1)", t: 120deg}
    parts:
      q: "rotor(u, t)"
      qinv: "inv(q)"
      qr: "q r"
      image: "vec(qr qinv)"
    follow-through: true
  - id: notes-example-2
    given: {r: "(1,2,3)", u: "(0,0,1)", t: 90deg}
    parts:
      q: "rotor(u, t)"
      image: "rotate(r, q)"
  - id: drawn
    given:
      r: "(2,-1,3)"
      u: {draw: axis}
      t: {draw: angle, from: [60deg, 90deg, 120deg, 180deg]}
    parts:
      q: "rotor(u, t)"
      image: "rotate(r, q)"
      back: "rotate(image, inv(q))"
  - id: three-argument
    given:
      u: {draw: axis}
      t: {draw: angle, from: [30deg, 45deg, 60deg]}
    ask: "rotate((1,0,0), u, t)"
  - id: radians
    given: {r: "(3,0,4)", u: "(0,1,0)", t: "2pi/3"}
    ask: "rotate(r, u, t)"
