# A multi-island GA tuning the suspension and the seat of the 8-DOF full vehicle with the
# driver's seat (examples/models/full_car_seat_8dof.yaml, a model defined in the spec) for the
# driver's comfort: the Wk-weighted RMS seat acceleration (ISO 2631-1) on an ISO 8608 class C
# road at 72 km/h, with the suspension and seat travel kept within their limits.
#   sprung submit examples/full-car-seat-miga.yaml --watch
name: full-car-seat-miga
model:
  definition: models/full_car_seat_8dof.yaml
variables:
  - {name: ks_f, lower: 15000, upper: 45000}    # N/m per corner
  - {name: ks_r, lower: 15000, upper: 45000}
  - {name: cs_f, lower: 800, upper: 4000}       # N s/m per corner
  - {name: cs_r, lower: 800, upper: 4000}
  - {name: k_seat, lower: 20000, upper: 90000}  # N/m
  - {name: c_seat, lower: 200, upper: 2500}     # N s/m
scenarios:
  - name: road_c
    duration: 8
    sample_rate: 200
    speed: 20
    excitation: {type: iso8608, road_class: C, parameters: {seed: 1, track_width: 1.55}}
objectives:
  - name: seat_comfort
    metric: {scenario: road_c, output: seat_acc, kind: weighted_rms, weighting: Wk}
constraints:
  - name: travel_front
    metric: {scenario: road_c, output: travel_fl, kind: max_abs}
    op: LESS_EQUAL
    bound: 0.05
  - name: travel_rear
    metric: {scenario: road_c, output: travel_rl, kind: max_abs}
    op: LESS_EQUAL
    bound: 0.05
  - name: seat_travel
    metric: {scenario: road_c, output: seat_travel, kind: max_abs}
    op: LESS_EQUAL
    bound: 0.03
metrics:
  - {name: body_acc_rms, scenario: road_c, output: body_acc, kind: rms}
  - {name: floor_acc_wk, scenario: road_c, output: floor_acc, kind: weighted_rms, weighting: Wk}
algorithm:
  miga: {islands: 4, subpopulation_size: 10, generations: 6, constraint_handling: FEASIBILITY}
seed: 7
batch_size: 20
