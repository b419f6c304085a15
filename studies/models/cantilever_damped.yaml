# A damped 3-D cantilever in dimensionless units, for `holzer roots`: clamped at its root,
# viscous damping per length on both bending planes (cx, cy), Kelvin-Voigt damping of every
# stiffness (eta) and a dashpot to the ground at the tip (x). Undamped, its bending roots are
# x_n^2 sqrt(EI / (m L^4)) (x_n the roots of cos x cosh x = -1: 1.8751, 4.6941, ...); with the
# viscous damping alone each would be s = -c / 2m +- i sqrt(omega_n^2 - (c / 2m)^2).
#   holzer roots cantilever_damped.yaml --fmax 30 --wrt 'beam.c*,tipdashpot.cx'
holzer: 1
kind: network
name: cantilever_damped
units: {length: m, mass: kg, time: s, force: N}
nodes:
  - {name: root, x: 0, y: 0, z: 0}
  - {name: tip, x: 0, y: 0, z: 1}
members:
  - name: beam
    from: root
    to: tip
    EIx: 1.0      # N m^2
    EIy: 2.3
    EA: 50.0      # N
    GJ: 8.0       # N m^2
    m: 1.0        # kg/m
    Ip: 0.1       # kg m
    cx: 0.3       # N s/m^2
    cy: 0.3
    eta: 0.001    # s
    ref: [1, 0, 0]
springs:
  - {name: tipdashpot, at: tip, cx: 0.5}   # N s/m
supports:
  - {at: root, type: clamped}
