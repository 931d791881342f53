cycle: scara.yaml
catalog: ../../catalogs/examples/catalog.yaml
measured: scara-trace.csv
pds: M400
transmission: P20
added:
  shoulder:
  - effect: coulomb
    side: motor
    params:
      F_c:
        value: 0.05002953546596934
        uncertainty: 0.0005416509101296844
        unit: N*m
      omega_e:
        value: 1.0645982300319272
        uncertainty: 0.40653498243667613
        unit: rad/s
      shape:
        value: 0.0
        uncertainty: 0.0
        unit: '1'
      F_c_at_load:
        value: 0.9305493596670298
        uncertainty: 0.01007470692841213
        unit: N*m
  elbow:
  - effect: coulomb
    side: motor
    params:
      F_c:
        value: 0.04991202364606788
        uncertainty: 0.0005726669756605867
        unit: N*m
      omega_e:
        value: 0.785257624327268
        uncertainty: 0.2565294282867444
        unit: rad/s
      shape:
        value: 0.0
        uncertainty: 0.0
        unit: '1'
      F_c_at_load:
        value: 0.9283636398168627
        uncertainty: 0.010651605747286914
        unit: N*m
