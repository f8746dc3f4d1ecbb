# A whole sprung.v1.EvaluateRequest (protobuf JSON mapping, written as YAML): the quarter car
# (ref. 004 sports-car corner) over 10 s of ISO 8608 class C road at 72 km/h, with three
# damper settings. Run it as it is:
#
#   sprung simulate --scenario examples/quarter-car-iso8608.yaml
#   sprung evaluate --worker 127.0.0.1:50051 --scenario examples/quarter-car-iso8608.yaml
#
# Units are SI (see `sprung models quarter_car`).
model:
  topology: quarter_car
scenarios:
  - name: road_c
    duration: 10          # s
    sample_rate: 1000     # Hz, rate of outputs and metrics
    speed: 20             # m/s
    excitation:
      type: iso8608
      road_class: C       # Gd(n0) = 256e-6 m^3
      parameters:
        seed: 1           # same seed, same road: candidates see identical roughness
metrics:
  # Ride comfort: RMS body acceleration and its PSD in three bands (mean square, (m/s^2)^2):
  # body bounce (0.5-4 Hz), the band where people are most sensitive to vertical vibration
  # (4-8 Hz, ISO 2631) and up to wheel hop (8-20 Hz).
  - {name: body_acc_rms, output: body_acc, kind: rms}
  - {name: body_acc_psd_0.5_4, output: body_acc, kind: psd_band, f_low: 0.5, f_high: 4}
  - {name: body_acc_psd_4_8, output: body_acc, kind: psd_band, f_low: 4, f_high: 8}
  - {name: body_acc_psd_8_20, output: body_acc, kind: psd_band, f_low: 8, f_high: 20}
  # Packaging and road holding.
  - {name: susp_travel_rms, output: susp_travel, kind: rms}
  - {name: susp_travel_max, output: susp_travel, kind: max_abs}
  - {name: tyre_force_rms, output: tyre_force, kind: rms}
candidates:
  - id: soft
    parameters: {cs: 1500}
  - id: nominal
    parameters: {}
  - id: firm
    parameters: {cs: 5000}
