# Identification on synthetic measurements with an undeclared effect: a ref. 004 quarter car
# whose suspension hits a progressive compression bump stop 12 mm from the ride position
# (k = 4e7 N/m^2, exponent 2). The record examples/data/quarter-car-bump-stop.csv was made by
# an independent simulator (examples/data/quarter-car-bump-stop.py, numpy RK4) with 1 % white
# measurement noise. The nominal model is linear; the loop must find the stop.
#
#   sprung identify examples/identify-quarter-car-bump-stop.yaml --report qc.html
name: quarter car with a hidden bump stop
model:
  topology: quarter_car
records:
  - name: drive
    csv: data/quarter-car-bump-stop.csv
    time_column: t
inputs:
  - {column: road, target: road}
outputs:
  - {column: body_acc, target: body_acc}
  - {column: susp_travel, target: susp_travel}
parameters:
  - {name: ks, lower: 10000, upper: 60000, initial: 20000}
  - {name: cs, lower: 500, upper: 8000, initial: 2000}
fit: {record: drive, t_start: 0, t_end: 5}
validation: {record: drive, t_start: 5}
sites:
  connections: [suspension]
  deflection_output: susp_travel
  force_output: susp_force
  damping_parameter: cs
budget:
  generations: 3
  lm_iterations: 50
