motiondex_add_test(devices_monitor
    SOURCES tst_devices_monitor.cpp
    LIBRARIES motiondex-devices)
