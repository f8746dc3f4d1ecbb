# The one spec every identification case runs with (bench/identification/run-cases): masses
# and tyre known (the quarter_car defaults), ks and cs free, effects undeclared, the library
# and budget at their defaults. CASE is replaced by the case's name.
name: CASE
model:
  topology: quarter_car
records:
  - name: drive
    csv: CASE.csv
    time_column: t
inputs:
  - {column: road, target: road}
outputs:
  - {column: body_acc, target: body_acc}
  - {column: susp_travel, target: susp_travel}
parameters:
  - {name: ks, lower: 5000, upper: 100000, initial: 20000}
  - {name: cs, lower: 300, upper: 10000, initial: 2000}
fit: {record: drive, t_start: 1, t_end: 7}
validation: {record: drive, t_start: 7}
sites:
  connections: [suspension]
  deflection_output: susp_travel
  force_output: susp_force
  damping_parameter: cs
