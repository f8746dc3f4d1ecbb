# Bayesian optimisation (a Gaussian process per output, log expected improvement, the travel
# limit through its probability of feasibility) on the study of quarter-car-miga.yaml: the
# quarter car of ref. 004 tuned for ride comfort on an ISO 8608 class C road at 72 km/h, the
# suspension travel within 40 mm, in 60 evaluations instead of MIGA's 1,000. The coordinator
# proposes one point per worker at a time (--parallel-evaluations).
#   sprung submit examples/quarter-car-bayesian.yaml --watch
name: quarter-car-bayesian
model:
  topology: quarter_car        # ms 395 kg, mu 38 kg, kt 290 kN/m, ct 3100 N s/m (ref. 004)
variables:
  - {name: ks, lower: 10000, upper: 200000}   # N/m
  - {name: cs, lower: 500, upper: 10000}      # N s/m
scenarios:
  - name: road_c
    duration: 10
    sample_rate: 500
    speed: 20
    excitation: {type: iso8608, road_class: C, parameters: {seed: 1}}
objectives:
  - name: comfort
    metric: {scenario: road_c, output: body_acc, kind: rms}
constraints:
  - name: travel
    metric: {scenario: road_c, output: susp_travel, kind: max_abs}
    op: LESS_EQUAL
    bound: 0.04
metrics:
  - {name: tyre_force_rms, scenario: road_c, output: tyre_force, kind: rms}
algorithm:
  bayesian: {evaluations: 60}
seed: 42
