# A uniform Euler-Bernoulli cantilever in dimensionless units: clamped at root, free at tip.
# Natural frequencies omega_n = x_n^2 sqrt(EI / (m L^4)) = x_n^2 rad/s, x_n the roots of
# cos x cosh x = -1 (1.8751, 4.6941, 7.8548, ...).
#   holzer modes cantilever.yaml --wrt beam.EI
holzer: 1
name: cantilever
units: {length: m, mass: kg, time: s, force: N}
members:
  - name: beam
    type: euler_bernoulli
    from: root
    to: tip
    L: 1.0      # m
    EI: 1.0     # N m^2
    m: 1.0      # kg/m
supports:
  - at: root
    type: clamped
