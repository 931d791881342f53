cycle: scara.yaml
catalog: ../../catalogs/examples/catalog.yaml
measured: scara-trace.csv
pds: M400
transmission: P20
added:
  shoulder:
  - effect: coulomb
    params:
      F_c:
        value: 0.049688193374592106
        uncertainty: 0.0005715779170146107
        unit: N*m
  elbow:
  - effect: coulomb
    params:
      F_c:
        value: 0.04955511332297927
        uncertainty: 0.0005307214092945209
        unit: N*m
