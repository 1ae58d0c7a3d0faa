# Burger-law parameters fitted by 'pcdem calibrate shyshko' on the shipped reference (squeeze flow)
# at 200 mm/min (R2 0.4887). They are absolute values
# for the calibration fluid (K = 1). For a mix, extend this file after the mix's base and
# keep contact.scaling_K for the paste (the paper uses K = 1000, section 6.2):
#   extends: [base/glass.yaml, path/to/calibrated.yaml]
# Not determined by the data (kept from the fit): alpha, beta, psi, maxwell_viscosity_base_N_s_per_m4
contact:
  burger:
    alpha: 0.000322855
    beta: 7.54397
    psi: 2.76376
    kelvin_stiffness_base_N_per_m4: 214320.0
    kelvin_viscosity_base_N_s_per_m4: 70901200.0
    maxwell_stiffness_base_N_per_m4: 251372000000.0
    maxwell_viscosity_base_N_s_per_m4: 792030000000.0
