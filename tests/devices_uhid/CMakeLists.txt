motiondex_add_test(devices_uhid
    SOURCES tst_uhid.cpp
    LIBRARIES motiondex-devices)
