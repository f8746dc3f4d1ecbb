# Ref. 000 (Kaldas et al.): weighting study of the damper top mount on the top-mount quarter
# vehicle. Six cost terms, each normalised by the nominal mount (q_i = qbar_i / qn_i):
#   q1..q3 PSD of body acceleration 0-20, 20-50, 50-80 Hz (ride), q4 PSD of the top-mount
#   deflection (TMD) 0-80 Hz on an ISO 8608 class C road at 60 km/h; q5 peak-to-peak body
#   acceleration and q6 peak-to-peak TMD over a 30 mm x 400 mm cleat (harshness).
# Weight sets (docs/references.md, 000): q4 = q6 = 1 always; ride q2 = q3 = q5 = 0, q1 in 0.2..1.0
# (the grid); harshness q1 = 0, q2 = q3 = q5 in 0.2..1.0; combined all 1. One MIGA each.
#   sprung submit examples/seed000-weighting.yaml --watch && sprung show ID
# Small settings (11 vectors x 2 islands x 5 x 5 = 550 evaluations, about a minute on two
# workers). Full size: miga {} (Isight's 10 x 10 x 10), road duration 20 s at 1000 Hz.
name: seed000-weighting
model:
  topology: quarter_car_top_mount
variables:                                    # the mount (nominal: 5e5, 0, 2e10, 30, 1)
  - {name: ke1, lower: 2.5e5, upper: 1.5e6}   # N/m
  - {name: ke2, lower: -5e7, upper: 5e7}      # N/m^2
  - {name: ke3, lower: 0, upper: 6e10}        # N/m^3
  - {name: ffr_max, lower: 5, upper: 90}      # N
  - {name: fd, lower: 0.3, upper: 3}          # ref. 000's Fd
scenarios:
  - name: road
    duration: 4
    sample_rate: 500
    speed: 16.7
    excitation: {type: iso8608, road_class: C, parameters: {seed: 1}}
  - name: cleat
    duration: 1
    sample_rate: 500
    speed: 16.7
    excitation: {type: cleat, parameters: {height: 0.03, length: 0.4}}
objectives:
  - {name: q1_acc_0_20, normalize_by_nominal: true,
     metric: {scenario: road, output: body_acc, kind: psd_band, f_low: 0.5, f_high: 20}}
  - {name: q2_acc_20_50, normalize_by_nominal: true,
     metric: {scenario: road, output: body_acc, kind: psd_band, f_low: 20, f_high: 50}}
  - {name: q3_acc_50_80, normalize_by_nominal: true,
     metric: {scenario: road, output: body_acc, kind: psd_band, f_low: 50, f_high: 80}}
  - {name: q4_tmd_0_80, normalize_by_nominal: true,
     metric: {scenario: road, output: tmd, kind: psd_band, f_low: 0.5, f_high: 80}}
  - {name: q5_cleat_acc_pp, normalize_by_nominal: true,
     metric: {scenario: cleat, output: body_acc, kind: peak_to_peak}}
  - {name: q6_cleat_tmd_pp, normalize_by_nominal: true,
     metric: {scenario: cleat, output: tmd, kind: peak_to_peak}}
metrics:
  - {name: acc_rms, scenario: road, output: body_acc, kind: rms}
  - {name: tmd_rms, scenario: road, output: tmd, kind: rms}
algorithm:
  weighting:
    weights:
      - {name: harsh 0.2, values: [0, 0.2, 0.2, 1, 0.2, 1]}
      - {name: harsh 0.4, values: [0, 0.4, 0.4, 1, 0.4, 1]}
      - {name: harsh 0.6, values: [0, 0.6, 0.6, 1, 0.6, 1]}
      - {name: harsh 0.8, values: [0, 0.8, 0.8, 1, 0.8, 1]}
      - {name: harsh 1.0, values: [0, 1, 1, 1, 1, 1]}
      - {name: combined, values: [1, 1, 1, 1, 1, 1]}
    grid:                                     # ride: q1 varies, the others fixed
      - {values: [0.2, 0.4, 0.6, 0.8, 1.0]}
      - {values: [0]}
      - {values: [0]}
      - {values: [1]}
      - {values: [0]}
      - {values: [1]}
    miga: {islands: 2, subpopulation_size: 5, generations: 5}
    stiffness_frequencies_hz: [1, 2, 5, 10, 20, 30, 50, 80, 100]
    stiffness_amplitude: 0.0005               # 0.5 mm, the TMD's order on the road
seed: 7
batch_size: 8
