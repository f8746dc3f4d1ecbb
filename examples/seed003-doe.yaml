# Ref. 003: 2^3 full factorial on the quarter car, spring K (18,000 / 26,000 N/m), damping C
# (418 / 673 N s/m), sprung mass M (41 / 81 kg), two replicates as two blocks (the paper's
# cam speeds), randomised run order; response RMS sprung-mass acceleration over a half-sine
# bump; the paper's model K, C, M, K*M, C*M, K*C*M; the response optimiser minimises it.
#   sprung submit examples/seed003-doe.yaml --watch && sprung show ID
# The paper's own 16 runs, offline:
#   sprung doe analyze coordinator/analysis/testdata/seed003_table3.csv --response RC \
#       --factors K,C,M --block Block --terms K,C,M,K*M,C*M,K*C*M
# A simulation is deterministic, so the replicates agree and the blocks carry nothing: the
# residual is the dropped K*C term alone.
name: seed003-doe
model:
  topology: quarter_car
  parameters: {mu: 38}
variables:
  - {name: ks, lower: 18000, upper: 26000}
  - {name: cs, lower: 418, upper: 673}
  - {name: ms, lower: 41, upper: 81}
scenarios:
  - name: bump
    duration: 3
    sample_rate: 500
    speed: 2
    excitation: {type: bump, parameters: {height: 0.02, length: 0.3}}
objectives:
  - {name: rms_acc, metric: {scenario: bump, output: body_acc, kind: rms}}
algorithm:
  doe:
    replicates: 2
    blocks: 2
    terms: [ks, cs, ms, ks*ms, cs*ms, ks*cs*ms]
    optimize: [{response: rms_acc, goal: MINIMIZE}]
seed: 3
