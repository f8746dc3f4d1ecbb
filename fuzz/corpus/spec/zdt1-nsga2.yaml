# NSGA-II on ZDT1 with 30 variables: the optimiser's yardstick. The true front is
# f2 = 1 - sqrt(f1), whose hypervolume with reference point (11, 11) is 120 + 2/3.
#   sprung submit examples/zdt1-nsga2.yaml --watch
name: zdt1-nsga2
model:
  topology: zdt1
  parameters: {n: 30}
variables:
  - {name: x1, lower: 0, upper: 1}
  - {name: x2, lower: 0, upper: 1}
  - {name: x3, lower: 0, upper: 1}
  - {name: x4, lower: 0, upper: 1}
  - {name: x5, lower: 0, upper: 1}
  - {name: x6, lower: 0, upper: 1}
  - {name: x7, lower: 0, upper: 1}
  - {name: x8, lower: 0, upper: 1}
  - {name: x9, lower: 0, upper: 1}
  - {name: x10, lower: 0, upper: 1}
  - {name: x11, lower: 0, upper: 1}
  - {name: x12, lower: 0, upper: 1}
  - {name: x13, lower: 0, upper: 1}
  - {name: x14, lower: 0, upper: 1}
  - {name: x15, lower: 0, upper: 1}
  - {name: x16, lower: 0, upper: 1}
  - {name: x17, lower: 0, upper: 1}
  - {name: x18, lower: 0, upper: 1}
  - {name: x19, lower: 0, upper: 1}
  - {name: x20, lower: 0, upper: 1}
  - {name: x21, lower: 0, upper: 1}
  - {name: x22, lower: 0, upper: 1}
  - {name: x23, lower: 0, upper: 1}
  - {name: x24, lower: 0, upper: 1}
  - {name: x25, lower: 0, upper: 1}
  - {name: x26, lower: 0, upper: 1}
  - {name: x27, lower: 0, upper: 1}
  - {name: x28, lower: 0, upper: 1}
  - {name: x29, lower: 0, upper: 1}
  - {name: x30, lower: 0, upper: 1}
objectives:
  - name: f1
    metric: {output: f1, kind: value}
  - name: f2
    metric: {output: f2, kind: value}
algorithm:
  nsga2: {population_size: 100, generations: 100}
seed: 1
batch_size: 50
hypervolume_reference: [11, 11]
