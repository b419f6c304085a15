# The uniform cantilever of cantilever.yaml with a point mass at its tip (mass ratio
# mu = M / (m L) = 1, no rotary inertia). Frequencies omega_n = x_n^2 rad/s, x_n the roots of
# 1 + cos x cosh x + mu x (cos x sinh x - sin x cosh x) = 0 (1.2479, 4.0311, 7.1341, ...).
holzer: 1
name: cantilever_tip_mass
units: {length: m, mass: kg, time: s, force: N}
members:
  - name: beam
    type: euler_bernoulli
    from: root
    to: tip
    L: 1.0      # m
    EI: 1.0     # N m^2
    m: 1.0      # kg/m
bodies:
  - name: tip
    at: tip
    m: 1.0      # kg
    J: 0.0      # kg m^2, about the c.g., which sits at the beam's end (rL = rR = 0)
supports:
  - at: root
    type: clamped
