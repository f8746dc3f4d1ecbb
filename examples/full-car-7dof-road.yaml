# The 7-DOF full vehicle of examples/models/full_car_7dof.yaml (a model defined in the spec,
# docs/models.md) over 10 s of ISO 8608 class C road at 72 km/h. The left and right wheels run
# on two coherent tracks of the same road (coherence exp(-a n B), B the track width), and the
# rear wheels meet the road (a + b) / speed after the front ones. Run it as it is:
#
#   sprung simulate --scenario examples/full-car-7dof-road.yaml
#
# Modes: sprung modal --model examples/models/full_car_7dof.yaml
model:
  definition: models/full_car_7dof.yaml
scenarios:
  - name: road_c
    duration: 10          # s
    sample_rate: 500      # Hz
    speed: 20             # m/s
    excitation:
      type: iso8608
      road_class: C
      # The right-track inputs get track 1 of this road; track_width is their distance.
      parameters: {seed: 3, track_width: 1.55, coherence_decay: 2.0}
metrics:
  - {name: body_acc_rms, output: body_acc, kind: rms}
  - {name: body_acc_wk, output: body_acc, kind: weighted_rms, weighting: Wk}
  - {name: pitch_acc_rms, output: pitch_acc, kind: rms}
  - {name: roll_acc_rms, output: roll_acc, kind: rms}
  - {name: travel_fl_max, output: travel_fl, kind: max_abs}
  - {name: travel_rr_max, output: travel_rr, kind: max_abs}
  - {name: tyre_force_fl_rms, output: tyre_force_fl, kind: rms}
candidates:
  - {id: nominal}
  - {id: firm, parameters: {ks_f: 35000, ks_r: 31000, cs_f: 2600, cs_r: 2300}}
