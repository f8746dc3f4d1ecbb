# NSGA-II on the 7-DOF full vehicle of examples/models/full_car_7dof.yaml (a model defined in
# the spec, docs/models.md): ride comfort (the Wk-weighted body acceleration, ISO 2631-1)
# against road holding (the RMS dynamic tyre force at the front left wheel) on an ISO 8608
# class C road at 72 km/h, the wheels on two coherent tracks and the rear axle delayed by the
# wheelbase, with the front suspension travel kept within 50 mm.
#   sprung submit examples/full-car-7dof-nsga2.yaml --watch
name: full-car-7dof-nsga2
model:
  definition: models/full_car_7dof.yaml
variables:
  - {name: ks_f, lower: 15000, upper: 45000}   # N/m per corner
  - {name: ks_r, lower: 15000, upper: 45000}
  - {name: cs_f, lower: 800, upper: 4000}      # N s/m per corner
  - {name: cs_r, lower: 800, upper: 4000}
scenarios:
  - name: road_c
    duration: 6
    sample_rate: 200
    speed: 20
    excitation: {type: iso8608, road_class: C, parameters: {seed: 2, track_width: 1.55}}
objectives:
  - name: comfort
    metric: {scenario: road_c, output: body_acc, kind: weighted_rms, weighting: Wk}
  - name: road_holding
    metric: {scenario: road_c, output: tyre_force_fl, kind: rms}
constraints:
  - name: travel_front
    metric: {scenario: road_c, output: travel_fl, kind: max_abs}
    op: LESS_EQUAL
    bound: 0.05
metrics:
  - {name: roll_acc_rms, scenario: road_c, output: roll_acc, kind: rms}
  - {name: pitch_acc_rms, scenario: road_c, output: pitch_acc, kind: rms}
algorithm:
  nsga2: {population_size: 20, generations: 8}
seed: 11
batch_size: 20
