# Ref. 002: the cab of a commercial vehicle on its four air spring-damper units (cab_6dof),
# a multi-island GA over the 14 force-law coefficients within +-30 % (the seed's Table 6),
# minimising the ISO 2631-1 total value a_v at the seat floor on the general road, with
# roll < 1.5 deg, pitch < 1.2 deg and front travel within 40 mm; then the nominal and the
# optimum are evaluated on all three roads (the seed's Tables 12-14).
#   sprung submit examples/seed002-cab-miga.yaml --watch && sprung show ID
# The seed's roads are measured frame inputs rebuilt by virtual iteration; Sprung has virtual
# iteration (`sprung iterate`) but not the seed's measured records: ISO 8608 profiles stand in (general: class A, cobblestone: class B, Belgian pave:
# class C), left and right tracks independent, the rear axle on the front's track (the model
# delays the rear channels by the wheelbase). A road profile at the cab mounts skips the
# chassis that filters the seed's frame inputs, so absolute levels are far above the seed's
# (docs/reproductions.md): compare the changes, not the values. To optimise on another road, swap it into
# `scenarios`. Small settings: 2 islands x 5 x 4 generations (40 evaluations, 4 s of road);
# full size: miga {} (Isight's 10 x 10 x 10) and 20 s of road.
name: seed002-cab-miga
model:
  topology: cab_6dof
variables:
  - {name: front_k1, lower: 1980.3, upper: 3677.7}   # nominal 2829
  - {name: front_k2, lower: -1.755e+06, upper: -945000}   # nominal -1.35e+06
  - {name: front_k3, lower: 8.869e+07, upper: 1.6471e+08}   # nominal 1.267e+08
  - {name: rear_k, lower: 23359, upper: 43381}   # nominal 33370
  - {name: rear_d, lower: -1.04975e+08, upper: -5.6525e+07}   # nominal -8.075e+07
  - {name: rear_e, lower: 1.0801e+10, upper: 2.0059e+10}   # nominal 1.543e+10
  - {name: rear_f, lower: 1.0059e+07, upper: 1.8681e+07}   # nominal 1.437e+07
  - {name: rear_g, lower: 2.0272e+09, upper: 3.7648e+09}   # nominal 2.896e+09
  - {name: front_damper_c, lower: -59.6852, upper: -32.1382}   # nominal -45.9117
  - {name: front_damper_eta, lower: -180.7, upper: -97.3}   # nominal -139
  - {name: front_damper_n, lower: 0.52171, upper: 0.96889}   # nominal 0.7453
  - {name: rear_damper_c, lower: -983.614, upper: -529.638}   # nominal -756.626
  - {name: rear_damper_eta, lower: -5.5497, upper: -2.9883}   # nominal -4.269
  - {name: rear_damper_n, lower: 0.32382, upper: 0.60138}   # nominal 0.4626
scenarios:
  - name: general
    duration: 4
    sample_rate: 200
    speed: 13.9
    excitation: {type: step, parameters: {height: 0}}   # lateral and longitudinal still
    channels:
      fl: {type: iso8608, road_class: A, parameters: {seed: 1}}
      rl: {type: iso8608, road_class: A, parameters: {seed: 1}}
      fr: {type: iso8608, road_class: A, parameters: {seed: 2}}
      rr: {type: iso8608, road_class: A, parameters: {seed: 2}}
objectives:
  - {name: a_v, metric: {output: "seat_x_acc,seat_y_acc,seat_z_acc", kind: total_value}}
constraints:
  - {name: roll_deg, metric: {output: roll_angle, kind: max_abs_deg}, op: LESS_EQUAL, bound: 1.5}
  - {name: pitch_deg, metric: {output: pitch_angle, kind: max_abs_deg}, op: LESS_EQUAL, bound: 1.2}
  - {name: fl_travel, metric: {output: fl_travel, kind: max_abs}, op: LESS_EQUAL, bound: 0.04}
  - {name: fr_travel, metric: {output: fr_travel, kind: max_abs}, op: LESS_EQUAL, bound: 0.04}
algorithm:
  miga: {islands: 2, subpopulation_size: 5, generations: 4, constraint_handling: FEASIBILITY}
validation:
  designs: BEST
  scenarios:
  - name: general
    duration: 4
    sample_rate: 200
    speed: 13.9
    excitation: {type: step, parameters: {height: 0}}   # lateral and longitudinal still
    channels:
      fl: {type: iso8608, road_class: A, parameters: {seed: 1}}
      rl: {type: iso8608, road_class: A, parameters: {seed: 1}}
      fr: {type: iso8608, road_class: A, parameters: {seed: 2}}
      rr: {type: iso8608, road_class: A, parameters: {seed: 2}}
  - name: cobblestone
    duration: 4
    sample_rate: 200
    speed: 13.9
    excitation: {type: step, parameters: {height: 0}}   # lateral and longitudinal still
    channels:
      fl: {type: iso8608, road_class: B, parameters: {seed: 3}}
      rl: {type: iso8608, road_class: B, parameters: {seed: 3}}
      fr: {type: iso8608, road_class: B, parameters: {seed: 4}}
      rr: {type: iso8608, road_class: B, parameters: {seed: 4}}
  - name: belgian_pave
    duration: 4
    sample_rate: 200
    speed: 13.9
    excitation: {type: step, parameters: {height: 0}}   # lateral and longitudinal still
    channels:
      fl: {type: iso8608, road_class: C, parameters: {seed: 5}}
      rl: {type: iso8608, road_class: C, parameters: {seed: 5}}
      fr: {type: iso8608, road_class: C, parameters: {seed: 6}}
      rr: {type: iso8608, road_class: C, parameters: {seed: 6}}
  metrics:
    - {name: a_v, output: "seat_x_acc,seat_y_acc,seat_z_acc", kind: total_value}
    - {name: vdv_z, output: seat_z_acc, kind: vdv, weighting: wk}
    - {name: az_rms, output: seat_z_acc, kind: weighted_rms, weighting: wk}
  checks:
    - {name: roll_deg, metric: {output: roll_angle, kind: max_abs_deg}, op: LESS_EQUAL, bound: 1.5}
    - {name: pitch_deg, metric: {output: pitch_angle, kind: max_abs_deg}, op: LESS_EQUAL, bound: 1.2}
    - {name: fl_travel, metric: {output: fl_travel, kind: max_abs}, op: LESS_EQUAL, bound: 0.04}
    - {name: fr_travel, metric: {output: fr_travel, kind: max_abs}, op: LESS_EQUAL, bound: 0.04}
seed: 2
batch_size: 5
