motiondex_add_test(devices_replay
    SOURCES tst_replay.cpp
    LIBRARIES motiondex-devices)
