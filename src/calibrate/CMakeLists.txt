# DEM micro-parameters from macro targets (docs/calibration.md section 9).
target_sources(creepdem_calibrate PRIVATE
  secant_calibration.cpp
  ucs_calibration.cpp
  creep_secant.cpp
  creep_calibration.cpp
  creep_verification.cpp
  calibration_ranks.cpp
)
