# Identification on real measurements: Dyke's MR damper white-noise test (NEES-2012-1158,
# Experiment 3, DOI 10.4231/D3V11VM6X; examples/data/mr-damper-dyke). The damper is mounted
# on a component test rig: the measured displacement D (cm) is imposed, the force F (N) is the
# output, the command voltage Y scales the "scaled" connection. Start from F = c V + k D + f0 and
# let the loop find what is missing (docs/identification.md).
#
#   sprung identify examples/identify-mr-damper.yaml --report mr-damper.html
name: MR damper (Dyke, ranran_50)
model:
  topology: component_test
records:
  - name: ranran_50
    csv: data/mr-damper-dyke/ranran_50.csv
    time_column: t
    resample_hz: 1000   # the file's time column is printed to 0.1 ms, so resample onto a grid
    t_max: 4
inputs:
  - {column: D, target: displacement, scale: 0.01}   # cm -> m
  - {column: Y, target: command}                     # V
outputs:
  - {column: F, target: force}                       # N
parameters:
  - {name: c, lower: 0, upper: 50000, initial: 5000}
  - {name: k, lower: -100000, upper: 100000, initial: 0}
  - {name: f0, lower: -1000, upper: 1000, initial: 0}
fit: {record: ranran_50, t_start: 0.5, t_end: 3}
validation: {record: ranran_50, t_start: 3, t_end: 4}
sites:
  connections: [assembly]
  scaled_connection: scaled
  deflection_output: displacement
  force_output: force
  command_output: command
  damping_parameter: c
  lag_input: command      # the field follows the voltage with a lag (input_lag candidate)
budget:
  islands: 4
  island_size: 10
  generations: 2
  lm_iterations: 15
  screen_lm_iterations: 3
  max_refits: 2
  max_effects: 6           # the loop stops by itself after five (no candidate accepted)
