# Multi-island GA (Isight MIGA defaults: 10 islands x 10 individuals x 10 generations) tuning
# the quarter car of ref. 004 for ride comfort on an ISO 8608 class C road at 72 km/h, with
# the suspension travel kept within 40 mm.
#   sprung submit examples/quarter-car-miga.yaml --watch
name: quarter-car-miga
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
  # Isight defaults, with Deb's feasibility rules so the best design is never outside the
  # travel limit (the default PENALTY handling may settle a hair beyond an active bound).
  miga: {constraint_handling: FEASIBILITY}
seed: 42
batch_size: 10
