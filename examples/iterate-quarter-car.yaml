# Virtual iteration (ref. 002): the road under a ref. 004 quarter car, reconstructed from the
# body acceleration it caused. The record examples/data/quarter-car-body-acc.csv was made by
# an independent simulator (examples/data/quarter-car-body-acc.py, numpy RK4) driven by a
# known 1-12 Hz road; its road column is left out of the spec and kept for comparison.
#
#   sprung iterate examples/iterate-quarter-car.yaml --csv road.csv
name: quarter car road from body acceleration
model:
  topology: quarter_car
record:
  name: drive
  csv: data/quarter-car-body-acc.csv
  time_column: t
outputs:
  - {column: body_acc, target: body_acc}
inputs: [road]
# Half of each correction: the error halves at every iteration down to the floor of the two
# solvers' difference (about 0.4 %); gain 1 gets there in two iterations.
iterations: 8
gain: 0.5
f_low: 0.8   # Hz: the FRF of road to body acceleration has no gain at DC
f_high: 15
