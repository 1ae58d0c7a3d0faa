# Two parameters at once by Latin hypercube sampling: the paste layer's friction (Table 3,
# alpha_fric,e) and K, eight points of one specimen each.
name: layer friction and K for G0.22 (LHS)
base: ../G022.yaml
axes:
  contact.tangential.layer_friction: {sample: {low: 0.3, high: 0.9}}
  contact.scaling_K: {sample: {low: 3.0e4, high: 3.0e5, scale: log}}
mode: lhs
samples: 8
sample_seed: 1
seeds: 1
