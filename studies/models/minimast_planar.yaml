# NASA Mini-MAST truss in one bending plane: seed 001's a priori PDEMOD model ("Input for the A
# Priori Mini-MAST Model"; numbers in /work/shared/data/minimast_seed_tables.json).
# An 18-bay, 66.24 ft truss as two equivalent Euler-Bernoulli beams, base -> bay 10 -> bay 18,
# with the bay-10 and tip plates as rigid bodies. Only bending about one axis is modelled:
# EA, GJ and the torsional inertia of the seed's input belong to the 3-D model.
#
# Seed 001's body 1 (m = 999999999 slug, I = 1e15 slug ft^2) only stands in for the clamp at
# the base: here it is the support `clamped` at node base.
# Seed 001 measures the offsets of bodies 2 and 3 from the outboard ends of beams 1 and 2, so
# the c.g.s sit on the member ends (rL = rR = 0).
#
# Seed 001, Table 1 (a priori model, bending): 0.7577, 6.506, 28.05, 46.27, 85.65 Hz.
holzer: 1
name: minimast_planar
units: {length: ft, mass: slug, time: s, force: lbf}
members:
  - name: beam1               # base to bay 10
    type: euler_bernoulli
    from: base
    to: bay10
    L: 66.24*10/18            # ft (10 of 18 bays)
    EI: 27565000              # lbf ft^2 (seed's EIx = EIy)
    m: 0.1075                 # slug/ft
  - name: beam2               # bay 10 to bay 18 (the tip)
    type: euler_bernoulli
    from: bay10
    to: bay18
    L: 66.24*8/18             # ft (8 of 18 bays)
    EI: 27565000              # lbf ft^2
    m: 0.1075                 # slug/ft
bodies:
  - name: bay10               # seed's body 2
    at: bay10
    m: 3.391                  # slug
    J: 3.391*0.5^2            # slug ft^2 (seed: Ixx = m2 * 0.5^2)
  - name: tip                 # seed's body 3
    at: bay18
    m: 10.36                  # slug
    J: 10.36*1.5^2            # slug ft^2 (seed: Ixx = m3 * 1.5^2)
supports:
  - at: base                  # seed's body 1: the cantilevered condition
    type: clamped
