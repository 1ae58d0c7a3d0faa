# G0.22 with the scaling constant as printed in Table 3 (K = 1000) instead of the re-calibrated
# 1e5 of configs/base/paper.yaml: the paste layer is too weak to hold the particles apart
# (see docs/run.md, "Calibration of K").
extends: ../G022.yaml
contact:
  scaling_K: 1000
