motiondex_add_test(devices_calibration
    SOURCES tst_calibration.cpp
    LIBRARIES motiondex-devices)
