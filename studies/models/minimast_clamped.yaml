# Mini-MAST a-priori PDEMOD model (seed 001), clamped at the base: minimast.yaml with body 1
# (the 1e9 slug base standing for the cantilever) replaced by a clamped support, as statics
# need (the two agree to 1e-7 in frequency). Two 3-D beams and two rigid bodies; English units.
holzer: 1
kind: network
name: minimast_clamped
units: {length: ft, mass: slug, time: s, force: lbf}
nodes:
  - {name: base, x: 0, y: 0, z: 0}
  - {name: bay10, x: 0, y: 0, z: "66.24*10/18"}
  - {name: bay18, x: 0, y: 0, z: 66.24}
members:
  - name: beam1
    from: base
    to: bay10
    EIx: 27565000
    EIy: 27565000
    EA: 10530000
    GJ: 2163465
    m: 0.1075
    Ip: 0.27
    ref: [1, 0, 0]
  - name: beam2
    from: bay10
    to: bay18
    EIx: 27565000
    EIy: 27565000
    EA: 10530000
    GJ: 2163465
    m: 0.1075
    Ip: 0.27
    ref: [1, 0, 0]
bodies:
  - {name: body2, at: bay10, m: 3.391, Jxx: "3.391*0.5^2", Jyy: "3.391*0.5^2",
     Jzz: "2*3.391*0.5^2"}
  - {name: body3, at: bay18, m: 10.36, Jxx: "10.36*1.5^2", Jyy: "10.36*1.5^2",
     Jzz: "2*10.36*1.5^2"}
supports:
  - {at: base, type: clamped}
