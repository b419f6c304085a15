# A 2 m stretch of rail (about a UIC60: EI = 6.4e6 N m^2, m = 60 kg/m) on a Winkler foundation
# k = 4e7 N/m^2, continued to x -> -inf and x -> +inf by semi-infinite members (tails): an
# infinite rail. Foundation cut-off sqrt(k / m) = 816.5 rad/s: below it (and statically) the
# response decays along the tails; above it the tails radiate and the response is complex.
#   holzer response rail_tails.yaml --force rail@1=1e5 --at rail@1 --at right@2 --omega 1500
holzer: 1
name: rail_tails
units: {length: m, mass: kg, time: s, force: N}
members:
  - {name: rail, from: a, to: b, L: 2.0, EI: 6.4e6, m: 60, k: 4e7}
tails:
  - {name: left, at: a, direction: -1, EI: 6.4e6, m: 60, k: 4e7}
  - {name: right, at: b, direction: 1, EI: 6.4e6, m: 60, k: 4e7}
