# A sample sheet spec: every family of CONTRACT.md, the lecture notes' own examples as
# fixed parameters (the same in every variant) and the rest drawn per variant.
#   hamilton generate examples/sheet.yaml --out out --pdf
title: Quaternions and rotations, sheet 3
course: Mathematics for Computer Graphics
seed: 2026
variants: 4
exercises:
  # --- complex numbers ---------------------------------------------------------
  - id: c1
    family: complex.add
  - id: c2
    family: complex.sub
  - id: c3
    family: complex.mul
  - id: c4
    family: complex.div
  - id: c5
    family: complex.reciprocal
  - id: c6
    family: complex.conjugate
  - id: c7
    family: complex.modulus
  - id: polar1                      # notes 1.3, exercise i
    family: complex.polar
    params: {z: "3+3i"}
    diagram: true
  - id: polar2                      # notes 1.3, exercise ii
    family: complex.polar
    params: {z: "2+2sqrt(3)i"}
  - id: polar3                      # notes 1.3, exercise iii, principal value in (-pi, pi]
    family: complex.polar
    params: {z: "-sqrt(6)-sqrt(2)i", argument: "(-pi,pi]"}
  - id: polar4
    family: complex.polar
  - id: turn1                       # notes 1.3: z1 = 1 + i turned through pi/2
    family: complex.rotate
    params: {z: "1+i", angle: "90deg"}
    diagram: true
  - id: turn2
    family: complex.rotate
  - id: pow1                        # De Moivre: (1 + i)^5 through the polar form
    family: complex.power
    params: {z: "1+i", n: "5"}
    diagram: true
  - id: pow2
    family: complex.power
  # --- quaternion algebra ----------------------------------------------------------
  - id: q1
    family: quaternion.add
  - id: q2
    family: quaternion.sub
  - id: prod1                       # notes 1.5, first product example
    family: quaternion.product
    params: {p: "2+3i+k", q: "4+2i+3j"}
  - id: prod2                       # notes 1.5, second product example
    family: quaternion.product
    params: {p: "1-2i+j+3k", q: "2i-j+4k"}
    grading: {mode: exact}
    points: 2
  - id: comb1                       # notes 1.5: 2 q1 - 4 q2
    family: quaternion.combine
    params: {a: 2, p: "2+i+3j", b: -4, q: "-1+4i-2j+k"}
  - id: q3
    family: quaternion.conjugate
  - id: inv1                        # notes 1.5: inverse of 2 - 3i + j + 4k
    family: quaternion.inverse
    params: {q: "2-3i+j+4k"}
    points: 2
  - id: q4
    family: quaternion.modulus
  - id: sand1                       # notes 1.5, exercise: q1 q2 conj(q1)
    family: quaternion.sandwich
    params: {p: "1+i-4j+6k", q: "2+4i+3k"}
    points: 3
  - id: unit1                       # normalising: keeping quaternions of length 1
    family: quaternion.normalise
  # --- rotations -----------------------------------------------------------------------
  - id: r1
    family: rotation.quaternion
  - id: rot1                        # notes 1.7, first example
    family: rotation.point
    params: {point: "(1,2,3)", axis: "(1,1,1)", angle: "120deg"}
    grading: {mode: numeric, tolerance: 0.001}
    points: 3
    diagram: true
  - id: rot2                        # notes 1.7, second example
    family: rotation.point
    params: {point: "(1,2,3)", axis: "(0,0,1)", angle: "90deg"}
    points: 3
  - id: tri1                        # notes 1.7, exercise: the triangle ABC
    family: rotation.triangle
    params: {a: "(1,-1,0)", b: "(2,1,-1)", c: "(-1,1,2)", axis: "(0,0,1)", angle: "60deg"}
    partial: components
    points: 4
    diagram: true
  - id: r2
    family: rotation.point
    points: 3
  - id: r3
    family: rotation.compose
    points: 3
  - id: r4
    family: rotation.matrix
    points: 3
  # --- orientations: the notes' last chapter ----------------------------------------
  - id: aa1                         # axis and angle back from q, with w < 0 so -q is needed
    family: rotation.axis_angle
    params: {q: "-1/2+1/2i+1/2j+1/2k"}
    points: 2
    diagram: true
  - id: aa2
    family: rotation.axis_angle
    points: 2
  - id: mat1                        # a matrix whose largest diagonal term is R11: the x branch
    family: rotation.from_matrix
    params: {matrix: "[[1,0,0],[0,0,-1],[0,1,0]]"}
    points: 3
  - id: mat2
    family: rotation.from_matrix
    points: 3
  - id: eul1
    family: rotation.euler
    params: {yaw: "90deg", pitch: "60deg", roll: "-90deg"}
    points: 3
  - id: gim1
    family: rotation.gimbal
    params: {yaw: "30deg", roll: "300deg"}
    points: 2
  - id: slerp1                      # q1.q2 < 0: the shorter arc goes to -q2
    family: rotation.slerp
    params: {axis1: "(0,0,1)", angle1: "0deg", axis2: "(0,0,1)", angle2: "270deg", t: "1/3"}
    points: 3
    diagram: true
  - id: slerp2
    family: rotation.slerp
    points: 3
  - id: roots1                      # the cube roots of 8i: a triangle on |w| = 2
    family: complex.roots
    params: {z: "8i", n: "3"}
    points: 3
    diagram: true
  - id: roots2
    family: complex.roots
    points: 3
