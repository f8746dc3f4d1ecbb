# Ref. 004: one-at-a-time sweeps of the quarter car (ms 395 kg, mu 38 kg, kt 290 kN/m,
# ct 3100 N s/m) over a 50 mm step: ks 10,000..200,000 by 10,000 at cs = 1,000, then cs
# 500..10,000 by 500 at ks = 100,000 (40 evaluations); criteria the maxima of unsprung
# displacement, sprung displacement, sprung acceleration and unsprung acceleration, all costs
# as the paper states them, Shannon-entropy weights; one TOPSIS pick per axis at the end.
#   sprung submit examples/seed004-sweep-topsis.yaml --watch && sprung show ID
#   sprung decide ID --topsis --axis ks --weights entropy \
#       --criteria wheel_disp:cost body_disp:cost body_acc:cost wheel_acc:cost
# docs/reproductions.md explains why the paper's own pick (150 kN/m) needs its tables' signs.
name: seed004-sweep-topsis
model:
  topology: quarter_car
scenarios:
  - name: step
    duration: 3
    sample_rate: 1000
    excitation: {type: step, parameters: {height: 0.05}}
objectives:
  - {name: body_acc, metric: {output: body_acc, kind: max_abs}}
metrics:
  - {name: wheel_disp, output: wheel_disp, kind: max_abs}
  - {name: body_disp, output: body_disp, kind: max_abs}
  - {name: wheel_acc, output: wheel_acc, kind: max_abs}
algorithm:
  sweep:
    axes:
      - {parameter: ks, start: 10000, stop: 200000, step: 10000, hold: {cs: 1000}}
      - {parameter: cs, start: 500, stop: 10000, step: 500, hold: {ks: 100000}}
    decision:
      weighting: ENTROPY
      criteria:
        - {name: wheel_disp, sense: COST}
        - {name: body_disp, sense: COST}
        - {name: body_acc, sense: COST}
        - {name: wheel_acc, sense: COST}
