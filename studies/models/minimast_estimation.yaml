# Seed 001's improved Mini-MAST estimation as a data file (the third stage of the study
# minimast_estimation): the Timoshenko + appendage model updated from the ERA frequencies and
# the static tip deflection. Priors: seed 001's 1 % for frequencies and masses, 2 % for EI and
# GJ, 4 % for the radii of gyration; GA and the appendage (diagonals and hinges, about 37.5 % of
# the truss weight, near 15 Hz) are ours. Run: holzer estimate studies/models/minimast_estimation.yaml
holzer: 1
kind: estimation
model: minimast_clamped.yaml
unknowns:
  - {name: EI, prior: 27565000, rel_sigma: 0.02, lower: 5513000, upper: 137825000,
     sets: [beam1.EIx, beam1.EIy, beam2.EIx, beam2.EIy]}
  - {name: EA, prior: 10530000, rel_sigma: 0.02, lower: 2106000, upper: 52650000,
     sets: [beam1.EA, beam2.EA]}
  - {name: GJ, prior: 2163465, rel_sigma: 0.02, lower: 432693, upper: 10817325,
     sets: [beam1.GJ, beam2.GJ]}
  - {name: m/L, prior: 0.1075, rel_sigma: 0.01, lower: 0.0215, upper: 0.5375,
     sets: [beam1.m, beam2.m]}
  - {name: m18, prior: 10.36, rel_sigma: 0.01, lower: 2.072, upper: 51.8, sets: [body3.m]}
  - {name: m10, prior: 3.391, rel_sigma: 0.01, lower: 0.6782, upper: 16.955, sets: [body2.m]}
  # The polar inertia per length; each bending plane's rotary inertia is half of it.
  - name: I_psi/L
    prior: 0.27
    rel_sigma: 0.01
    lower: 0.054
    upper: 1.35
    sets:
      - beam1.Ip
      - beam2.Ip
      - {parameter: beam1.rIx, coefficient: 0.5}
      - {parameter: beam1.rIy, coefficient: 0.5}
      - {parameter: beam2.rIx, coefficient: 0.5}
      - {parameter: beam2.rIy, coefficient: 0.5}
  # Radii of gyration of the bodies: Jxx = Jyy = m r^2, Jzz = 2 m r^2.
  - name: r18
    prior: 1.5
    rel_sigma: 0.04
    lower: 0.3
    upper: 7.5
    sets:
      - {parameter: body3.Jxx, powers: {m18: 1, r18: 2}}
      - {parameter: body3.Jyy, powers: {m18: 1, r18: 2}}
      - {parameter: body3.Jzz, coefficient: 2, powers: {m18: 1, r18: 2}}
  - name: r10
    prior: 0.5
    rel_sigma: 0.04
    lower: 0.1
    upper: 2.5
    sets:
      - {parameter: body2.Jxx, powers: {m10: 1, r10: 2}}
      - {parameter: body2.Jyy, powers: {m10: 1, r10: 2}}
      - {parameter: body2.Jzz, coefficient: 2, powers: {m10: 1, r10: 2}}
  - {name: GA, prior: 5e6, rel_sigma: 0.5, lower: 1e5, upper: 1e9,
     sets: [beam1.kGAx, beam1.kGAy, beam2.kGAx, beam2.kGAy]}
  - {name: phi_a, prior: 0.375, rel_sigma: 0.1, lower: 0.075, upper: 0.9,
     sets: [beam1.phi_a, beam1.phi_t, beam2.phi_a, beam2.phi_t]}
  # The absorber frequency in Hz; the members take rad/s.
  - name: f_a
    prior: 15
    rel_sigma: 0.1
    lower: 3
    upper: 75
    sets:
      - {parameter: beam1.omega_a, coefficient: "2*3.141592653589793"}
      - {parameter: beam1.omega_t, coefficient: "2*3.141592653589793"}
      - {parameter: beam2.omega_a, coefficient: "2*3.141592653589793"}
      - {parameter: beam2.omega_t, coefficient: "2*3.141592653589793"}
# Seed 001's ERA-improved frequencies [Hz], 1 % standard deviation.
frequencies:
  - {mode: bending, order: 1, hz: 0.864, rel_sigma: 0.01}
  - {mode: torsion, order: 1, hz: 4.19, rel_sigma: 0.01}
  - {mode: bending, order: 2, hz: 6.15, rel_sigma: 0.01}
  - {mode: torsion, order: 2, hz: 22.89, rel_sigma: 0.01}
  - {mode: bending, order: 3, hz: 31.77, rel_sigma: 0.01}
  - {mode: torsion, order: 3, hz: 38.06, rel_sigma: 0.01}
  - {mode: bending, order: 4, hz: 41.8, rel_sigma: 0.01}
  - {mode: torsion, order: 4, hz: 51.55, rel_sigma: 0.01}
  - {mode: torsion, order: 5, hz: 67.27, rel_sigma: 0.01}
  - {mode: bending, order: 5, hz: 67.09, rel_sigma: 0.01}
# The paper prints no deflection: the datum is the a-priori cantilever's tip deflection under
# a 100 lbf tip force, with a 2 % standard deviation (the equivalent of its EI from statics).
statics:
  - name: tip deflection under 100 lbf
    loads: [{at: bay18, force: [100, 0, 0]}]
    at: bay18
    dof: ux
    measured: 0.35146470599673613
    rel_sigma: 0.02
